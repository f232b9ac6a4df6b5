// normal: tangent-space normal mapping (Peercy 1997, "Dot3").
#include "techniques/registry_entries.hpp"

namespace texbench {

TechniqueInfo normalTechnique() {
  TechniqueInfo t;
  t.name = "normal";
  t.description = "tangent-space normal mapping (Peercy 1997): n = 2 * tex.rgb - 1 through the TBN frame";
  t.maps = kAlbedoMap | kNormalMap;
  t.params = {scaleParam()};  // the relief the normal map is derived for
  t.forms = {Form::none};
  t.plan = [](const TechniqueConfig&) {
    return std::vector<PassPlan>{
        surfacePass("techniques/shade.frag", {{"ALBEDO_TEXTURE", "1"}, {"NORMAL_MAP", "1"}})};
  };
  return t;
}

}  // namespace texbench
