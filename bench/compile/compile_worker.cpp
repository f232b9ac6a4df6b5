#include "compile/compile_worker.hpp"

#include "compile/stage_of_gl.hpp"
#include "compile/targets.hpp"

#include "core/errors.hpp"
#include "gl/debug_log.hpp"
#include "gl/offscreen_target.hpp"
#include "render/camera.hpp"
#include "render/scene.hpp"
#include "render/technique_program.hpp"
#include "runner/input_cache.hpp"
#include "techniques/registry.hpp"

namespace texbench {

CompiledConfig describeConfig(const ConfigSpec& spec, const TechniqueInfo& t, const TechniqueConfig& c) {
  CompiledConfig out{spec.name, spec.technique, std::string(formName(c.form)), c.linear_steps, c.binary_steps, {}};
  for (const std::vector<ShaderSource>& pass : assembleTechnique(t, c)) {
    std::vector<ShaderStage> stages;
    for (const ShaderSource& s : pass) stages.push_back(stageOfGl(s.stage));
    out.pass_stages.push_back(std::move(stages));
  }
  return out;
}

namespace {

// One config: the scene uploaded (and what its uploads made the driver compile, blits for
// mipmaps, set aside), each pass's program built and its notes taken, the target cleared (its
// clear programs set aside too), then one frame drawn with each pass's notes taken after it.
std::vector<CompileRow> compileOne(Context& context, const GlCapabilities& caps, InputCache& inputs,
                                   const ConfigSpec& spec, const TechniqueInfo& t, const TechniqueConfig& c,
                                   const CompiledConfig& described, const std::string& target,
                                   const std::string& vendor, const CompileSettings& s) {
  DebugLog& log = *context.debugLog();
  const LoadedMesh& mesh = inputs.mesh(spec);
  const SceneMaps& maps = inputs.sceneMaps(spec, t.maps, static_cast<float>(c.heightScale()));
  const OffscreenTarget frame_target({s.width, s.height, 0}, caps);
  const Scene scene = uploadScene(mesh.mesh, maps, caps);
  frame_target.bind();
  glClearColor(kClearColor.r, kClearColor.g, kClearColor.b, kClearColor.a);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glFinish();
  log.takeCompilerNotes();
  std::vector<PassNotes> notes(described.pass_stages.size());
  const BuiltTechnique built =
      buildTechnique(t, c, glslDialectOf(caps), [&](std::size_t pass) { notes.at(pass).built = log.takeCompilerNotes(); });
  setUniforms(built, t, c, makeView(spec.view, s.width, s.height), scene);
  log.takeCompilerNotes();  // nothing is compiled here; anything that is belongs to no pass
  const PassHook drawn = [&](std::size_t pass) { notes.at(pass).drawn = log.takeCompilerNotes(); };
  drawFrame(built, scene, kClearColor, &drawn);
  glFinish();
  context.check("compiling " + spec.name);
  // A tiler's compiler names no width: its target's (targets.hpp) is written.
  const CompileTarget* known = knownTarget(target);
  return compileRows(described, target, notes, vendor, known ? known->wave : 0);
}

}  // namespace

std::vector<CompileRow> compileConfigs(Context& context, const GlCapabilities& caps, const TechniqueCatalog& catalog,
                                       const std::vector<ConfigSpec>& configs, const std::string& target,
                                       const std::string& vendor, const CompileSettings& settings,
                                       const CompileProgress& progress, const volatile std::sig_atomic_t* stop) {
  if (!context.debugLog()) throw EnvironmentError("this context has no KHR_debug: the compiler's reports cannot be read");
  context.debugLog()->keepCompilerNotes();
  InputCache inputs;
  inputs.cone_cache_dir = settings.input_cache_dir;
  std::vector<CompileRow> rows;
  for (std::size_t i = 0; i < configs.size(); ++i) {
    if (stop && *stop) break;
    const ConfigSpec& spec = configs[i];
    if (progress) progress(i, configs.size(), spec.name);
    CompiledConfig described{spec.name, spec.technique, "", 0, 0, {}};
    try {
      const TechniqueInfo& t = catalog.find(spec.technique);
      const TechniqueConfig c = resolveTechnique(t, spec.request);
      described = describeConfig(spec, t, c);
      if (const std::string why = unsupportedReason(t, caps); !why.empty()) throw EnvironmentError(why);
      if (described.pass_stages.empty()) throw EnvironmentError(spec.technique + " draws nothing: it has no program to compile");
      for (CompileRow& r : compileOne(context, caps, inputs, spec, t, c, described, target, vendor, settings))
        rows.push_back(std::move(r));
    } catch (const EnvironmentError& e) {
      rows.push_back(configFailureRow(described, target, CompileStatus::skipped, oneLine(e.what()), vendor));
    } catch (const std::exception& e) {
      // The compiler's first error line: what a reader needs, without the whole log.
      rows.push_back(configFailureRow(described, target, CompileStatus::failed, firstLineOf(e.what()), vendor));
    }
    context.debugLog()->takeCompilerNotes();
    context.debugLog()->takeErrors();
  }
  if (progress) progress(configs.size(), configs.size(), "");
  return rows;
}

}  // namespace texbench
