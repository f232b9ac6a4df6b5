// emboss: emboss bump mapping, in the classic three-pass blended form and in one pass.
#include "techniques/plans.hpp"

namespace texbench {

TechniqueInfo embossTechnique() {
  return {
      .name = "emboss",
      .description = "emboss bump mapping: height and shifted inverted height summed, times the lit albedo",
      .order = 50,
      .maps = kAlbedoMap | kEmbossMap,
      .params = {{.name = "shift",
                  .default_value = 1.0,
                  .min = 0.0,
                  .max = 8.0,
                  .description = "shift of the inverted copy towards the light, in texels",
                  .uniform = "u_emboss_shift"}},
      .forms = {Form::one_pass, Form::multi_pass},
      .plan =
          [](const TechniqueConfig& c) {
            if (c.form == Form::one_pass)
              return std::vector<PassPlan>{surfacePass("techniques/emboss.frag", {{"EMBOSS_PASS", "0"}})};
            PassPlan first = surfacePass("techniques/emboss.frag", {{"EMBOSS_PASS", "1"}});
            PassPlan second = surfacePass("techniques/emboss.frag", {{"EMBOSS_PASS", "2"}});
            second.blend = Blend::add;
            PassPlan third = surfacePass("techniques/emboss.frag", {{"EMBOSS_PASS", "3"}});
            third.blend = Blend::modulate2x;
            return std::vector<PassPlan>{first, second, third};
          },
  };
}

}  // namespace texbench
