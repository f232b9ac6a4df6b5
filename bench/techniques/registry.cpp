#include "techniques/registry.hpp"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <map>
#include <memory>
#include <stdexcept>
#include <vector>

#include "core/embedded_files.hpp"
#include "core/errors.hpp"
#include "techniques/manifest.hpp"

namespace texbench {
namespace {

// Every folder under shaders/techniques/ is a built-in: its files as embedded, read through the
// same techniqueFromFiles a user's folder goes through.
std::vector<TechniqueInfo> builtins() {
  constexpr std::string_view root = "techniques/";
  std::map<std::string, std::shared_ptr<ShaderFiles>, std::less<>> folders;
  for (const EmbeddedFile& f : embeddedShaderFiles()) {
    if (!f.path.starts_with(root)) continue;
    const std::string_view rest = f.path.substr(root.size());
    const std::size_t slash = rest.find('/');
    if (slash == std::string_view::npos) continue;
    auto& files = folders[std::string(rest.substr(0, slash))];
    if (!files) {
      files = std::make_shared<ShaderFiles>();
      files->label = "shaders/techniques/" + std::string(rest.substr(0, slash)) + "/";
    }
    files->files.emplace(std::string(rest.substr(slash + 1)), std::string(f.text));
  }
  std::vector<TechniqueInfo> out;
  for (auto& [name, files] : folders) {
    out.push_back(techniqueFromFiles(files));
    out.back().embedded = true;  // built and tested with this executable: not rebuilt at each start
    if (out.back().name != name)
      throw std::logic_error("shaders/techniques/" + name + "/ names its technique '" + out.back().name + "'");
  }
  return out;
}

// The built-ins of a shaders/ tree on disk, each with that tree's common/ pieces.
std::vector<TechniqueInfo> builtinsFrom(const std::string& dir, const ShaderFiles& common) {
  namespace fs = std::filesystem;
  std::error_code ec;
  std::vector<std::string> names;
  fs::directory_iterator it(dir + "/techniques", ec);
  for (; !ec && it != fs::directory_iterator(); it.increment(ec))
    if (it->is_directory(ec) && !it->path().filename().string().starts_with(".")) names.push_back(it->path().filename().string());
  if (ec) throw UsageError("--shaders " + dir + "/techniques cannot be read: " + ec.message());
  std::sort(names.begin(), names.end());
  std::vector<TechniqueInfo> out;
  for (const std::string& name : names) {
    auto files = readShaderFolder(dir + "/techniques/" + name, dir + "/techniques/" + name + "/", ShaderFolder::shaders_tree);
    for (const auto& [file, text] : common.files) files->files.insert_or_assign("common/" + file, text);
    files->common_label = common.label;
    out.push_back(techniqueFromFiles(files));
    if (out.back().name != name)
      throw UsageError("--shaders " + dir + ": techniques/" + name + "/ names its technique '" + out.back().name + "'");
  }
  return out;
}

void sortByOrder(std::vector<TechniqueInfo>& all) {
  std::stable_sort(all.begin(), all.end(), [](const TechniqueInfo& x, const TechniqueInfo& y) {
    return x.order != y.order ? x.order < y.order : x.name < y.name;
  });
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

const TechniqueCatalog& builtinCatalog() {
  // Read once, immutable after, like the embedded files: every other catalog copies from it.
  static const TechniqueCatalog catalog{TechniqueCatalog::Embedded{}};
  return catalog;
}

TechniqueCatalog::TechniqueCatalog(Embedded) : all_(builtins()) {
  sortByOrder(all_);
}

TechniqueCatalog::TechniqueCatalog(const std::vector<std::string>& folders, const std::string& shaders_dir)
    : folders_(folders) {
  std::shared_ptr<ShaderFiles> common;
  if (!shaders_dir.empty()) {
    std::error_code ec;
    if (!std::filesystem::is_directory(shaders_dir + "/common", ec) || !std::filesystem::is_directory(shaders_dir + "/techniques", ec))
      throw UsageError("--shaders " + shaders_dir + " has no techniques/ and common/: give a texbench source tree's shaders/");
    common = readShaderFolder(shaders_dir + "/common", shaders_dir + "/common/", ShaderFolder::shaders_tree);
    all_ = builtinsFrom(shaders_dir, *common);
  } else {
    const std::span<const TechniqueInfo> known = builtinCatalog().all();
    all_.assign(known.begin(), known.end());
  }
  for (const std::string& folder : folders) {
    TechniqueInfo t = loadTechniqueFolder(folder, common.get());
    for (const TechniqueInfo& other : all_) {
      if (other.name != t.name) continue;
      throw UsageError(other.builtIn()
                           ? folder + "/technique.toml: name '" + t.name + "' is a built-in technique's; rename yours"
                           : "technique '" + t.name + "' is in two folders, " + other.folder + " and " + folder +
                                 "; give one of them");
    }
    all_.push_back(std::move(t));
  }
  sortByOrder(all_);
}

const TechniqueInfo& TechniqueCatalog::find(std::string_view name) const {
  std::string names;
  for (const TechniqueInfo& t : all_) {
    if (t.name == name) return t;
    names += (names.empty() ? "" : ", ") + t.name;
  }
  throw UsageError("unknown technique '" + std::string(name) + "'; use one of " + names +
                   (folders_.empty() ? " (or a folder of your own with --techniques DIR)" : ""));
}

std::string unsupportedReason(const TechniqueInfo& t, const GlCapabilities& caps) {
  if (t.needs_tessellation && !caps.tessellation_shaders) {
    if (caps.gles)
      return std::string(t.name) + " needs tessellation shaders, which GL ES has from 3.2; " + caps.renderer +
             "'s context is GL ES " + toString(caps.context_version);
    return std::string(t.name) +
           " needs tessellation shaders (GL 4.0 or GL_ARB_tessellation_shader), which " + caps.renderer +
           " lacks";
  }
  // On GL ES, a technique's desktop version says what its GLSL is: 3.30 programs are GLSL ES
  // 3.00 too (the tests validate every built-in as both), 4.00 ones only for tessellation.
  const GlVersion es_reach = t.needs_tessellation ? GlVersion{4, 0} : GlVersion{3, 3};
  if (caps.gles && t.min_version > es_reach)
    return std::string(t.name) + " needs desktop GL " + toString(t.min_version) +
           ", which a GL ES context does not stand for (GL 3.3's programs run on GL ES, 4.0's tessellation on GL ES 3.2)";
  if (!caps.gles && caps.context_version < t.min_version) {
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
