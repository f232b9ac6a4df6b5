#version 330 core
// Parallax mapping (Kaneko 2001): one height fetch shifts the UV towards the viewer,
// uv' = uv + (s*h + b) * V.xy / V.z (thesis eq. 12). With OFFSET_LIMITING (Welsh 2004) the
// division goes: uv' = uv + (s*h + b) * V.xy, which bounds the shift at grazing angles.
#include "common/surface_inputs.glsl"
#include "common/lighting.glsl"
#include "common/height_field.glsl"
#include "common/relief_shading.glsl"

out vec4 frag_color;

void main() {
  mat3 tbn = tangentFrame();
  mat3 to_tangent = transpose(tbn);
  vec3 V = normalize(to_tangent * (u_eye - v_world));
  vec3 L = to_tangent * u_light_dir;
  float h = u_scale * (texture(u_height, v_uv).r + u_bias);
#ifdef OFFSET_LIMITING
  vec2 uv = v_uv + h * V.xy;
#else
  vec2 uv = v_uv + h * V.xy / V.z;
#endif
  frag_color = vec4(shadeFound(uv, dFdx(v_uv), dFdy(v_uv), V, L, 1.0), 1.0);
}
