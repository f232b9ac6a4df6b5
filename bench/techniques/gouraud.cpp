// gouraud: the thesis's baseline, fixed-function style per-vertex lighting.
#include "techniques/plans.hpp"

namespace texbench {

TechniqueInfo gouraudTechnique() {
  return {
      .name = "gouraud",
      .description = "per-vertex Phong lighting, interpolated (Gouraud), times the albedo",
      .order = 10,
      .maps = kAlbedoMap,
      .plan =
          [](const TechniqueConfig&) {
            return std::vector<PassPlan>{{.stages = {"techniques/gouraud.vert", "techniques/gouraud.frag"}}};
          },
  };
}

}  // namespace texbench
