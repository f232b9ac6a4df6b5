#version 330 core
// Parallax occlusion mapping with layers spaced by a power law: the view ray is marched through
// STEPS_LINEAR layers, layer i at depth (i/n)^p (u_layer_power), until a layer reaches the
// surface; the last two samples are then intersected linearly, as in pom. With p = 1 the layers
// are pom's, 1/n apart. The march is written with REPEAT_LINEAR and STEPS_LINEAR, so texbench
// gives it every loop form and counts its steps (--count-steps); the dynamic form's layer count
// follows the view angle as pom's does. The loop exits early, so the UV gradients are taken
// before it and every fetch inside uses textureGrad.
#include "common/surface_inputs.glsl"
#include "common/lighting.glsl"
#include "common/height_field.glsl"
#include "common/loops.glsl"
#include "common/step_count.glsl"
#include "common/relief_shading.glsl"
#include "common/light_march.glsl"

uniform float u_layer_power;

out vec4 frag_color;

struct LayerMarch {
  float layer;       // i / n of the current layer
  float step;        // 1 / n
  float depth;       // of the ray at the current layer: (i / n)^p
  float last_depth;  // of the layer before
  float surface;     // the height field's depth under the ray there
  vec2 uv_per_depth;
};

vec2 uvAt(LayerMarch m, float depth) { return v_uv + m.uv_per_depth * depth; }

// One layer; true once the ray is at or below the surface (nothing moves then).
bool layerStep(inout LayerMarch m, vec2 dx, vec2 dy) {
  if (m.depth >= m.surface) return true;
  COUNT_STEP(steps_linear);
  m.layer += m.step;
  m.last_depth = m.depth;
  m.depth = pow(m.layer, u_layer_power);
  m.surface = 1.0 - textureGrad(u_height, uvAt(m, m.depth), dx, dy).r;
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
  LayerMarch m = LayerMarch(0.0, 1.0 / float(STEPS_LINEAR), 0.0, 0.0,
                            1.0 - textureGrad(u_height, v_uv, dx, dy).r, depthToUv(V));
  REPEAT_LINEAR(if (layerStep(m, dx, dy)) break;)
  // Where the ray crossed the surface between the last two layers, linearly.
  vec2 last_uv = uvAt(m, m.last_depth);
  float after = m.surface - m.depth;
  float before = (1.0 - textureGrad(u_height, last_uv, dx, dy).r) - m.last_depth;
  float w = (after - before) != 0.0 ? after / (after - before) : 0.0;
  vec2 uv = mix(uvAt(m, m.depth), last_uv, w);
  float depth = mix(m.depth, m.last_depth, w);
  float lit = 1.0;
#ifdef SHADOW
  lit = softShadow(uv, depth, L, dx, dy);
#endif
  frag_color = countedOr(vec4(shadeFound(uv, dx, dy, V, L, lit), 1.0));
}
