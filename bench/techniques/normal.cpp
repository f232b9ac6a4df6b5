// normal: tangent-space normal mapping (Peercy 1997, "Dot3").
#include "techniques/plans.hpp"

namespace texbench {

TechniqueInfo normalTechnique() {
  return {
      .name = "normal",
      .description = "tangent-space normal mapping (Peercy 1997): n = 2 * tex.rgb - 1 through the TBN frame",
      .order = 60,
      .maps = kAlbedoMap | kNormalMap,
      .height_field = true,      // its normal map is the height field's, derived for `scale`
      .params = {scaleParam()},  // the relief the normal map is derived for
      .plan =
          [](const TechniqueConfig&) {
            return std::vector<PassPlan>{
                surfacePass("techniques/shade.frag", {{"ALBEDO_TEXTURE", "1"}, {"NORMAL_MAP", "1"}})};
          },
  };
}

}  // namespace texbench
