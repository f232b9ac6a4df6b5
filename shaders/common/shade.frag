#version 330 core
// Per-pixel Phong (thesis 3.1) for the techniques that shade the surface they are given:
//   phong                    plain material, geometric normal
//   texture                  ALBEDO_TEXTURE: C = texture(albedo, uv)
//   normal                   ALBEDO_TEXTURE + NORMAL_MAP: n = 2 * tex.rgb - 1 in tangent space
//   displacement (static)    ALBEDO_TEXTURE on displaced geometry, normals left as they were
//   displacement, tess-displacement (mapped)  ALBEDO_TEXTURE + NORMAL_MAP on displaced geometry
#include "common/surface_inputs.glsl"
#include "common/lighting.glsl"

uniform sampler2D u_albedo;
uniform sampler2D u_normal_map;
uniform vec3 u_material;
out vec4 frag_color;

void main() {
  mat3 tbn = tangentFrame();
#ifdef NORMAL_MAP
  vec3 N = normalize(tbn * (texture(u_normal_map, v_uv).xyz * 2.0 - 1.0));
#else
  vec3 N = tbn[2];
#endif
#ifdef ALBEDO_TEXTURE
  vec3 albedo = texture(u_albedo, v_uv).rgb;
#else
  vec3 albedo = u_material;
#endif
  vec3 V = normalize(u_eye - v_world);
  frag_color = vec4(phong(albedo, N, u_light_dir, V, 1.0), 1.0);
}
