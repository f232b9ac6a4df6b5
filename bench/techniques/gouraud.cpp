// gouraud: the thesis's baseline, fixed-function style per-vertex lighting.
#include "techniques/registry_entries.hpp"

namespace texbench {

TechniqueInfo gouraudTechnique() {
  TechniqueInfo t;
  t.name = "gouraud";
  t.description = "per-vertex Phong lighting, interpolated (Gouraud), times the albedo";
  t.maps = kAlbedoMap;
  t.forms = {Form::none};
  t.plan = [](const TechniqueConfig&) {
    return std::vector<PassPlan>{
        {{"techniques/gouraud.vert", "techniques/gouraud.frag"}, {}, Blend::none, false}};
  };
  return t;
}

}  // namespace texbench
