#pragma once
// One benchmark configuration as one glmark2-like string,
//   relief:mesh=plane:tess=16:steps=16,5:view=45:form=uniform
// where every parameter of `texbench render` can be a field, and `|` sweeps a field:
//   relief:tess=8|64|256:form=unrolled|uniform
// A sweep over `form` makes the configs a paired group: measured interleaved, their ratios to
// the group's first member reported.
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "techniques/registry.hpp"

namespace texbench {

struct ConfigSpec {
  std::string technique;
  std::string mesh = "plane";
  std::optional<int> tess;
  std::string mapping;
  std::string texture = "bricks";
  int texture_size = 512;
  double view = 0;
  TechniqueRequest request;  // steps, form, shadow, scale and other parameters
  int group = -1;            // paired group (a form sweep), -1 when alone
  int index = -1;            // position in the expanded suite (before --filter/--shard)
  std::string name;          // canonical: fixed field order, only the fields given
};

// The most configs one suite may expand to (about 10 days of measuring at 10 s a config): a
// larger one is refused before it is expanded.
inline constexpr std::size_t kMaxSuiteConfigs = 100000;

// Parses and expands one line (no comments). Throws UsageError naming the field or value:
// unknown technique or field, a value that does not parse, a technique that rejects it.
// `next_group` numbers paired groups across a suite.
std::vector<ConfigSpec> expandConfigLine(const TechniqueCatalog& catalog, std::string_view line, int& next_group);

// A suite: one config string a line; blank lines and `#` comments ignored. Errors name the line.
std::vector<ConfigSpec> expandSuite(const TechniqueCatalog& catalog, std::string_view text, std::string_view source_name);

// A canonical name without one of its fields ("relief:steps=16,5:view=45", "view" ->
// "relief:steps=16,5"): a name's fields are split at ':', which no value can hold, so this is
// exact. The name itself when it has no such field.
std::string nameWithoutField(std::string_view name, std::string_view field);
// Every field of a canonical name, in order, as (key, value) ("relief:steps=16,5:view=45" ->
// {steps, 16,5}, {view, 45}); the technique before the first ':' is not a field.
std::vector<std::pair<std::string, std::string>> nameFields(std::string_view name);
// The value of one of a canonical name's fields ("relief:steps=16,5", "steps" -> "16,5"); empty
// when it has none (a value is never empty).
std::string nameField(std::string_view name, std::string_view field);

}  // namespace texbench
