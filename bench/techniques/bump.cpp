// bump: Blinn's bump mapping, the height map's gradient taken per pixel.
#include "techniques/registry_entries.hpp"

namespace texbench {

TechniqueInfo bumpTechnique() {
  TechniqueInfo t;
  t.name = "bump";
  t.description = "bump mapping (Blinn 1978): normals from height-map central differences per pixel";
  t.maps = kAlbedoMap | kHeightMap;
  t.params = {scaleParam()};
  t.forms = {Form::none};
  t.plan = [](const TechniqueConfig&) { return std::vector<PassPlan>{surfacePass("techniques/bump.frag")}; };
  return t;
}

}  // namespace texbench
