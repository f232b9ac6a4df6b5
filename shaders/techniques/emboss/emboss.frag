#version 330 core
// Emboss bump mapping. The emboss pair holds h/2 and (1 - h)/2; the second, shifted towards the
// light by EMBOSS_SHIFT texels, summed with the first gives E = 0.5 + (h - h_shifted) / 2, which
// is brighter where the surface faces the light. The result is 2 * E * base, base the diffusely
// lit albedo (the classic "modulate 2x").
//   EMBOSS_PASS 0: all in one pass.
//   EMBOSS_PASS 1, 2, 3: the classic multi-pass form: write h/2; add (1 - h_shifted)/2 (blend
//   ONE, ONE); multiply by the lit base (blend DST_COLOR, SRC_COLOR = 2 * src * dst).
#include "common/surface_inputs.glsl"
#include "common/lighting.glsl"

uniform sampler2D u_albedo;
uniform sampler2D u_emboss;
uniform float u_emboss_shift;  // texels
out vec4 frag_color;

vec2 shiftedUv(mat3 tbn) {
  vec3 L = transpose(tbn) * u_light_dir;
  return v_uv + u_emboss_shift * L.xy / vec2(textureSize(u_emboss, 0));
}

vec3 litBase(mat3 tbn) {
  float nl = max(dot(tbn[2], u_light_dir), 0.0);
  return texture(u_albedo, v_uv).rgb * (kAmbient + kDiffuse * nl);
}

void main() {
  mat3 tbn = tangentFrame();
#if EMBOSS_PASS == 0
  float E = texture(u_emboss, v_uv).r + texture(u_emboss, shiftedUv(tbn)).g;
  frag_color = vec4(min(2.0 * E * litBase(tbn), vec3(1.0)), 1.0);
#elif EMBOSS_PASS == 1
  frag_color = vec4(vec3(texture(u_emboss, v_uv).r), 1.0);
#elif EMBOSS_PASS == 2
  frag_color = vec4(vec3(texture(u_emboss, shiftedUv(tbn)).g), 1.0);
#else
  frag_color = vec4(litBase(tbn), 1.0);
#endif
}
