#version 330 core
// Gouraud: the lighting of common/lighting.glsl evaluated per vertex (the fixed-function
// pipeline's model) and interpolated; only the albedo is fetched per pixel.
#include "common/vertex_inputs.glsl"
#include "common/transforms.glsl"
#include "common/lighting.glsl"

out vec2 v_uv;
out float v_diffuse;   // ambient + diffuse factor, multiplies the albedo
out float v_specular;

void main() {
  vec3 world = (u_model * vec4(a_position, 1.0)).xyz;
  vec3 N = normalize(mat3(u_model) * a_normal);
  vec3 V = normalize(u_eye - world);
  float nl = max(dot(N, u_light_dir), 0.0);
  vec3 R = 2.0 * N * dot(N, u_light_dir) - u_light_dir;
  v_diffuse = kAmbient + kDiffuse * nl;
  v_specular = nl > 0.0 ? kSpecular * pow(max(dot(R, V), 0.0), kShininess) : 0.0;
  v_uv = a_uv;
  gl_Position = u_view_proj * vec4(world, 1.0);
}
