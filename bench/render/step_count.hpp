#pragma once
// Steps taken (--count-steps): one untimed frame of a march's counting variant
// (shaders/common/step_count.glsl) into a float target, read back and summarised over the
// covered pixels. Says how much of its step budget a config's pixels actually needed.
#include <cstddef>
#include <span>
#include <string>
#include <vector>

#include "gl/capabilities.hpp"
#include "gl/context.hpp"
#include "render/camera.hpp"
#include "render/scene.hpp"
#include "techniques/technique.hpp"

namespace texbench {

// A counting frame: per pixel R = linear (or cone) steps, G = binary, B = shadow, A = 1 where
// the surface was drawn; top row first.
struct StepCountFrame {
  int width = 0, height = 0;
  std::vector<float> rgba;
};

struct StepsTaken {
  std::size_t pixels = 0;  // covered
  double linear_mean = 0, linear_p95 = 0, binary_mean = 0, shadow_mean = 0;
};

// Pure. Throws std::invalid_argument when no pixel is covered (nothing to summarise).
StepsTaken summariseStepCounts(const StepCountFrame& frame);

// The budget a config gives each pixel, "linear/binary/shadow" (the shadow march takes the
// linear count, and pom's dynamic form its maximum): what the counts are out of.
std::string stepsBudget(const TechniqueConfig& c, bool binary);

// Builds the counting variant of (t, c), draws one frame of `scene` from `view` into its own
// float target of the given size and reads it back. Throws UsageError for a technique without
// a march, ShaderError / GlError as building and drawing do.
StepCountFrame drawStepCounts(const GlCapabilities& caps, const TechniqueInfo& t, const TechniqueConfig& c,
                              const Scene& scene, const ViewSetup& view, int width, int height);

}  // namespace texbench
