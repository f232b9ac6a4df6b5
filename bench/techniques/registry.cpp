#include "techniques/registry.hpp"

#include <algorithm>
#include <cstdio>
#include <vector>

#include "core/errors.hpp"
#include "techniques/technique_list.hpp"

namespace texbench {
namespace {

// Every technique the build found (techniques/technique_list.hpp, generated), in their order.
std::vector<TechniqueInfo> build() {
  std::vector<TechniqueInfo> all = definedTechniques();
  std::sort(all.begin(), all.end(), [](const TechniqueInfo& x, const TechniqueInfo& y) { return x.order < y.order; });
  return all;
}

std::string number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

void resolveSteps(const TechniqueInfo& t, const TechniqueRequest& r, TechniqueConfig& c) {
  const std::string name(t.name);
  if (!t.steps.linear) {
    if (r.linear_steps || r.binary_steps) throw UsageError(name + " takes no --steps: it has no loop");
    return;
  }
  if (r.binary_steps && !t.steps.binary) {
    throw UsageError(name + " takes one step count (--steps N), not a binary search count");
  }
  c.linear_steps = r.linear_steps.value_or(t.steps.default_linear);
  c.binary_steps = t.steps.binary ? r.binary_steps.value_or(t.steps.default_binary) : 0;
  const auto check = [&](int s, int min, const char* which) {
    if (s < min || s > t.steps.max) {
      throw UsageError("--steps " + std::to_string(s) + " is outside " + name + "'s " + which + "range " +
                       std::to_string(min) + ".." + std::to_string(t.steps.max));
    }
  };
  check(c.linear_steps, t.steps.min, "");
  if (t.steps.binary) check(c.binary_steps, t.steps.binary_min, "binary-search ");
}

}  // namespace

std::span<const TechniqueInfo> techniques() {
  static const std::vector<TechniqueInfo> all = build();  // immutable after first use
  return all;
}

const TechniqueInfo& findTechnique(std::string_view name) {
  std::string names;
  for (const TechniqueInfo& t : techniques()) {
    if (t.name == name) return t;
    names += (names.empty() ? "" : ", ") + std::string(t.name);
  }
  throw UsageError("unknown technique '" + std::string(name) + "'; use one of " + names);
}

std::string unsupportedReason(const TechniqueInfo& t, const GlCapabilities& caps) {
  if (t.needs_tessellation && !caps.tessellation_shaders) {
    return std::string(t.name) +
           " needs tessellation shaders (GL 4.0 or GL_ARB_tessellation_shader), which " + caps.renderer +
           " lacks";
  }
  if (caps.context_version < t.min_version) {
    return std::string(t.name) + " needs GL " + toString(t.min_version) + "; the context is " +
           toString(caps.context_version);
  }
  if (t.needs_vertex_texture_fetch && caps.max_vertex_texture_units <= 0) {
    return std::string(t.name) + " needs vertex texture fetch, which " + caps.renderer + " lacks";
  }
  return {};
}

std::vector<TechniqueRequest> everyVariant(const TechniqueInfo& t) {
  std::vector<TechniqueRequest> out;
  for (const Form form : t.forms) {
    for (const bool shadow : {false, true}) {
      if (shadow && !t.has_shadow) continue;
      TechniqueRequest r;
      r.form = form;
      r.shadow = shadow;
      out.push_back(r);
    }
  }
  return out;
}

TechniqueConfig resolveTechnique(const TechniqueInfo& t, const TechniqueRequest& r) {
  const std::string name(t.name);
  TechniqueConfig c;
  resolveSteps(t, r, c);
  c.form = r.form.value_or(t.forms.front());
  if (std::find(t.forms.begin(), t.forms.end(), c.form) == t.forms.end()) {
    std::string have;
    for (Form f : t.forms) have += (have.empty() ? "" : ", ") + std::string(formName(f));
    throw UsageError(name + " has no form '" + std::string(formName(c.form)) + "'; its forms: " + have);
  }
  c.shadow = r.shadow.value_or(false);
  if (c.shadow && !t.has_shadow) throw UsageError(name + " has no self-shadowing; drop --shadow on");
  for (const ParamSpec& p : t.params) c.params.push_back({p.name, p.default_value});
  for (const auto& [key, value] : r.params) {
    const ParamSpec* p = t.param(key);
    if (!p) {
      std::string have;
      for (const ParamSpec& q : t.params) have += (have.empty() ? "" : ", ") + std::string(q.name);
      throw UsageError(name + " has no parameter '" + key + "'" +
                       (have.empty() ? "" : "; its parameters: " + have));
    }
    if (!(value >= p->min && value <= p->max)) {
      throw UsageError(key + " " + number(value) + " is outside " + name + "'s range " + number(p->min) +
                       ".." + number(p->max));
    }
    c.params[static_cast<std::size_t>(p - t.params.data())].value = value;
  }
  return c;
}

}  // namespace texbench
