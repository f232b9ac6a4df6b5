// pom: parallax occlusion mapping (Tatarchuk 2006), layer count by view angle in the dynamic
// form, optional soft self-shadow.
#include "techniques/registry_entries.hpp"

namespace texbench {

TechniqueInfo pomTechnique() {
  TechniqueInfo t;
  t.name = "pom";
  t.description = "parallax occlusion mapping (Tatarchuk 2006): steep parallax plus a linear intersection";
  t.maps = kAlbedoMap | kHeightMap | kNormalMap;
  t.height_field = true;
  t.has_shadow = true;
  t.params = {scaleParam()};
  t.steps = {true, false, 32, 0, 1, 256};  // dynamic: 32 at grazing down to 8 head-on
  t.forms = {Form::dynamic, Form::uniform, Form::constant, Form::unrolled};
  t.plan = [](const TechniqueConfig& c) {
    std::vector<ShaderDefine> d = marchDefines(c, false);
    d.push_back({"OCCLUSION", "1"});
    return std::vector<PassPlan>{surfacePass("techniques/steep.frag", d)};
  };
  return t;
}

}  // namespace texbench
