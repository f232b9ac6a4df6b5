#include "cli/list_command.hpp"

#include <nlohmann/json.hpp>

#include <cstdio>
#include <filesystem>
#include <functional>
#include <iostream>
#include <memory>
#include <optional>
#include <string>

#include "geometry/mapping.hpp"
#include "geometry/mesh_source.hpp"
#include "geometry/shapes.hpp"
#include "cli/technique_options.hpp"
#include "techniques/registry.hpp"
#include "textures/procedural.hpp"
#include "textures/texture_source.hpp"
#include "report/json_text.hpp"

namespace texbench {
namespace {

// The tessellations `list` shows triangle counts for (the default suite sweeps among them).
constexpr int kListedTess[] = {8, 64, 256, 1024};

struct ListOptions {
  bool techniques = false;
  std::vector<std::string> folders;  // --techniques DIR: a technique folder, listed with the built-ins
  bool meshes = false;
  bool textures = false;
  bool mappings = false;
  bool json = false;
};

struct BunnyCounts {
  std::uint64_t vertices = 0, triangles = 0;
  int dropped = 0;
};

// The real model's counts come from loading it: they are what a run would draw.
std::optional<BunnyCounts> bunnyCounts() {
  if (!std::filesystem::exists(kBunnyPath)) return std::nullopt;
  const LoadedMesh m = loadMesh(parseMeshSpec("bunny"));
  return BunnyCounts{m.mesh.vertices.size(), m.mesh.triangleCount(), m.mesh.dropped_degenerate};
}

nlohmann::ordered_json meshesJson() {
  nlohmann::ordered_json out = nlohmann::ordered_json::array();
  for (const ShapeInfo& s : shapes()) {
    nlohmann::ordered_json triangles;
    for (int t : kListedTess) triangles[std::to_string(t)] = shapeCounts(s.shape, t).triangles;
    out.push_back({{"name", s.name},
                   {"kind", "parametric"},
                   {"parameters", s.parameters},
                   {"min_tess", s.min_tess},
                   {"max_tess", s.max_tess},
                   {"default_tess", s.default_tess},
                   {"default_mapping", mappingName(s.default_mapping)},
                   {"default_triangles", shapeCounts(s.shape, s.default_tess).triangles},
                   {"triangles", triangles}});
  }
  nlohmann::ordered_json bunny{{"name", "bunny"},
                               {"kind", "obj"},
                               {"path", kBunnyPath},
                               {"default_mapping", mappingName(Mapping::box)}};
  if (const auto c = bunnyCounts()) {
    bunny["installed"] = true;
    bunny["vertices"] = c->vertices;
    bunny["default_triangles"] = c->triangles;
    bunny["dropped_degenerate"] = c->dropped;
  } else {
    bunny["installed"] = false;
  }
  out.push_back(bunny);
  return out;
}

void printMeshes(std::ostream& out) {
  out << "meshes (--mesh NAME, or --mesh PATH.obj; --tess N for the built-in ones)\n";
  char buf[256];
  std::snprintf(buf, sizeof buf, "  %-9s %-11s %-7s %-12s %s\n", "name", "tess range", "default", "mapping",
                "triangles at N = 8 / 64 / 256 / 1024");
  out << buf;
  for (const ShapeInfo& s : shapes()) {
    std::string counts;
    for (int t : kListedTess)
      counts += (counts.empty() ? "" : " / ") + std::to_string(shapeCounts(s.shape, t).triangles);
    const std::string range = std::to_string(s.min_tess) + ".." + std::to_string(s.max_tess);
    std::snprintf(buf, sizeof buf, "  %-9s %-11s %-7d %-12s %s\n", std::string(s.name).c_str(), range.c_str(),
                  s.default_tess, std::string(mappingName(s.default_mapping)).c_str(), counts.c_str());
    out << buf;
    out << "            " << s.parameters << '\n';
  }
  const auto c = bunnyCounts();
  std::snprintf(
      buf, sizeof buf, "  %-9s %-11s %-7s %-12s %s\n", "bunny", "fixed", "-", "box",
      c ? (std::to_string(c->triangles) + " triangles, " + std::to_string(c->vertices) + " vertices").c_str()
        : "not installed: run scripts/setup (Debian glmark2-data)");
  out << buf << "            " << kBunnyPath << '\n';
}

std::string paramsOf(const TechniqueInfo& t) {
  std::string out;
  char buf[128];
  for (const ParamSpec& p : t.params) {
    std::snprintf(buf, sizeof buf, "%s%s=%g (%g..%g)", out.empty() ? "" : ", ", std::string(p.name).c_str(),
                  p.default_value, p.min, p.max);
    out += buf;
  }
  return out;
}

nlohmann::ordered_json techniquesJson(const TechniqueCatalog& catalog) {
  nlohmann::ordered_json out = nlohmann::ordered_json::array();
  for (const TechniqueInfo& t : catalog.all()) {
    nlohmann::ordered_json forms = nlohmann::ordered_json::array();
    for (Form f : t.forms) forms.push_back(formName(f));
    nlohmann::ordered_json params = nlohmann::ordered_json::array();
    for (const ParamSpec& p : t.params) {
      params.push_back({{"name", p.name},
                        {"default", p.default_value},
                        {"min", p.min},
                        {"max", p.max},
                        {"description", p.description}});
    }
    out.push_back({{"name", t.name},
                   {"description", t.description},
                   {"min_gl", toString(t.min_version)},
                   {"needs_tessellation", t.needs_tessellation},
                   {"height_field", t.height_field},
                   {"forms", forms},
                   {"shadow", t.has_shadow},
                   {"linear_steps", t.steps.linear ? nlohmann::ordered_json(t.steps.default_linear)
                                                   : nlohmann::ordered_json()},
                   {"binary_steps", t.steps.binary ? nlohmann::ordered_json(t.steps.default_binary)
                                                   : nlohmann::ordered_json()},
                   {"params", params},
                   {"folder", t.builtIn() ? "built-in" : t.folder},
                   {"hash", t.content_hash}});
  }
  return out;
}

void printTechniques(std::ostream& out, const TechniqueCatalog& catalog) {
  out << "techniques (--technique NAME; --form, --steps, --shadow, --scale, --param name=value)\n";
  char buf[512];
  for (const TechniqueInfo& t : catalog.all()) {
    std::snprintf(buf, sizeof buf, "  %-17s %s\n", std::string(t.name).c_str(),
                  std::string(t.description).c_str());
    out << buf;
    std::string detail;
    if (t.forms.front() != Form::none) detail += "forms " + t.formList(", ");
    if (t.steps.linear) {
      detail += (detail.empty() ? "" : "; ") + std::string("steps ") +
                std::to_string(t.steps.default_linear) +
                (t.steps.binary ? "," + std::to_string(t.steps.default_binary) : "");
    }
    if (t.has_shadow) detail += (detail.empty() ? "" : "; ") + std::string("shadow");
    if (!t.params.empty()) detail += (detail.empty() ? "" : "; ") + paramsOf(t);
    if (t.min_version > GlVersion{3, 3})
      detail += (detail.empty() ? "" : "; ") + std::string("needs GL ") + toString(t.min_version);
    if (!t.builtIn()) detail += std::string(detail.empty() ? "" : "; ") + "from " + t.folder + " (" + t.content_hash + ")";
    if (!detail.empty()) out << "                    " << detail << '\n';
  }
}

void printTextures(std::ostream& out) {
  out << "textures (--texture NAME, or --texture PATH to an image: its luminance is the height)\n";
  char buf[256];
  for (const ProceduralInfo& p : procedurals()) {
    std::snprintf(buf, sizeof buf, "  %-12s %s\n", std::string(p.name).c_str(),
                  std::string(p.description).c_str());
    out << buf;
  }
  out << "  sizes: --texture-size, a power of two in " << kMinTextureSize << ".." << kMaxTextureSize
      << ", default " << kDefaultTextureSize << "\n";
}

void printMappings(std::ostream& out) {
  out << "mappings (--mapping NAME)\n";
  char buf[256];
  for (const MappingInfo& m : mappings()) {
    std::snprintf(buf, sizeof buf, "  %-12s %s\n", std::string(m.name).c_str(),
                  std::string(m.description).c_str());
    out << buf;
  }
}

int runList(ListOptions o) {
  std::erase(o.folders, std::string());  // a bare --techniques asks for the section alone
  const TechniqueCatalog catalog = loadCatalog(o.folders);
  if (!o.techniques && !o.meshes && !o.textures && !o.mappings)
    o.techniques = o.meshes = o.textures = o.mappings = true;
  if (o.json) {
    nlohmann::ordered_json j;
    if (o.techniques) j["techniques"] = techniquesJson(catalog);
    if (o.meshes) j["meshes"] = meshesJson();
    if (o.textures) {
      j["textures"] = nlohmann::ordered_json::array();
      for (const ProceduralInfo& p : procedurals())
        j["textures"].push_back({{"name", p.name}, {"description", p.description}});
      j["texture_sizes"] = {
          {"min", kMinTextureSize}, {"max", kMaxTextureSize}, {"default", kDefaultTextureSize}};
    }
    if (o.mappings) {
      j["mappings"] = nlohmann::ordered_json::array();
      for (const MappingInfo& m : mappings())
        j["mappings"].push_back({{"name", m.name}, {"description", m.description}});
    }
    std::cout << jsonText(j) << '\n';
    return 0;
  }
  bool first = true;
  const auto section = [&](bool on, const std::function<void(std::ostream&)>& print) {
    if (!on) return;
    if (!first) std::cout << '\n';
    print(std::cout);
    first = false;
  };
  section(o.techniques, [&](std::ostream& out) { printTechniques(out, catalog); });
  section(o.meshes, printMeshes);
  section(o.textures, printTextures);
  section(o.mappings, printMappings);
  return 0;
}

}  // namespace

std::function<int()> addListCommand(CLI::App& app) {
  CLI::App* cmd = app.add_subcommand("list", "List the techniques, meshes, textures and mappings");
  auto o = std::make_shared<ListOptions>();
  // A flag before technique folders existed, so a folder is its optional value: `--techniques`
  // lists the techniques, `--techniques DIR` lists them with DIR's (TEXBENCH_TECHNIQUES too).
  CLI::Option* techniques = cmd->add_option("--techniques", o->folders,
                  "Techniques with their forms, step counts and parameters; with DIR, a technique folder's too "
                  "(repeatable; default TEXBENCH_TECHNIQUES)")
      ->expected(0, 1)
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  cmd->add_flag("--meshes", o->meshes, "Built-in meshes with their tessellation ranges and triangle counts");
  cmd->add_flag("--textures", o->textures, "Built-in procedural textures");
  cmd->add_flag("--mappings", o->mappings, "Texture-coordinate mappings");
  cmd->add_flag("--json", o->json, "Print one JSON object instead of text");
  return [cmd, o, techniques]() -> int {
    if (!cmd->parsed()) return -1;
    o->techniques = techniques->count() > 0;
    return runList(*o);
  };
}

}  // namespace texbench
