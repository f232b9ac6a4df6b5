// relief: relief mapping (Policarpo, Oliveira, Comba 2005), linear then binary search,
// optional self-shadow by the same search along the light.
#include "techniques/registry_entries.hpp"

namespace texbench {

TechniqueInfo reliefTechnique() {
  TechniqueInfo t;
  t.name = "relief";
  t.description = "relief mapping (Policarpo et al. 2005): fixed linear search, then binary search";
  t.maps = kAlbedoMap | kHeightMap | kNormalMap;
  t.height_field = true;
  t.has_shadow = true;
  t.params = {scaleParam()};
  t.steps = {true, true, 10, 5, 1, 256, 0};  // the paper's 10 + 5
  t.forms = kLoopForms;
  t.plan = [](const TechniqueConfig& c) {
    return std::vector<PassPlan>{surfacePass("techniques/relief.frag", marchDefines(c, true))};
  };
  return t;
}

}  // namespace texbench
