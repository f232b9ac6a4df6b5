// cone: relaxed cone stepping (Policarpo and Oliveira 2007) then binary search.
#include "techniques/registry_entries.hpp"

namespace texbench {

TechniqueInfo coneTechnique() {
  TechniqueInfo t;
  t.name = "cone";
  t.description = "relaxed cone stepping (GPU Gems 3 ch. 18): cone-map steps, then binary search";
  t.maps = kAlbedoMap | kNormalMap | kConeMap;
  t.height_field = true;
  t.params = {scaleParam()};
  t.steps = {true, true, 15, 8, 1, 256, 0};  // GPU Gems 3's 15 + 8
  t.forms = kLoopForms;
  t.plan = [](const TechniqueConfig& c) {
    return std::vector<PassPlan>{surfacePass("techniques/cone.frag", marchDefines(c, true))};
  };
  return t;
}

}  // namespace texbench
