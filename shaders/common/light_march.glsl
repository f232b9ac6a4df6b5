// Self-shadowing by marching from a found point towards the light (steep parallax, parallax
// occlusion). Needs common/loops.glsl, common/height_field.glsl, common/step_count.glsl and a
// REPEAT_SHADOW / STEPS_SHADOW pair from the harness, which it defines with SHADOW.
#ifdef SHADOW

struct LightMarch {
  vec2 uv;       // current sample
  float depth;   // depth of the light ray there
  vec2 step_uv;
  float step_depth;
  float occlusion;  // hard: 1 when any sample was above the ray; soft: the largest weighted gap
  float weight;
};

void hardShadowStep(inout LightMarch m, vec2 dx, vec2 dy) {
  // A scalar march stops at the first occluder: the steps up to and including it did work.
  if (m.occlusion == 0.0) COUNT_STEP(steps_shadow);
  m.uv += m.step_uv;
  m.depth -= m.step_depth;
  float d = 1.0 - textureGrad(u_height, m.uv, dx, dy).r;
  if (d < m.depth - 1e-3) m.occlusion = 1.0;
}

// Tatarchuk's soft shadow: the surface's height above the light ray, weighted down with the
// distance from the shaded point, gives a penumbra instead of a hard edge.
void softShadowStep(inout LightMarch m, vec2 dx, vec2 dy) {
  COUNT_STEP(steps_shadow);  // the penumbra is the largest gap over all samples: each does work
  m.uv += m.step_uv;
  m.depth -= m.step_depth;
  m.weight -= 1.0 / float(STEPS_SHADOW);
  float d = 1.0 - textureGrad(u_height, m.uv, dx, dy).r;
  m.occlusion = max(m.occlusion, (m.depth - d) * m.weight * 8.0);
}

LightMarch startLightMarch(vec2 uv, float depth, vec3 L) {
  // Up the light ray from the point to the top, in STEPS_SHADOW equal steps.
  float step_depth = depth / float(STEPS_SHADOW);
  return LightMarch(uv, depth, -depthToUv(L) * step_depth, step_depth, 0.0, 1.0);
}

// 1 = lit. Points at the top of the relief, or lit from below the horizon, are not marched
// differently: the loop runs the same count in every form.
float hardShadow(vec2 uv, float depth, vec3 L, vec2 dx, vec2 dy) {
  if (L.z <= 0.0) return 0.0;
  LightMarch m = startLightMarch(uv, depth, L);
  REPEAT_SHADOW(hardShadowStep(m, dx, dy);)
  return 1.0 - 0.6 * m.occlusion;
}

float softShadow(vec2 uv, float depth, vec3 L, vec2 dx, vec2 dy) {
  if (L.z <= 0.0) return 0.0;
  LightMarch m = startLightMarch(uv, depth, L);
  REPEAT_SHADOW(softShadowStep(m, dx, dy);)
  return 1.0 - 0.6 * clamp(m.occlusion, 0.0, 1.0);
}
#endif  // SHADOW
