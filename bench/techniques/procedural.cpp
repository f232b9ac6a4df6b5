// procedural: a solid 3D texture (fBm marble) from the object-space position.
#include "techniques/plans.hpp"

namespace texbench {

TechniqueInfo proceduralTechnique() {
  return {
      .name = "procedural",
      .description = "solid texturing: fBm marble evaluated from the object-space position, lit per pixel",
      .order = 150,
      .maps = 0,
      .plan =
          [](const TechniqueConfig&) { return std::vector<PassPlan>{surfacePass("techniques/procedural.frag")}; },
  };
}

}  // namespace texbench
