#version 330 core
// Bump mapping with a Sobel gradient: the height map's derivatives from the 3x3 Sobel kernels
// (a central difference smoothed across the other axis, weights 1 2 1, sum 8 per texel of
// step 2), the filter normal-map generators apply offline, here per pixel. On a height field
// whose gradient is constant it equals bump's central differences; elsewhere it is smoother.
// Orientation as bump.frag: n = normalize(-s dh/du, -s dh/dv, 1).
#include "common/surface_inputs.glsl"
#include "common/lighting.glsl"
#include "common/height_field.glsl"

uniform sampler2D u_albedo;
out vec4 frag_color;

float heightAt(vec2 texel, float i, float j) { return texture(u_height, v_uv + texel * vec2(i, j)).r; }

void main() {
  mat3 tbn = tangentFrame();
  vec2 texel = 1.0 / vec2(textureSize(u_height, 0));
  float tl = heightAt(texel, -1.0, 1.0), t = heightAt(texel, 0.0, 1.0), tr = heightAt(texel, 1.0, 1.0);
  float l = heightAt(texel, -1.0, 0.0), r = heightAt(texel, 1.0, 0.0);
  float bl = heightAt(texel, -1.0, -1.0), b = heightAt(texel, 0.0, -1.0), br = heightAt(texel, 1.0, -1.0);
  float dhdu = ((tr + 2.0 * r + br) - (tl + 2.0 * l + bl)) / (8.0 * texel.x);
  float dhdv = ((tl + 2.0 * t + tr) - (bl + 2.0 * b + br)) / (8.0 * texel.y);
  vec3 N = normalize(tbn * vec3(-u_scale * dhdu, -u_scale * dhdv, 1.0));
  vec3 V = normalize(u_eye - v_world);
  frag_color = vec4(phong(texture(u_albedo, v_uv).rgb, N, u_light_dir, V, 1.0), 1.0);
}
