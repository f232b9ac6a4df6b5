// bump: Blinn's bump mapping, the height map's gradient taken per pixel.
#include "techniques/plans.hpp"

namespace texbench {

TechniqueInfo bumpTechnique() {
  return {
      .name = "bump",
      .description = "bump mapping (Blinn 1978): normals from height-map central differences per pixel",
      .order = 40,
      .maps = kAlbedoMap | kHeightMap,
      .height_field = true,
      .params = {scaleParam()},
      .plan = [](const TechniqueConfig&) { return std::vector<PassPlan>{surfacePass("techniques/bump.frag")}; },
  };
}

}  // namespace texbench
