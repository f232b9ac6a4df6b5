#include "cli/context_options.hpp"

#include "compile/targets.hpp"
#include "core/errors.hpp"

namespace texbench {

void addContextOptions(CLI::App& command, ContextOptions& options) {
  command.add_option("--backend", options.backend, "Context backend: egl (default) or osmesa");
  command.add_option("--device", options.device,
                     "Device index from `texbench info` (default: the first hardware device, "
                     "else the software one)");
  command.add_option("--driver", options.driver,
                     "With --backend osmesa: Mesa's Gallium driver, llvmpipe or softpipe "
                     "(default: Mesa's choice); `texbench info --all` lists the stacks");
  command.add_option("--api", options.api,
                     "gl (desktop OpenGL core, the default) or gles (OpenGL ES 3.x through EGL: every program as "
                     "GLSL ES, as a phone's or a board's driver takes it)");
  command.add_option("--target", options.target,
                     "A compile-only stack: Intel's compiler for ivb, hsw, bdw, skl, icl, tgl or dg2 on Mesa's "
                     "drm-shim (`texbench info --target tgl`; measure its programs with `texbench compile`)");
}

ContextRequest toContextRequest(const ContextOptions& options) {
  if (!options.target.empty()) {
    const CompileTarget& t = findTarget(options.target);  // an unknown name says the known ones
    throw UsageError("--target " + std::string(t.name) +
                     " is a compile-only stack: its device executes nothing, so there is no frame to time "
                     "or image to read; use `texbench compile --targets " + std::string(t.name) + "`");
  }
  ContextRequest request;
  request.backend = parseBackend(options.backend);
  if (options.device && *options.device < 0) {
    throw UsageError("--device " + std::to_string(*options.device) +
                     " is negative; use an index from `texbench info`");
  }
  if (options.device) request.device = *options.device;
  if (options.driver) request.driver = parseDriver(*options.driver, request.backend);
  request.api = parseApi(options.api);
  if (request.api == GlApi::gles && request.backend != Backend::egl)
    throw UsageError("--api gles needs --backend egl: OSMesa makes desktop OpenGL contexts only");
  return request;
}

std::vector<std::string> contextArgs(const ContextOptions& options) {
  const ContextRequest r = toContextRequest(options);
  return stackArgs({r.backend, r.device, r.driver, r.api, ""});
}

}  // namespace texbench
