#version 330 core
// Bump mapping (Blinn 1978): the normal perturbed by the height map's gradient, taken per pixel
// by central differences over one texel (thesis eq. 10), with the orientation of
// textures/derived_maps.hpp: n = normalize(-s dh/du, -s dh/dv, 1).
#include "common/surface_inputs.glsl"
#include "common/lighting.glsl"
#include "common/height_field.glsl"

uniform sampler2D u_albedo;
out vec4 frag_color;

void main() {
  mat3 tbn = tangentFrame();
  vec2 texel = 1.0 / vec2(textureSize(u_height, 0));
  float dhdu = (texture(u_height, v_uv + vec2(texel.x, 0.0)).r - texture(u_height, v_uv - vec2(texel.x, 0.0)).r) /
               (2.0 * texel.x);
  float dhdv = (texture(u_height, v_uv + vec2(0.0, texel.y)).r - texture(u_height, v_uv - vec2(0.0, texel.y)).r) /
               (2.0 * texel.y);
  vec3 N = normalize(tbn * vec3(-u_scale * dhdu, -u_scale * dhdv, 1.0));
  vec3 V = normalize(u_eye - v_world);
  frag_color = vec4(phong(texture(u_albedo, v_uv).rgb, N, u_light_dir, V, 1.0), 1.0);
}
