#include "suite/config_spec.hpp"

#include <algorithm>
#include <cstdio>
#include <cmath>
#include <limits>
#include <map>
#include <variant>

#include "core/errors.hpp"
#include "core/parse.hpp"
#include "geometry/mapping.hpp"
#include "geometry/mesh_source.hpp"
#include "geometry/shapes.hpp"
#include "render/camera.hpp"
#include "textures/texture_source.hpp"

namespace texbench {
namespace {

// The order fields take in a canonical name, and so in every report.
constexpr std::string_view kFieldOrder[] = {"mesh",  "tess", "mapping", "texture", "texture-size",
                                            "steps", "form", "view",    "shadow",  "scale"};

struct Field {
  std::string key;
  std::vector<std::string> values;
};

std::vector<std::string> split(std::string_view text, char sep) {
  std::vector<std::string> out;
  std::size_t start = 0;
  while (true) {
    const std::size_t end = text.find(sep, start);
    out.emplace_back(
        text.substr(start, end == std::string_view::npos ? std::string_view::npos : end - start));
    if (end == std::string_view::npos) break;
    start = end + 1;
  }
  return out;
}

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t' || s.front() == '\r')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r')) s.remove_suffix(1);
  return s;
}

int integer(const std::string& key, const std::string& v) {
  const double d = parseNumber(key, v);
  // Range first: casting a double beyond int is undefined behaviour (found by fuzzing:
  // texture-size=1.6e76).
  if (!(d >= std::numeric_limits<int>::min() && d <= std::numeric_limits<int>::max()))
    throw UsageError(key + " " + quoteValue(v) + " is out of range");
  if (d != std::floor(d)) throw UsageError(key + " " + quoteValue(v) + " is not a whole number");
  return static_cast<int>(d);
}

// Applies one field's single value to the spec. The scene fields go through the parsers
// `render` uses, so a typo (`mesh=plnae`) is refused with the line and the known names before
// anything runs, not found mid-run as a failed config.
void apply(ConfigSpec& c, const TechniqueInfo& t, const std::string& key, const std::string& v) {
  if (key == "mesh") {
    parseMeshSpec(v);
    c.mesh = v;
  } else if (key == "tess")
    c.tess = integer("tess", v);
  else if (key == "mapping") {
    parseMapping(v);
    c.mapping = v;
  } else if (key == "texture") {
    parseTextureSpec(v);
    c.texture = v;
  } else if (key == "texture-size") {
    c.texture_size = integer("texture-size", v);
    validateTextureSize(c.texture_size);
  }
  else if (key == "view") {
    c.view = parseNumber("view", v);
    if (!(c.view >= 0 && c.view <= kMaxViewDegrees)) {
      char buf[64];
      std::snprintf(buf, sizeof buf, "view %g is outside 0..%g degrees", c.view, kMaxViewDegrees);
      throw UsageError(buf);
    }
  }
  else if (key == "steps") {
    const StepCounts s = parseSteps(v);
    c.request.linear_steps = s.linear;
    if (s.binary >= 0) c.request.binary_steps = s.binary;
  } else if (key == "form") {
    c.request.form = parseForm(v);
    if (!c.request.form || *c.request.form == Form::none) throw UsageError("unknown form " + quoteValue(v));
  } else if (key == "shadow")
    c.request.shadow = parseOnOff("shadow", v);
  else if (t.param(key))
    c.request.params.emplace_back(key, parseNumber(key, v));
  else
    throw UsageError("unknown field " + quoteValue(key) + " for " + std::string(t.name));
}

int rank(const std::string& key) {
  const auto it = std::find(std::begin(kFieldOrder), std::end(kFieldOrder), key);
  return static_cast<int>(it - std::begin(kFieldOrder));  // technique parameters after, by name
}

}  // namespace

std::vector<ConfigSpec> expandConfigLine(const TechniqueCatalog& catalog, std::string_view line, int& next_group) {
  const std::vector<std::string> parts = split(trim(line), ':');
  const TechniqueInfo& t = catalog.find(trim(parts.front()));
  std::vector<Field> fields;
  for (std::size_t i = 1; i < parts.size(); ++i) {
    const std::size_t eq = parts[i].find('=');
    if (eq == std::string::npos || eq == 0 || eq + 1 == parts[i].size()) {
      throw UsageError("field " + quoteValue(parts[i]) + " is not key=value");
    }
    Field f{parts[i].substr(0, eq), split(parts[i].substr(eq + 1), '|')};
    if (std::any_of(fields.begin(), fields.end(), [&](const Field& g) { return g.key == f.key; })) {
      throw UsageError("field '" + f.key + "' given twice");
    }
    fields.push_back(std::move(f));
  }
  // The product is counted before anything is expanded: one short line of sweeps can ask for
  // millions of configs, which would exhaust memory before any check said so.
  std::size_t product = 1;
  for (const Field& f : fields) {
    product = f.values.size() > kMaxSuiteConfigs / product ? kMaxSuiteConfigs + 1 : product * f.values.size();
    if (product > kMaxSuiteConfigs) break;
  }
  if (product > kMaxSuiteConfigs)
    throw UsageError("the sweeps expand to more than " + std::to_string(kMaxSuiteConfigs) +
                     " configs, texbench's limit for a suite; split the line or sweep fewer values");
  std::stable_sort(fields.begin(), fields.end(), [](const Field& a, const Field& b) {
    return rank(a.key) != rank(b.key) ? rank(a.key) < rank(b.key) : (rank(a.key) == 10 && a.key < b.key);
  });
  const auto form_sweep = std::find_if(fields.begin(), fields.end(),
                                       [](const Field& f) { return f.key == "form" && f.values.size() > 1; });
  // Cartesian product, the form varying fastest so a group's members are adjacent.
  std::vector<std::size_t> index(fields.size(), 0);
  std::vector<ConfigSpec> out;
  std::map<std::string, int> groups;  // name without the form -> group id
  while (true) {
    ConfigSpec c;
    c.technique = std::string(t.name);
    std::string name = c.technique, key_without_form = c.technique;
    for (std::size_t i = 0; i < fields.size(); ++i) {
      const std::string& v = fields[i].values[index[i]];
      apply(c, t, fields[i].key, v);
      name += ":" + fields[i].key + "=" + v;
      if (fields[i].key != "form") key_without_form += ":" + fields[i].key + "=" + v;
    }
    resolveTechnique(t, c.request);  // the technique's own checks, now rather than mid-run
    // A built-in mesh's tessellation against its range (a path's file is read when it loads).
    if (const MeshSpec mesh = parseMeshSpec(c.mesh); c.tess && std::holds_alternative<Shape>(mesh.source))
      checkTessellation(std::get<Shape>(mesh.source), *c.tess);
    c.name = name;
    if (form_sweep != fields.end()) {
      const auto [it, inserted] = groups.try_emplace(key_without_form, next_group);
      if (inserted) ++next_group;
      c.group = it->second;
    }
    out.push_back(std::move(c));
    std::size_t i = fields.size();
    while (i > 0 && ++index[i - 1] == fields[i - 1].values.size()) index[--i] = 0;
    if (i == 0) break;
  }
  return out;
}

std::vector<ConfigSpec> expandSuite(const TechniqueCatalog& catalog, std::string_view text, std::string_view source_name) {
  std::vector<ConfigSpec> out;
  int next_group = 0;
  int line_number = 0;
  for (const std::string& raw : split(text, '\n')) {
    ++line_number;
    std::string_view line = raw;
    if (const std::size_t hash = line.find('#'); hash != std::string_view::npos) line = line.substr(0, hash);
    line = trim(line);
    if (line.empty()) continue;
    try {
      // Config names go into JSON reports, which hold UTF-8 only.
      if (const std::size_t at = firstNonUtf8(line); at != std::string_view::npos)
        throw UsageError("byte " + std::to_string(at + 1) + " of the line is not UTF-8 text; save the suite as UTF-8");
      auto configs = expandConfigLine(catalog, line, next_group);
      out.insert(out.end(), configs.begin(), configs.end());
      if (out.size() > kMaxSuiteConfigs)
        throw UsageError("the suite expands to more than " + std::to_string(kMaxSuiteConfigs) +
                         " configs, texbench's limit; split it into several suites");
    } catch (const UsageError& e) {
      throw UsageError(std::string(source_name) + ":" + std::to_string(line_number) + ": " + e.what());
    }
  }
  if (out.empty()) throw UsageError(std::string(source_name) + " holds no configs");
  for (std::size_t i = 0; i < out.size(); ++i) out[i].index = static_cast<int>(i);
  return out;
}

std::vector<std::pair<std::string, std::string>> nameFields(std::string_view name) {
  std::vector<std::pair<std::string, std::string>> out;
  std::size_t start = name.find(':');
  while (start != std::string_view::npos && start < name.size()) {
    const std::size_t end = std::min(name.find(':', start + 1), name.size());
    const std::string_view part = name.substr(start + 1, end - start - 1);
    if (const std::size_t eq = part.find('='); eq != std::string_view::npos)
      out.emplace_back(part.substr(0, eq), part.substr(eq + 1));
    start = end;
  }
  return out;
}

std::string nameWithoutField(std::string_view name, std::string_view field) {
  std::string out(name.substr(0, name.find(':')));
  for (const auto& [key, value] : nameFields(name))
    if (key != field) out += ":" + key + "=" + value;
  return out;
}

std::string nameField(std::string_view name, std::string_view field) {
  for (const auto& [key, value] : nameFields(name))
    if (key == field) return value;
  return "";
}

}  // namespace texbench
