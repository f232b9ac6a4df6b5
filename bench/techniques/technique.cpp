#include "techniques/technique.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

#include "techniques/loop_defines.hpp"

namespace texbench {
namespace {
constexpr std::pair<Form, std::string_view> kFormNames[] = {
    {Form::none, "none"},
    {Form::unrolled, "unrolled"},
    {Form::constant, "const"},
    {Form::uniform, "uniform"},
    {Form::dynamic, "dynamic"},
    {Form::one_pass, "one-pass"},
    {Form::multi_pass, "multi-pass"},
};
// The loop defines of a ray march: LINEAR always, BINARY when it has a binary search, SHADOW (and
// the SHADOW switch) when self-shadowing is on. The shadow march takes the linear count; in the
// dynamic form the binary and shadow loops run their maximum count with a constant bound.
std::vector<ShaderDefine> marchDefines(const TechniqueConfig& c, bool binary) {
  std::vector<ShaderDefine> d = loopDefines("LINEAR", c.form, c.linear_steps);
  const Form fixed = c.form == Form::dynamic ? Form::constant : c.form;
  if (binary) {
    const auto b = loopDefines("BINARY", fixed, c.binary_steps);
    d.insert(d.end(), b.begin(), b.end());
  }
  if (c.shadow) {
    const auto s = loopDefines("SHADOW", fixed, c.linear_steps);
    d.insert(d.end(), s.begin(), s.end());
    d.push_back({"SHADOW", "1"});
  }
  if (c.count_steps) d.push_back({"COUNT_STEPS", "1"});
  return d;
}

}  // namespace

std::vector<PassPlan> planPasses(const TechniqueInfo& t, const TechniqueConfig& c) {
  const std::vector<ShaderDefine> march = t.marches() ? marchDefines(c, t.steps.binary) : std::vector<ShaderDefine>{};
  std::vector<ShaderDefine> switches;
  for (const ParamSpec& p : t.params)
    if (!p.switch_define.empty() && c.param(p.name) >= 0.5) switches.push_back({p.switch_define, "1"});
  std::vector<PassPlan> out;
  for (const PassSpec& pass : t.passes) {
    if (!pass.forms.empty() && std::find(pass.forms.begin(), pass.forms.end(), c.form) == pass.forms.end()) continue;
    PassPlan plan{.stages = pass.stages, .defines = march, .blend = pass.blend, .patches = pass.patches};
    plan.defines.insert(plan.defines.end(), pass.defines.begin(), pass.defines.end());
    plan.defines.insert(plan.defines.end(), switches.begin(), switches.end());
    out.push_back(std::move(plan));
  }
  return out;
}

std::string_view formName(Form form) {
  for (const auto& [f, name] : kFormNames)
    if (f == form) return name;
  return "none";
}

std::optional<Form> parseForm(std::string_view text) {
  for (const auto& [f, name] : kFormNames)
    if (name == text) return f;
  return std::nullopt;
}

std::string TechniqueInfo::formList(std::string_view separator) const {
  std::string out;
  for (const Form f : forms) {
    if (!out.empty()) out.append(separator);
    out.append(formName(f));
  }
  return out;
}

const ParamSpec* TechniqueInfo::param(std::string_view n) const {
  for (const ParamSpec& p : params)
    if (p.name == n) return &p;
  return nullptr;
}

bool TechniqueInfo::hasLoopForms() const {
  return std::find(forms.begin(), forms.end(), Form::unrolled) != forms.end();
}

double TechniqueConfig::param(std::string_view n) const {
  for (const ParamValue& p : params)
    if (p.name == n) return p.value;
  throw std::logic_error("no parameter '" + std::string(n) + "' in this technique's config");
}

double TechniqueConfig::heightScale() const {
  for (const ParamValue& p : params)
    if (p.name == "scale") return p.value;
  return 0;
}

}  // namespace texbench
