// sobel: bump mapping whose gradient is a 3x3 Sobel filter of the height map, per pixel: the
// filter normal-map tools apply offline, run in the shader instead of a stored normal map.
#include "techniques/plans.hpp"

namespace texbench {

TechniqueInfo sobelTechnique() {
  return {
      .name = "sobel",
      .description = "bump mapping with a 3x3 Sobel gradient per pixel (8 height fetches against bump's 4)",
      .order = 45,
      .maps = kAlbedoMap | kHeightMap,
      .height_field = true,
      .params = {scaleParam()},
      .plan = [](const TechniqueConfig&) { return std::vector<PassPlan>{surfacePass("techniques/sobel.frag")}; },
  };
}

}  // namespace texbench
