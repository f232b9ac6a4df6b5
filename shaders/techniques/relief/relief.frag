#version 330 core
// Relief mapping (Policarpo, Oliveira, Comba 2005): a linear search of STEPS_LINEAR fixed steps
// for the first point where the view ray is inside the height field (no early exit: the fetches
// stay in uniform control flow), then STEPS_BINARY steps of binary search between it and the
// point before. SHADOW runs the same linear search along the light ray, from where it enters the
// relief towards the found point: a hit before it means the point is in shadow.
#include "common/surface_inputs.glsl"
#include "common/lighting.glsl"
#include "common/height_field.glsl"
#include "common/loops.glsl"
#include "common/step_count.glsl"
#include "common/relief_shading.glsl"

out vec4 frag_color;

struct Search {
  vec2 origin;   // UV where the ray enters the relief (depth 0)
  vec2 per_depth;  // UV offset per unit of depth along the ray
  float depth;
  float size;    // current step in depth
  float best;    // first depth found inside; 1 when none yet
};

float surfaceDepth(Search s, float depth, vec2 dx, vec2 dy) {
  return 1.0 - textureGrad(u_height, s.origin + s.per_depth * depth, dx, dy).r;
}

void linearStep(inout Search s, vec2 dx, vec2 dy) {
  s.depth += s.size;
  if (s.best > 0.996 && s.depth >= surfaceDepth(s, s.depth, dx, dy)) s.best = s.depth;
}

void binaryStep(inout Search s, vec2 dx, vec2 dy) {
  COUNT_STEP(steps_binary);  // every halving narrows the interval: all of them do work
  s.size *= 0.5;
  if (s.depth >= surfaceDepth(s, s.depth, dx, dy)) {
    s.best = s.depth;
    s.depth -= 2.0 * s.size;
  }
  s.depth += s.size;
}

// How many steps a scalar search would have run before its exit: the first depth found inside
// is k steps down (1, the last step, when none is).
int stepsTo(float best) { return int(best * float(STEPS_LINEAR) + 0.5); }

// The first depth along the ray that is inside the relief (1 when it never enters).
float linearSearch(vec2 origin, vec2 per_depth, vec2 dx, vec2 dy) {
  Search s = Search(origin, per_depth, 0.0, 1.0 / float(STEPS_LINEAR), 1.0);
  REPEAT_LINEAR(linearStep(s, dx, dy);)
  return s.best;
}

void main() {
  mat3 tbn = tangentFrame();
  mat3 to_tangent = transpose(tbn);
  vec3 V = normalize(to_tangent * (u_eye - v_world));
  vec3 L = to_tangent * u_light_dir;
  vec2 dx = dFdx(v_uv);
  vec2 dy = dFdy(v_uv);
  vec2 per_depth = depthToUv(V);
  // Binary search within the last linear step: from the first depth found inside, halving.
  float found = linearSearch(v_uv, per_depth, dx, dy);
  COUNT_STEPS_ADD(steps_linear, stepsTo(found));
  Search s = Search(v_uv, per_depth, found, 1.0 / float(STEPS_LINEAR), found);
  REPEAT_BINARY(binaryStep(s, dx, dy);)
  float depth = s.best;
  vec2 uv = v_uv + per_depth * depth;
  float lit = 1.0;
#ifdef SHADOW
  if (L.z > 0.0) {
    // The light ray, going down into the relief, reaches the found point at `depth`; it entered
    // at `entry`. Searched from there, a hit well above `depth` means something is in the way.
    vec2 light_per_depth = depthToUv(L);
    vec2 entry = uv - light_per_depth * depth;
    float hit = linearSearch(entry, light_per_depth, dx, dy);
    COUNT_STEPS_ADD(steps_shadow, stepsTo(hit));
    lit = hit < depth - 0.05 ? 0.4 : 1.0;
  } else {
    lit = 0.0;
  }
#endif
  frag_color = countedOr(vec4(shadeFound(uv, dx, dy, V, L, lit), 1.0));
}
