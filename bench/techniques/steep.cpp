// steep: steep parallax mapping (McGuire 2005), optional hard self-shadow.
#include "techniques/plans.hpp"

namespace texbench {

TechniqueInfo steepTechnique() {
  return {
      .name = "steep",
      .description = "steep parallax mapping (McGuire 2005): layers of depth 1/n marched to the surface",
      .order = 110,
      .maps = kAlbedoMap | kHeightMap | kNormalMap,
      .height_field = true,
      .has_shadow = true,
      .params = {scaleParam()},
      .steps = {.linear = true, .default_linear = 16},
      .forms = kLoopForms,
      .plan =
          [](const TechniqueConfig& c) {
            return std::vector<PassPlan>{surfacePass("techniques/steep.frag", marchDefines(c, false))};
          },
  };
}

}  // namespace texbench
