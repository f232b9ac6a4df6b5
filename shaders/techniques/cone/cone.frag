#version 330 core
// Relaxed cone stepping (Policarpo and Oliveira, GPU Gems 3 ch. 18): each of STEPS_LINEAR steps
// advances the ray to the edge of the relaxed cone stored at the current texel, which holds at
// most one entry into the relief; STEPS_BINARY steps of binary search then refine the hit.
// The cone map (RG16) holds depth and cone ratio (UV distance per unit of depth).
#include "common/surface_inputs.glsl"
#include "common/lighting.glsl"
#include "common/height_field.glsl"
#include "common/loops.glsl"
#include "common/step_count.glsl"
#include "common/relief_shading.glsl"

uniform sampler2D u_cone;
out vec4 frag_color;

struct Ray {
  vec3 p;  // (uv, depth)
  vec3 v;  // direction, per unit of depth
};

void coneStep(inout Ray r, float dist, vec2 dx, vec2 dy) {
  vec2 t = textureGrad(u_cone, r.p.xy, dx, dy).rg;
  float height = clamp(t.r - r.p.z, 0.0, 1.0);
  float advance = t.g * height / max(dist + t.g, 1e-6);
  // A step does work while it still moves the ray (by over 1/1000 of the relief's depth): on or
  // inside the relief the cone is empty and a scalar march would have stopped.
  if (advance > 1e-3) COUNT_STEP(steps_linear);
  r.p += r.v * advance;
}

void binaryStep(inout Ray r, vec2 dx, vec2 dy) {
  COUNT_STEP(steps_binary);
  float d = textureGrad(u_cone, r.p.xy, dx, dy).r;
  r.v *= 0.5;
  if (r.p.z < d) r.p += r.v;
  else r.p -= r.v;
}

void main() {
  mat3 tbn = tangentFrame();
  mat3 to_tangent = transpose(tbn);
  vec3 V = normalize(to_tangent * (u_eye - v_world));
  vec3 L = to_tangent * u_light_dir;
  vec2 dx = dFdx(v_uv);
  vec2 dy = dFdy(v_uv);
  Ray r = Ray(vec3(v_uv, 0.0), vec3(depthToUv(V), 1.0));
  float dist = length(r.v.xy);
  REPEAT_LINEAR(coneStep(r, dist, dx, dy);)
  // Binary search between the top and the depth reached, as the book does; with no binary
  // steps (steps=N,0) the cone steps' point stands, the baseline for what refinement buys.
  if (STEPS_BINARY > 0) {
    vec3 p0 = vec3(v_uv, 0.0);
    r.v *= r.p.z * 0.5;
    r.p = p0 + r.v;
  }
  REPEAT_BINARY(binaryStep(r, dx, dy);)
  frag_color = countedOr(vec4(shadeFound(r.p.xy, dx, dy, V, L, 1.0), 1.0));
}
