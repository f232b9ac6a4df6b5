#version 330 core
// Procedural (solid) texturing: the colour is a function of the object-space position,
// I = f(P), here fBm marble: no UVs, no texture fetches, no seams, the volume filled.
#include "common/surface_inputs.glsl"
#include "common/lighting.glsl"

out vec4 frag_color;

float hash(vec3 p) {
  p = fract(p * 0.3183099 + 0.1);
  p *= 17.0;
  return fract(p.x * p.y * p.z * (p.x + p.y + p.z));
}

float valueNoise(vec3 x) {
  vec3 i = floor(x);
  vec3 f = fract(x);
  f = f * f * (3.0 - 2.0 * f);
  return mix(mix(mix(hash(i + vec3(0, 0, 0)), hash(i + vec3(1, 0, 0)), f.x),
                 mix(hash(i + vec3(0, 1, 0)), hash(i + vec3(1, 1, 0)), f.x), f.y),
             mix(mix(hash(i + vec3(0, 0, 1)), hash(i + vec3(1, 0, 1)), f.x),
                 mix(hash(i + vec3(0, 1, 1)), hash(i + vec3(1, 1, 1)), f.x), f.y), f.z);
}

float fbm(vec3 p) {
  float sum = 0.0;
  float amplitude = 0.5;
  for (int i = 0; i < 5; ++i) {
    sum += amplitude * valueNoise(p);
    p *= 2.03;
    amplitude *= 0.5;
  }
  return sum;
}

void main() {
  vec3 P = v_object * 2.0;
  float vein = 0.5 + 0.5 * sin(6.0 * P.x + 10.0 * fbm(P));
  vec3 albedo = mix(vec3(0.30, 0.28, 0.33), vec3(0.92, 0.90, 0.86), pow(vein, 0.6));
  vec3 V = normalize(u_eye - v_world);
  frag_color = vec4(phong(albedo, normalize(v_normal), u_light_dir, V, 1.0), 1.0);
}
