#include "techniques/technique.hpp"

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

double TechniqueInfo::value(const TechniqueConfig& c, std::string_view n) const {
  for (std::size_t i = 0; i < params.size(); ++i)
    if (params[i].name == n) return i < c.params.size() ? c.params[i] : params[i].default_value;
  return 0;
}

}  // namespace texbench
