#include "cli/technique_options.hpp"

#include <cstdlib>
#include <map>
#include <set>

#include "core/errors.hpp"
#include "gl/program.hpp"
#include "render/technique_program.hpp"
#include "report/run_reader.hpp"

namespace texbench {

void addTechniquesOption(CLI::App& cmd, std::vector<std::string>& folders) {
  cmd.add_option("--techniques", folders,
                 "A folder holding a technique of your own (technique.toml and its GLSL); repeatable. "
                 "Default: TEXBENCH_TECHNIQUES, folders separated by ':'");
}

std::vector<std::string> techniqueFolders(const std::vector<std::string>& given) {
  if (!given.empty()) return given;
  std::vector<std::string> out;
  const char* env = std::getenv("TEXBENCH_TECHNIQUES");
  if (!env) return out;
  const std::string text(env);
  if (text.empty())  // as an empty --techniques is: '' is never meant for "none"
    throw UsageError("TEXBENCH_TECHNIQUES is set but empty; name technique folders, or unset it");
  // Arguments are checked in main(); the variable's folders go into meta.json just the same.
  if (firstNonUtf8(text) != std::string::npos)
    throw UsageError("TEXBENCH_TECHNIQUES is not UTF-8 text; texbench's reports are JSON: give the folders in UTF-8");
  std::size_t pos = 0;
  while (pos <= text.size()) {
    std::size_t end = text.find(':', pos);
    if (end == std::string::npos) end = text.size();
    if (end > pos) out.push_back(text.substr(pos, end - pos));  // "a::b" and a trailing ':' name nothing
    pos = end + 1;
  }
  return out;
}

TechniqueCatalog loadCatalog(const std::vector<std::string>& given, const std::string& shaders_dir) {
  return TechniqueCatalog(techniqueFolders(given), shaders_dir);
}

nlohmann::ordered_json techniquesMeta(const TechniqueCatalog& catalog, const std::vector<ConfigSpec>& configs) {
  std::set<std::string> used;
  for (const ConfigSpec& c : configs) used.insert(c.technique);
  nlohmann::ordered_json out = nlohmann::ordered_json::object();
  for (const TechniqueInfo& t : catalog.all()) {
    if (!used.count(t.name)) continue;
    out[t.name] = {{"folder", t.builtIn() ? "built-in" : t.folder}, {"hash", t.content_hash}};
  }
  return out;
}


namespace {

// Builds each pass's program (discarded); a compile error becomes the user's one line.
void buildFolderPasses(const TechniqueInfo& t, const std::vector<std::vector<ShaderSource>>& passes,
                       const std::string& what) {
  try {
    for (const auto& pass : passes) (void)buildProgram(pass);
  } catch (const ShaderError& e) {
    // "<file> failed to compile:" then one diagnostic a line, each already "file:line: ...".
    const std::string text = e.what();
    const std::size_t nl = text.find('\n');
    const std::string first = nl == std::string::npos ? text : text.substr(nl + 1, text.find('\n', nl + 1) - nl - 1);
    throw UsageError(first + " (technique " + t.name + " from " + (t.builtIn() ? "the --shaders tree" : t.folder) + ", " +
                     what + ")");
  }
}

}  // namespace

void checkFolderProgram(const TechniqueInfo& t, const TechniqueConfig& c, const std::string& what) {
  if (!t.embedded) buildFolderPasses(t, assembleTechnique(t, c), what);
}

void checkFolderPrograms(const TechniqueCatalog& catalog, const std::vector<ConfigSpec>& configs, bool count_steps) {
  std::set<std::string> built;  // by the final sources' hash: a sweep of views builds once
  for (const ConfigSpec& spec : configs) {
    const TechniqueInfo& t = catalog.find(spec.technique);
    if (t.embedded) continue;  // a --shaders tree's built-ins are GLSL from outside as a folder's is
    TechniqueConfig c = resolveTechnique(t, spec.request);
    // With --count-steps a march's counting program is built after the timed frames: it too.
    for (const bool counting : {false, true}) {
      if (counting && !(count_steps && t.marches())) continue;
      c.count_steps = counting;
      const std::vector<std::vector<ShaderSource>> passes = assembleTechnique(t, c);
      std::vector<ShaderSource> all;
      for (const auto& pass : passes) all.insert(all.end(), pass.begin(), pass.end());
      if (built.insert(sourceHash(all)).second)
        buildFolderPasses(t, passes, "config " + spec.name + (counting ? ", its step-counting program" : ""));
    }
  }
}


void requireOneVersion(const TechniqueCatalog& catalog, const std::vector<RunData>& runs) {
  std::map<std::string, std::pair<std::string, std::string>> seen;  // name -> (hash, run dir)
  for (const RunData& run : runs) {
    const auto techniques = run.meta.find("techniques");
    if (techniques == run.meta.end() || !techniques->is_object()) continue;  // a run before versions were kept
    for (const auto& [name, entry] : techniques->items()) {
      if (!entry.is_object() || !entry.contains("hash") || !entry["hash"].is_string()) continue;
      const std::string hash = entry["hash"].get<std::string>();
      for (const TechniqueInfo& t : catalog.all())
        if (!t.builtIn() && t.name == name && t.content_hash != hash)
          throw UsageError(run.dir + " measured " + name + " version " + hash.substr(0, 8) + ", but --techniques " +
                           t.folder + " is version " + t.content_hash.substr(0, 8) +
                           ": measure it again, or leave --techniques out");
      const auto [it, fresh] = seen.try_emplace(name, hash, run.dir);
      if (!fresh && it->second.first != hash)
        throw UsageError(it->second.second + " and " + run.dir + " measured two versions of " + name + " (" +
                         it->second.first.substr(0, 8) + " and " + hash.substr(0, 8) +
                         "): side by side they would read as one; measure every run with one version");
    }
  }
}

}  // namespace texbench
