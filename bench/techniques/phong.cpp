// phong: per-pixel lighting of a plain material (thesis eq. 1-6), no texture fetch at all.
#include "techniques/plans.hpp"

namespace texbench {

TechniqueInfo phongTechnique() {
  return {
      .name = "phong",
      .description = "per-pixel Phong lighting of a plain material (thesis eq. 1-6)",
      .order = 20,
      .maps = 0,
      .plan = [](const TechniqueConfig&) { return std::vector<PassPlan>{surfacePass("techniques/shade.frag")}; },
  };
}

}  // namespace texbench
