// parallax and parallax-limited: one height fetch shifts the UV (Kaneko 2001; Welsh 2004).
#include "techniques/plans.hpp"

namespace texbench {
namespace {

// The two share everything but the division by V.z.
std::vector<ParamSpec> parallaxParams() {
  return {scaleParam(),
          {.name = "bias",
           .default_value = -0.5,
           .min = -1.0,
           .max = 1.0,
           .description = "offset bias as a fraction of scale (thesis: b = -s/2)",
           .uniform = "u_bias"}};
}

}  // namespace

TechniqueInfo parallaxTechnique() {
  return {
      .name = "parallax",
      .description = "parallax mapping (Kaneko 2001): uv' = uv + (s*h + b) * V.xy / V.z",
      .order = 90,
      .maps = kAlbedoMap | kHeightMap | kNormalMap,
      .height_field = true,
      .params = parallaxParams(),
      .plan = [](const TechniqueConfig&) { return std::vector<PassPlan>{surfacePass("techniques/parallax.frag")}; },
  };
}

TechniqueInfo parallaxLimitedTechnique() {
  return {
      .name = "parallax-limited",
      .description = "parallax with offset limiting (Welsh 2004): uv' = uv + (s*h + b) * V.xy",
      .order = 100,
      .maps = kAlbedoMap | kHeightMap | kNormalMap,
      .height_field = true,
      .params = parallaxParams(),
      .plan =
          [](const TechniqueConfig&) {
            return std::vector<PassPlan>{surfacePass("techniques/parallax.frag", {{"OFFSET_LIMITING", "1"}})};
          },
  };
}

}  // namespace texbench
