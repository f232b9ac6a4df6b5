#version 330 core
// Steep parallax mapping (McGuire 2005), and with OCCLUSION parallax occlusion mapping
// (Tatarchuk 2006). The view ray is marched through STEPS_LINEAR layers of depth 1/n until a
// layer reaches the surface; POM then intersects the last two samples linearly. The loop exits
// early, so the UV gradients are taken before it and every fetch inside uses textureGrad (GLSL
// 4.60 section 8.9). In the `dynamic` form (POM) the layer count follows the view angle,
// n = mix(max, min, N.V) per pixel. SHADOW marches towards the light from the found point:
// hard for steep parallax, soft (Tatarchuk's penumbra) for POM.
#include "common/surface_inputs.glsl"
#include "common/lighting.glsl"
#include "common/height_field.glsl"
#include "common/loops.glsl"
#include "common/step_count.glsl"
#include "common/relief_shading.glsl"
#include "common/light_march.glsl"

out vec4 frag_color;

struct ViewMarch {
  vec2 uv;
  float depth;    // of the ray at uv
  float surface;  // the height field's depth at uv
  vec2 step_uv;
  float step_depth;
};

// One layer; true once the ray is at or below the surface (nothing moves then).
bool viewStep(inout ViewMarch m, vec2 dx, vec2 dy) {
  if (m.depth >= m.surface) return true;
  COUNT_STEP(steps_linear);  // a scalar march runs exactly the layers that move the ray
  m.uv += m.step_uv;
  m.depth += m.step_depth;
  m.surface = 1.0 - textureGrad(u_height, m.uv, dx, dy).r;
  return false;
}

void main() {
  mat3 tbn = tangentFrame();
  mat3 to_tangent = transpose(tbn);
  vec3 V = normalize(to_tangent * (u_eye - v_world));
  vec3 L = to_tangent * u_light_dir;
  vec2 dx = dFdx(v_uv);
  vec2 dy = dFdy(v_uv);
#ifdef DYNAMIC_MAX_LINEAR
  int dynamic_steps_linear =
      int(mix(float(DYNAMIC_MAX_LINEAR), float(DYNAMIC_MIN_LINEAR), clamp(V.z, 0.0, 1.0)) + 0.5);
#endif
  float layer = 1.0 / float(STEPS_LINEAR);
  ViewMarch m = ViewMarch(v_uv, 0.0, 1.0 - textureGrad(u_height, v_uv, dx, dy).r, depthToUv(V) * layer, layer);
  REPEAT_LINEAR(if (viewStep(m, dx, dy)) break;)
  vec2 uv = m.uv;
  // The march stops up to a layer below the surface; shadows start from the surface itself, or
  // every point would shadow itself (acne).
  float depth = m.surface;
#ifdef OCCLUSION
  // Where the ray crossed the surface between the last two layers, linearly.
  vec2 prev_uv = m.uv - m.step_uv;
  float after = m.surface - m.depth;
  float before = (1.0 - textureGrad(u_height, prev_uv, dx, dy).r) - (m.depth - layer);
  float w = (after - before) != 0.0 ? after / (after - before) : 0.0;
  uv = mix(m.uv, prev_uv, w);
  depth = mix(m.depth, m.depth - layer, w);
#endif
  float lit = 1.0;
#ifdef SHADOW
#ifdef OCCLUSION
  lit = softShadow(uv, depth, L, dx, dy);
#else
  lit = hardShadow(uv, depth, L, dx, dy);
#endif
#endif
#ifdef TEXBENCH_EXTRA_ALU
  // Test-only builds (cmake -DTEXBENCH_TEST_EXTRA_ALU): a chain of dependent multiply-adds the
  // compiler cannot drop, whose result never changes the image (x * x * 0.5 + uv.x stays above
  // -1 for the small uv offsets a march makes): a code change of known cost for the gate.
  float extra = uv.x;
  for (int i = 0; i < TEXBENCH_EXTRA_ALU; ++i) extra = extra * extra * 0.5 + uv.x;
  if (extra == -1.0) lit *= 0.5;
#endif
  frag_color = countedOr(vec4(shadeFound(uv, dx, dy, V, L, lit), 1.0));
}
