#include "cli/new_technique_command.hpp"

#include <unistd.h>

#include <filesystem>
#include <iostream>
#include <memory>
#include <set>
#include <string>

#include "core/atomic_file.hpp"
#include "core/embedded_files.hpp"
#include "core/errors.hpp"
#include "techniques/manifest.hpp"
#include "techniques/registry.hpp"

namespace texbench {
namespace {

namespace fs = std::filesystem;

struct NewTechniqueOptions {
  std::string name;
  std::string from = "relief";
  std::string out;
};

// What every key of technique.toml does, put at the head of every manifest written: the
// reference a user has at hand when editing (docs/techniques.md, "Your own technique", has it
// too, with examples).
constexpr std::string_view kKeyGuide = R"(# technique.toml: what texbench knows of this technique (docs/techniques.md, "Your own
# technique"). Every key texbench does not know is refused, so a misspelt one cannot pass.
#   name          the technique's name in suites, --technique and reports: a-z, 0-9, '-';
#                 not a built-in's
#   description   one line, shown by texbench list
#   order         its place in lists and the built-in suites (built-ins 0..150; default 1000)
#   min_gl        the GL version it needs, "3.3" (default) to "4.6"
#   needs         ["tessellation"] (tessellation shaders), ["vertex-texture-fetch"]
#   maps          the textures it samples: albedo, height, normal, emboss, cone
#   height_field  true: it shades the height field, takes `scale`, and --fidelity measures it
#                 against the height field as real geometry
#   shadow        true: a self-shadowing march (--shadow on; SHADOW and REPEAT_SHADOW defined)
#   forms         its variants, the first the default: loop forms unrolled, const, uniform,
#                 dynamic (need a [march]); one-pass, multi-pass; or none
#   [march]       a ray march: steps (default count), min_steps, max_steps, binary_steps (a
#                 binary search's default count), min_binary_steps. Its GLSL writes each loop as
#                 REPEAT_LINEAR(body) / REPEAT_BINARY(body) and counts with STEPS_LINEAR, so
#                 every loop form and --count-steps come from texbench (common/loops.glsl).
#   [[param]]     a parameter (--param name=value, a suite's name=value): name, default, min,
#                 max, description, and uniform = "u_x" (the float it sets in every stage) or
#                 switch = "NAME" (#define NAME 1 at 0.5 or more)
#   [[pass]]      one draw of the mesh, in order: stages (files of this folder, or common/...,
#                 texbench's shared pieces, e.g. common/surface.vert), defines = { NAME = "1" },
#                 blend = none | add | modulate2x, patches = true (tessellation), forms = [...]
#                 (drawn only in those forms)
# An #include names common/... or a file of this folder; nothing outside the folder is read.
)";

// The stages a user will want to edit are copied beside the manifest; texbench's standard
// vertex stage stays a common/ name, since nearly every technique shares it unchanged.
bool copied(const std::string& stage) {
  return stage != "common/surface.vert";
}

std::string localName(const std::string& stage) {
  return stage.starts_with("common/") ? stage.substr(7) : stage;
}

// The built-in's manifest with the new name, no order (a user's comes after the built-ins),
// and the copied common/ stages named as this folder's.
std::string renamedManifest(const TechniqueInfo& from, const std::string& name) {
  std::string text = from.files->files.at("technique.toml");
  std::string out(kKeyGuide);
  out += "# Made by texbench new-technique from the built-in '" + from.name + "'.\n";
  std::size_t pos = 0;
  bool in_table = false;
  while (pos < text.size()) {
    std::size_t end = text.find('\n', pos);
    if (end == std::string::npos) end = text.size();
    std::string line = text.substr(pos, end - pos);
    pos = end + 1;
    if (line.starts_with("[")) in_table = true;
    if (!in_table && line.starts_with("name = ")) line = "name = \"" + name + "\"";
    if (!in_table && line.starts_with("order = ")) continue;
    if (line.starts_with("stages = "))
      for (const PassSpec& p : from.passes)
        for (const std::string& s : p.stages)
          if (copied(s) && s.starts_with("common/")) {
            const std::string quoted = "\"" + s + "\"";
            for (std::size_t at; (at = line.find(quoted)) != std::string::npos;)
              line.replace(at, quoted.size(), "\"" + localName(s) + "\"");
          }
    out += line + "\n";
  }
  return out;
}

int newTechnique(NewTechniqueOptions o) {
  while (o.out.size() > 1 && o.out.back() == '/') o.out.pop_back();  // "dir/" is dir: its temporary name beside it
  if (o.out.empty()) throw UsageError("--out DIR is required: the new technique's folder");
  if (!validTechniqueName(o.name))
    throw UsageError("technique name '" + o.name + "' must be 1 to 40 lower case letters, digits and '-'");
  const TechniqueInfo& from = builtinCatalog().find(o.from);
  for (const TechniqueInfo& t : techniques())
    if (t.name == o.name) throw UsageError("'" + o.name + "' is a built-in technique's name; choose another");
  std::error_code ec;
  if (fs::exists(fs::symlink_status(o.out, ec)))
    throw UsageError("--out " + o.out + " exists; give a new folder (nothing is overwritten)");
  // Written beside the target and renamed into place: a folder is there whole or not at all.
  const fs::path tmp = fs::path(o.out).string() + ".new-" + std::to_string(getpid());
  fs::create_directories(tmp, ec);
  if (ec) throw UsageError("cannot create " + tmp.string() + ": " + ec.message());
  try {
    writeFileAtomically((tmp / "technique.toml").string(), renamedManifest(from, o.name));
    std::set<std::string> done;
    for (const PassSpec& p : from.passes)
      for (const std::string& s : p.stages) {
        if (!copied(s) || !done.insert(s).second) continue;
        const std::string text =
            s.starts_with("common/") ? std::string(embeddedShader(s)) : from.files->files.at(s);
        writeFileAtomically((tmp / localName(s)).string(), text);
      }
    // Proof that it runs as it is: read back through the loader every command uses.
    const TechniqueInfo made = loadTechniqueFolder(tmp.string());
    if (made.name != o.name) throw std::logic_error("new-technique wrote the name " + made.name);
  } catch (...) {
    fs::remove_all(tmp, ec);
    throw;
  }
  fs::rename(tmp, o.out, ec);
  if (ec) {
    fs::remove_all(tmp, ec);
    throw UsageError("cannot move the new folder to " + o.out + ": " + ec.message());
  }
  std::cout << "wrote " << o.out << "/ (technique '" << o.name << "', from " << from.name
            << "); measure it with: texbench run --techniques " << o.out << " --filter '^" << o.name << ":'\n";
  return 0;
}

}  // namespace

std::function<int()> addNewTechniqueCommand(CLI::App& app) {
  CLI::App* cmd = app.add_subcommand(
      "new-technique", "Write a technique folder to start from: a built-in's manifest and GLSL, renamed");
  auto o = std::make_shared<NewTechniqueOptions>();
  cmd->add_option("name", o->name, "The new technique's name (a-z, 0-9, '-')")->required();
  cmd->add_option("--from", o->from, "The built-in technique to copy (default relief)");
  cmd->add_option("--out", o->out, "The folder to write (must not exist)");
  return [cmd, o]() -> int { return cmd->parsed() ? newTechnique(*o) : -1; };
}

}  // namespace texbench
