#version 330 core
// The vertex stage most techniques share: world-space position and frame, UV, and the
// object-space position (for solid textures). Displacing techniques have their own.
#include "common/vertex_inputs.glsl"
#include "common/transforms.glsl"

out vec3 v_world;
out vec3 v_object;
out vec3 v_normal;
out vec4 v_tangent;
out vec2 v_uv;

void main() {
  v_object = a_position;
  v_world = (u_model * vec4(a_position, 1.0)).xyz;
  v_normal = mat3(u_model) * a_normal;
  v_tangent = vec4(mat3(u_model) * a_tangent.xyz, a_tangent.w);
  v_uv = a_uv;
  gl_Position = u_view_proj * vec4(v_world, 1.0);
}
