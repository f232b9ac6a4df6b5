// relief: relief mapping (Policarpo, Oliveira, Comba 2005), linear then binary search,
// optional self-shadow by the same search along the light.
#include "techniques/plans.hpp"

namespace texbench {

TechniqueInfo reliefTechnique() {
  return {
      .name = "relief",
      .description = "relief mapping (Policarpo et al. 2005): fixed linear search, then binary search",
      .order = 130,
      .maps = kAlbedoMap | kHeightMap | kNormalMap,
      .height_field = true,
      .has_shadow = true,
      .params = {scaleParam()},
      // The paper's 10 + 5; no binary search (N,0) is the linear search alone.
      .steps = {.linear = true, .binary = true, .default_linear = 10, .default_binary = 5, .binary_min = 0},
      .forms = kLoopForms,
      .plan =
          [](const TechniqueConfig& c) {
            return std::vector<PassPlan>{surfacePass("techniques/relief.frag", marchDefines(c, true))};
          },
  };
}

}  // namespace texbench
