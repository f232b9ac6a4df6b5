#include "cli/shaders_command.hpp"

#include <filesystem>
#include <iostream>
#include <memory>

#include "core/atomic_file.hpp"
#include "core/errors.hpp"
#include "render/technique_program.hpp"
#include "cli/technique_options.hpp"
#include "techniques/registry.hpp"

namespace texbench {
namespace {

struct ShadersOptions {
  std::string out;
  std::string technique;
  std::vector<std::string> folders;  // --techniques
  std::string dialect = "desktop";   // --dialect: desktop, es300, es310
};

std::string extension(GLenum stage) {
  switch (stage) {
    case GL_VERTEX_SHADER:
      return "vert";
    case GL_TESS_CONTROL_SHADER:
      return "tesc";
    case GL_TESS_EVALUATION_SHADER:
      return "tese";
    case GL_GEOMETRY_SHADER:
      return "geom";
    case GL_COMPUTE_SHADER:
      return "comp";
    default:
      return "frag";
  }
}

int dump(const TechniqueInfo& t, const std::string& dir, GlslDialect dialect) {
  int files = 0;
  for (const TechniqueRequest& r : everyVariant(t)) {
    TechniqueConfig c = resolveTechnique(t, r);
    // A march's step-counting variant (--count-steps) is a program the driver gets too.
    for (const bool counting : {false, true}) {
      if (counting && !t.steps.linear) continue;
      c.count_steps = counting;
      const auto passes = assembleTechnique(t, c, dialect);
      for (std::size_t p = 0; p < passes.size(); ++p) {
        for (const ShaderSource& s : passes[p]) {
          const std::string name = dir + "/" + std::string(t.name) + "." + std::string(formName(c.form)) +
                                   (c.shadow ? ".shadow" : "") + (counting ? ".count" : "") + ".pass" +
                                   std::to_string(p) + "." + extension(s.stage);
          // Whole or absent: a full disk used to leave the files before the failing one empty
          // (the stream's error shows at its close, which nothing checked).
          writeFileAtomically(name, s.text);
          ++files;
        }
      }
    }
  }
  return files;
}

int runShaders(const ShadersOptions& o) {
  if (o.out.empty()) throw UsageError("--out DIR is required");
  const GlslDialect dialect = parseDialect(o.dialect);
  const TechniqueCatalog catalog = loadCatalog(o.folders);
  std::error_code ec;
  std::filesystem::create_directories(o.out, ec);
  if (ec) throw UsageError("cannot create '" + o.out + "': " + ec.message());
  int files = 0;
  if (!o.technique.empty()) {
    files = dump(catalog.find(o.technique), o.out, dialect);
  } else {
    for (const TechniqueInfo& t : catalog.all()) files += dump(t, o.out, dialect);
  }
  std::cout << "wrote " << files << " shader files to " << o.out << "/\n";
  return 0;
}

}  // namespace

std::function<int()> addShadersCommand(CLI::App& app) {
  CLI::App* cmd =
      app.add_subcommand("shaders", "Write the final GLSL of every technique program, as the driver gets it");
  auto o = std::make_shared<ShadersOptions>();
  cmd->add_option("--out", o->out, "Directory to write into");
  cmd->add_option("--technique", o->technique, "Only this technique");
  addTechniquesOption(*cmd, o->folders);
  cmd->add_option("--dialect", o->dialect,
                  "desktop (default: as a desktop GL context gets them), es310 or es300 (as a GL ES 3.1+ or 3.0 "
                  "context gets them: GLSL ES 3.10 or 3.00, 3.20 for a tessellated pass)");
  return [cmd, o]() -> int { return cmd->parsed() ? runShaders(*o) : -1; };
}

}  // namespace texbench
