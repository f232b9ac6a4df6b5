// phong: per-pixel lighting of a plain material (thesis eq. 1-6), no texture fetch at all.
#include "techniques/registry_entries.hpp"

namespace texbench {

TechniqueInfo phongTechnique() {
  TechniqueInfo t;
  t.name = "phong";
  t.description = "per-pixel Phong lighting of a plain material (thesis eq. 1-6)";
  t.maps = 0;
  t.forms = {Form::none};
  t.plan = [](const TechniqueConfig&) { return std::vector<PassPlan>{surfacePass("techniques/shade.frag")}; };
  return t;
}

}  // namespace texbench
