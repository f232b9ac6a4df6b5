// cone: relaxed cone stepping (Policarpo and Oliveira 2007) then binary search.
#include "techniques/plans.hpp"

namespace texbench {

TechniqueInfo coneTechnique() {
  return {
      .name = "cone",
      .description = "relaxed cone stepping (GPU Gems 3 ch. 18): cone-map steps, then binary search",
      .order = 140,
      .maps = kAlbedoMap | kNormalMap | kConeMap,
      .height_field = true,
      .params = {scaleParam()},
      // GPU Gems 3's 15 + 8; N,0 keeps the last linear point.
      .steps = {.linear = true, .binary = true, .default_linear = 15, .default_binary = 8, .binary_min = 0},
      .forms = kLoopForms,
      .plan =
          [](const TechniqueConfig& c) {
            return std::vector<PassPlan>{surfacePass("techniques/cone.frag", marchDefines(c, true))};
          },
  };
}

}  // namespace texbench
