// texture: simple texture mapping, C = texture(albedo, uv), lit per pixel.
#include "techniques/plans.hpp"

namespace texbench {

TechniqueInfo textureTechnique() {
  return {
      .name = "texture",
      .description = "simple texture mapping: the albedo texture lit per pixel",
      .order = 30,
      .maps = kAlbedoMap,
      .plan =
          [](const TechniqueConfig&) {
            return std::vector<PassPlan>{surfacePass("techniques/shade.frag", {{"ALBEDO_TEXTURE", "1"}})};
          },
  };
}

}  // namespace texbench
