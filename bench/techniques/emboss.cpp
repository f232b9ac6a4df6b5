// emboss: emboss bump mapping, in the classic three-pass blended form and in one pass.
#include "techniques/registry_entries.hpp"

namespace texbench {

TechniqueInfo embossTechnique() {
  TechniqueInfo t;
  t.name = "emboss";
  t.description = "emboss bump mapping: height and shifted inverted height summed, times the lit albedo";
  t.maps = kAlbedoMap | kEmbossMap;
  t.params = {{"shift", 1.0, 0.0, 8.0, "shift of the inverted copy towards the light, in texels"}};
  t.forms = {Form::one_pass, Form::multi_pass};
  t.plan = [](const TechniqueConfig& c) {
    if (c.form == Form::one_pass)
      return std::vector<PassPlan>{surfacePass("techniques/emboss.frag", {{"EMBOSS_PASS", "0"}})};
    PassPlan first = surfacePass("techniques/emboss.frag", {{"EMBOSS_PASS", "1"}});
    PassPlan second = surfacePass("techniques/emboss.frag", {{"EMBOSS_PASS", "2"}});
    second.blend = Blend::add;
    PassPlan third = surfacePass("techniques/emboss.frag", {{"EMBOSS_PASS", "3"}});
    third.blend = Blend::modulate2x;
    return std::vector<PassPlan>{first, second, third};
  };
  return t;
}

}  // namespace texbench
