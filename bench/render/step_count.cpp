#include "render/step_count.hpp"

#include <stdexcept>

#include "core/errors.hpp"
#include "gl/offscreen_target.hpp"
#include "render/technique_program.hpp"
#include "timing/statistics.hpp"

namespace texbench {

StepsTaken summariseStepCounts(const StepCountFrame& frame) {
  std::vector<double> linear, binary, shadow;
  for (std::size_t i = 0; i + 3 < frame.rgba.size(); i += 4) {
    if (frame.rgba[i + 3] < 0.5f) continue;  // background: cleared to alpha 0
    linear.push_back(frame.rgba[i]);
    binary.push_back(frame.rgba[i + 1]);
    shadow.push_back(frame.rgba[i + 2]);
  }
  if (linear.empty()) throw std::invalid_argument("no covered pixel to count steps over");
  StepsTaken s;
  s.pixels = linear.size();
  s.linear_mean = mean(linear);
  s.linear_p95 = percentile(linear, 95);
  s.binary_mean = mean(binary);
  s.shadow_mean = mean(shadow);
  return s;
}

std::string stepsBudget(const TechniqueConfig& c, bool binary) {
  return std::to_string(c.linear_steps) + "/" + std::to_string(binary ? c.binary_steps : 0) + "/" +
         std::to_string(c.shadow ? c.linear_steps : 0);
}

StepCountFrame drawStepCounts(const GlCapabilities& caps, const TechniqueInfo& t, const TechniqueConfig& c,
                              const Scene& scene, const ViewSetup& view, int width, int height) {
  if (!t.steps.linear)
    throw UsageError(std::string(t.name) + " has no ray march whose steps could be counted");
  TechniqueConfig counting = c;
  counting.count_steps = true;
  const BuiltTechnique built = buildTechnique(t, counting, glslDialectOf(caps));
  setUniforms(built, t, counting, view, scene);
  const OffscreenTarget target({width, height, 0, true}, caps);
  target.bind();
  drawFrame(built, scene, glm::vec4(0.0f));  // alpha 0 marks the pixels nothing was drawn on
  return {width, height, target.readFloats()};
}

}  // namespace texbench
