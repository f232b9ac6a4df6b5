// pom: parallax occlusion mapping (Tatarchuk 2006), layer count by view angle in the dynamic
// form, optional soft self-shadow.
#include "techniques/plans.hpp"

namespace texbench {

TechniqueInfo pomTechnique() {
  return {
      .name = "pom",
      .description = "parallax occlusion mapping (Tatarchuk 2006): steep parallax plus a linear intersection",
      .order = 120,
      .maps = kAlbedoMap | kHeightMap | kNormalMap,
      .height_field = true,
      .has_shadow = true,
      .params = {scaleParam()},
      .steps = {.linear = true, .default_linear = 32},  // dynamic: 32 at grazing down to 8 head-on
      .forms = {Form::dynamic, Form::uniform, Form::constant, Form::unrolled},
      .plan =
          [](const TechniqueConfig& c) {
            std::vector<ShaderDefine> d = marchDefines(c, false);
            d.push_back({"OCCLUSION", "1"});
            return std::vector<PassPlan>{surfacePass("techniques/steep.frag", d)};
          },
  };
}

}  // namespace texbench
