// displacement: vertex displacement by vertex texture fetch; statically lit or normal-mapped.
#include "techniques/registry_entries.hpp"

namespace texbench {

TechniqueInfo displacementTechnique() {
  TechniqueInfo t;
  t.name = "displacement";
  t.description = "vertex displacement by vertex texture fetch (thesis 3.6); wants a vertex per texel";
  t.maps = kAlbedoMap | kHeightMap | kNormalMap;
  t.height_field = true;
  t.params = {scaleParam(),
              {"normal-map", 1.0, 0.0, 1.0, "1: light with the normal map; 0: static (normals unchanged)"}};
  t.forms = {Form::none};
  t.plan = [](const TechniqueConfig& c) {
    std::vector<ShaderDefine> d{{"ALBEDO_TEXTURE", "1"}};
    if (c.params.at(1) >= 0.5) d.push_back({"NORMAL_MAP", "1"});
    return std::vector<PassPlan>{
        {{"techniques/displacement.vert", "techniques/shade.frag"}, d, Blend::none, false}};
  };
  return t;
}

}  // namespace texbench
