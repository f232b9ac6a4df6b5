// steep: steep parallax mapping (McGuire 2005), optional hard self-shadow.
#include "techniques/registry_entries.hpp"

namespace texbench {

TechniqueInfo steepTechnique() {
  TechniqueInfo t;
  t.name = "steep";
  t.description = "steep parallax mapping (McGuire 2005): layers of depth 1/n marched to the surface";
  t.maps = kAlbedoMap | kHeightMap | kNormalMap;
  t.height_field = true;
  t.has_shadow = true;
  t.params = {scaleParam()};
  t.steps = {true, false, 16, 0, 1, 256};
  t.forms = kLoopForms;
  t.plan = [](const TechniqueConfig& c) {
    return std::vector<PassPlan>{surfacePass("techniques/steep.frag", marchDefines(c, false))};
  };
  return t;
}

}  // namespace texbench
