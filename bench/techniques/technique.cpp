#include "techniques/technique.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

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
}  // namespace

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
