// texture: simple texture mapping, C = texture(albedo, uv), lit per pixel.
#include "techniques/registry_entries.hpp"

namespace texbench {

TechniqueInfo textureTechnique() {
  TechniqueInfo t;
  t.name = "texture";
  t.description = "simple texture mapping: the albedo texture lit per pixel";
  t.maps = kAlbedoMap;
  t.forms = {Form::none};
  t.plan = [](const TechniqueConfig&) {
    return std::vector<PassPlan>{surfacePass("techniques/shade.frag", {{"ALBEDO_TEXTURE", "1"}})};
  };
  return t;
}

}  // namespace texbench
