// tess-displacement: displacement of GL 4 tessellation-shader vertices, the level a parameter.
#include "techniques/registry_entries.hpp"

namespace texbench {

TechniqueInfo tessDisplacementTechnique() {
  TechniqueInfo t;
  t.name = "tess-displacement";
  t.description = "displacement of vertices made by GL 4 tessellation shaders, normal-mapped";
  t.min_version = {4, 0};
  t.needs_tessellation = true;
  t.maps = kAlbedoMap | kHeightMap | kNormalMap;
  t.height_field = true;
  t.params = {scaleParam(), {"level", 4.0, 1.0, 64.0, "tessellation level of every edge and interior"}};
  t.forms = {Form::none};
  t.plan = [](const TechniqueConfig&) {
    return std::vector<PassPlan>{{{"techniques/tess_displacement.vert", "techniques/tess_displacement.tesc",
                                   "techniques/tess_displacement.tese", "techniques/shade.frag"},
                                  {{"ALBEDO_TEXTURE", "1"}, {"NORMAL_MAP", "1"}},
                                  Blend::none,
                                  true}};
  };
  return t;
}

}  // namespace texbench
