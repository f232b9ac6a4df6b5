#include "suite/suites.hpp"

#include <algorithm>
#include <charconv>
#include <initializer_list>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "core/errors.hpp"
#include "core/input_file.hpp"
#include "core/pattern.hpp"

namespace texbench {
namespace {

// The techniques with loop forms (the ray marches), in their order: derived, never listed.
std::vector<const TechniqueInfo*> loopTechniques(std::span<const TechniqueInfo> all) {
  std::vector<const TechniqueInfo*> out;
  for (const TechniqueInfo& t : all)
    if (t.hasLoopForms()) out.push_back(&t);
  return out;
}

// A form sweep's members, unrolled first where there is one: a group's ratios are to its first
// member, and uniform/unrolled and const/unrolled are the ratios people ask about (what a
// uniform-bound or const-bound loop costs against the compiler's best case).
std::string pairedForms(const TechniqueInfo& t) {
  std::string first, rest;
  for (Form f : t.forms) {
    std::string& into = f == Form::unrolled ? first : rest;
    into += (into.empty() ? "" : "|") + std::string(formName(f));
  }
  return first.empty() ? rest : rest.empty() ? first : first + "|" + rest;
}

// `list` ("8|16|32", "8,4|16,6") without the counts a technique's range refuses: a folder's
// technique may take fewer steps than the built-ins. ":steps=..." or "" when none is left (its
// default count then).
std::string stepsField(const TechniqueInfo& t, std::string_view list) {
  std::string kept;
  std::size_t pos = 0;
  while (pos <= list.size()) {
    std::size_t end = list.find('|', pos);
    if (end == std::string_view::npos) end = list.size();
    const std::string item(list.substr(pos, end - pos));
    pos = end + 1;
    const std::size_t comma = item.find(',');
    const int linear = std::stoi(item.substr(0, comma));
    const int binary = comma == std::string::npos ? -1 : std::stoi(item.substr(comma + 1));
    if (linear < t.steps.min || linear > t.steps.max) continue;
    if (binary >= 0 && (binary < t.steps.binary_min || binary > t.steps.max)) continue;
    kept += (kept.empty() ? "" : "|") + item;
  }
  return kept.empty() ? "" : ":steps=" + kept;
}

// The forms of `wanted` ("unrolled|const") the technique has, as a form field.
std::string formsField(const TechniqueInfo& t, std::initializer_list<Form> wanted) {
  std::string kept;
  for (const Form f : wanted)
    if (std::find(t.forms.begin(), t.forms.end(), f) != t.forms.end())
      kept += (kept.empty() ? "" : "|") + std::string(formName(f));
  return kept.empty() ? "" : ":form=" + kept;
}

std::string allTechniquesOnce(std::span<const TechniqueInfo> all) {
  std::string s;
  for (const TechniqueInfo& t : all) {
    std::string line(t.name);
    line += ":view=45";
    if (t.forms.size() > 1) line += ":form=" + pairedForms(t);
    s += line + "\n";
  }
  return s;
}

std::string defaultSuite(std::span<const TechniqueInfo> all) {
  std::string s = "# every technique on three meshes at three tessellations\n";
  for (const TechniqueInfo& t : all) {
    for (const char* mesh : {"plane", "sphere", "torus"})
      s += std::string(t.name) + ":mesh=" + mesh + ":tess=8|64|256:view=45\n";
  }
  s += "# every loop form at three step counts on the plane, at the default count on the torus\n";
  for (const TechniqueInfo* t : loopTechniques(all)) {
    const std::string name(t->name), forms = pairedForms(*t);
    const std::string steps = stepsField(*t, t->steps.binary ? "8,4|16,6|32,8" : "8|16|32");
    s += name + ":mesh=plane" + steps + ":form=" + forms + ":view=45\n";
    s += name + ":mesh=torus:form=" + forms + ":view=45\n";
  }
  s += "# emboss's two forms\nemboss:mesh=plane|torus:form=one-pass|multi-pass:view=45\n";
  return s;
}

std::string fullSuite(std::span<const TechniqueInfo> all) {
  std::string s = defaultSuite(all);
  s += "# views and textures\n";
  for (const TechniqueInfo& t : all) {
    s += std::string(t.name) + ":texture=bricks|four-shapes|rock:view=0|45|75|85\n";
  }
  for (const TechniqueInfo& t : all)
    if (t.has_shadow) s += std::string(t.name) + ":shadow=on:form=" + pairedForms(t) + ":view=45|75\n";
  s += "bump:mesh=bunny:view=45\nnormal:mesh=bunny:view=45\nprocedural:mesh=bunny:view=45\n";
  return s;
}

// Every height-field technique on the plane with the three textures at four views, the loop
// techniques at four step counts in their default form, and each loop form once (paired): what
// `run --fidelity` measures quality against cost on.
std::string fidelitySuite(std::span<const TechniqueInfo> all) {
  std::string s = "# run with --fidelity: every height-field technique, plane, 3 textures, 4 views\n";
  const std::string where = ":texture=four-shapes|bricks|rock:view=0|45|75|85";
  for (const TechniqueInfo& t : all) {
    if (!t.height_field) continue;
    if (!t.steps.linear) {
      s += std::string(t.name) + where + "\n";
      continue;
    }
    const std::string steps = stepsField(t, t.steps.binary ? "4,1|10,5|32,8|64,8" : "8|16|32|64");
    s += std::string(t.name) + where + steps + "\n";
    s += std::string(t.name) + ":texture=four-shapes:view=45:form=" + pairedForms(t) + "\n";
  }
  return s;
}

// What `texbench claims` tests, and no more (run with --fidelity and --count-steps): the
// per-pixel techniques side by side on one plane, displacement over tessellation, parallax over
// views, every loop form of the marches at three step counts, relief without its binary search.
std::string claimsSuite() {  // the built-ins's claims, whatever else is known
  std::string s = "# texbench claims: run with --fidelity --count-steps\n";
  for (const char* name : {"texture", "normal", "bump", "relief"})
    s += std::string(name) + ":mesh=plane:tess=64:view=45\n";
  s += "emboss:mesh=plane:tess=64:form=" + pairedForms(findTechnique("emboss")) + ":view=45\n";
  const std::span<const TechniqueInfo> all = techniques();
  s += "parallax:mesh=plane:tess=64:view=0|45|75|85\n";
  s += "displacement:mesh=plane:tess=8|64|256:view=45\n";
  for (const TechniqueInfo* t : loopTechniques(all)) {
    const std::string steps = t->steps.binary ? "8,4|16,6|32,8" : "8|16|32";
    s += std::string(t->name) + ":mesh=plane:steps=" + steps + ":form=" + pairedForms(*t) + ":view=45\n";
  }
  s += "relief:mesh=plane:tess=64:steps=16,0|16,6:view=45\ncone:mesh=plane:tess=64:steps=16,0|16,6:view=45\n";
  return s;
}

// Every ray march's unrolled and const forms at a ladder of step budgets on one plane: what
// `texbench compile` fits its cost per linear and per binary step to (compile/step_costs.hpp),
// and where spilling and dropped SIMD widths begin. Linear budgets 4 to 128 at the default binary
// count's neighbour 4; binary budgets 1 to 16 at 16 linear steps.
std::string stepsSuite(std::span<const TechniqueInfo> all) {
  std::string s = "# texbench compile: each march's cost per step, unrolled (and const: does the compiler unroll it?)\n";
  for (const TechniqueInfo* t : loopTechniques(all)) {
    const std::string head =
        std::string(t->name) + ":mesh=plane" + formsField(*t, {Form::unrolled, Form::constant}) + ":view=45";
    for (const std::string_view ladder : t->steps.binary ? std::vector<std::string_view>{"4,4|8,4|16,4|32,4|64,4|128,4",
                                                                                         "16,1|16,2|16,8|16,16"}
                                                         : std::vector<std::string_view>{"4|8|16|32|64|128"})
      if (const std::string steps = stepsField(*t, ladder); !steps.empty()) s += head + steps + "\n";
  }
  return s;
}

// What `texbench frontier` answers from (run with --fidelity --count-steps, then `texbench
// compile --suite frontier --steps-from RUN`): every height-field technique over a ladder of
// the budget that buys its quality, at the views where the techniques part (head-on, 45, grazing
// 75), on the plane the papers assume and on a sphere (a curved surface). The marches at linear
// budgets 4 to 64 (binary 0 to 8 where they have a binary search: a ladder the compile's step
// fit can solve, the binary count moving apart from the linear), unrolled and uniform (dynamic
// where there is one) on the plane; on the sphere unrolled at three of those budgets (the fit
// takes the plane's ladder: a program does not depend on its mesh); displacement over the
// mesh's tessellation, tessellation shaders over their level (1 to 32: the level a patch of the
// tess-16 plane needs for a vertex per texel of a 512 map); the others once.
std::string frontierSuite(std::span<const TechniqueInfo> all) {
  std::string s = "# texbench frontier: run with --fidelity --count-steps, compile with --steps-from RUN\n";
  for (const TechniqueInfo& t : all) {
    if (!t.height_field) continue;
    for (const char* mesh : {"plane", "sphere"}) {
      const bool plane = std::string_view(mesh) == "plane";
      std::string line = std::string(t.name) + ":mesh=" + mesh;
      if (t.marches()) {
        line += plane ? stepsField(t, t.steps.binary ? "4,0|8,2|16,4|32,6|64,8" : "4|8|16|32|64")
                      : stepsField(t, t.steps.binary ? "4,0|16,4|64,8" : "4|16|64");
        line += plane ? formsField(t, {Form::unrolled, Form::uniform, Form::dynamic})
                      : formsField(t, {Form::unrolled});
      } else if (t.param("level") != nullptr) {
        line += ":tess=16:level=1|2|4|8|16|32";  // triangles grow with the level squared
      } else if (t.needs_vertex_texture_fetch) {
        line += plane ? ":tess=16|32|64|128|256" : ":tess=32|64|128|256|512";  // the reference: 512, 1024
      }
      s += line + ":view=0|45|75\n";
    }
  }
  return s;
}

std::string readFile(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) {
    std::string names;
    for (const BuiltinSuite& b : builtinSuites(builtinCatalog())) names.append(names.empty() ? "" : ", ").append(b.name);
    throw UsageError("no suite '" + path + "': use one of " + names + " or a suite file's path");
  }
  return readInputFile(path);
}

}  // namespace

std::vector<BuiltinSuite> builtinSuites(const TechniqueCatalog& catalog) {
  const std::span<const TechniqueInfo> all = catalog.all();
  return {
      {"quick", "every technique once, loop and emboss forms paired (about a minute)", allTechniquesOnce(all)},
      {"default",
       "every technique on plane, sphere and torus at 3 tessellations; every loop form at 3 step counts",
       defaultSuite(all)},
      {"full", "default, plus every technique at 4 views on 3 textures, shadows, and bunny", fullSuite(all)},
      {"fidelity",
       "every height-field technique on the plane, 3 textures, 4 views, 4 step counts, each loop form "
       "(--fidelity)",
       fidelitySuite(all)},
      {"claims",
       "what texbench claims tests: per-pixel techniques side by side, displacement's meshes, parallax's "
       "views, "
       "loop forms at 3 step counts, relief and cone without binary search (--fidelity --count-steps)",
       claimsSuite()},
      {"frontier",
       "every height-field technique over a ladder of step budgets (tessellations, levels), each loop form, at "
       "views 0, 45, 75 on the plane and the sphere (--fidelity --count-steps; texbench frontier)",
       frontierSuite(all)},
      {"steps",
       "every ray march unrolled and const-bound at step budgets 4 to 128 (texbench compile: cost per step, "
       "where spilling begins)",
       stepsSuite(all)},
  };
}

std::vector<ConfigSpec> loadSuite(const TechniqueCatalog& catalog, std::string_view name_or_path) {
  for (const BuiltinSuite& b : builtinSuites(catalog))
    if (b.name == name_or_path) return expandSuite(catalog, b.text, b.name);
  const std::string path(name_or_path);
  return expandSuite(catalog, readFile(path), path);
}

std::vector<ConfigSpec> filterConfigs(std::vector<ConfigSpec> configs, const Pattern& pattern) {
  std::set<int> groups;
  for (const ConfigSpec& c : configs)
    if (c.group >= 0 && pattern.search(c.name)) groups.insert(c.group);
  std::erase_if(configs, [&](const ConfigSpec& c) {
    return !(pattern.search(c.name) || (c.group >= 0 && groups.count(c.group)));
  });
  return configs;
}

Shard parseShard(std::string_view text) {
  const std::size_t slash = text.find('/');
  if (slash == std::string_view::npos) throw UsageError("--shard '" + std::string(text) + "' is not I/N");
  const auto number = [&](std::string_view part) {
    int v = 0;
    const auto [ptr, ec] = std::from_chars(part.data(), part.data() + part.size(), v);
    if (ec != std::errc() || ptr != part.data() + part.size() || part.empty() || v < 1) {
      throw UsageError("--shard '" + std::string(text) + "' is not I/N with 1 <= I <= N");
    }
    return v;
  };
  const int i = number(text.substr(0, slash)), n = number(text.substr(slash + 1));
  if (i > n)
    throw UsageError("--shard " + std::string(text) + ": shards are numbered 1.." + std::to_string(n));
  return {i - 1, n};
}

std::vector<std::vector<std::size_t>> measurementUnits(const std::vector<ConfigSpec>& configs) {
  std::vector<std::vector<std::size_t>> units;
  std::map<int, std::size_t> unit_of_group;
  for (std::size_t i = 0; i < configs.size(); ++i) {
    if (configs[i].group < 0) {
      units.push_back({i});
      continue;
    }
    const auto [it, inserted] = unit_of_group.try_emplace(configs[i].group, units.size());
    if (inserted) units.emplace_back();
    units[it->second].push_back(i);
  }
  return units;
}

std::vector<ConfigSpec> shardConfigs(const std::vector<ConfigSpec>& configs, Shard shard) {
  const auto units = measurementUnits(configs);
  std::vector<std::size_t> keep;
  for (std::size_t u = static_cast<std::size_t>(shard.index); u < units.size();
       u += static_cast<std::size_t>(shard.count))
    keep.insert(keep.end(), units[u].begin(), units[u].end());
  std::sort(keep.begin(), keep.end());  // suite order
  std::vector<ConfigSpec> out;
  for (std::size_t i : keep) out.push_back(configs[i]);
  return out;
}

}  // namespace texbench
