// procedural: a solid 3D texture (fBm marble) from the object-space position.
#include "techniques/registry_entries.hpp"

namespace texbench {

TechniqueInfo proceduralTechnique() {
  TechniqueInfo t;
  t.name = "procedural";
  t.description = "solid texturing: fBm marble evaluated from the object-space position, lit per pixel";
  t.maps = 0;
  t.forms = {Form::none};
  t.plan = [](const TechniqueConfig&) {
    return std::vector<PassPlan>{surfacePass("techniques/procedural.frag")};
  };
  return t;
}

}  // namespace texbench
