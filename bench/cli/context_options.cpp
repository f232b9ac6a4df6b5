#include "cli/context_options.hpp"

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
}

ContextRequest toContextRequest(const ContextOptions& options) {
  ContextRequest request;
  request.backend = parseBackend(options.backend);
  if (options.device < -1) {
    throw UsageError("--device " + std::to_string(options.device) +
                     " is negative; use an index from `texbench info`");
  }
  if (options.device >= 0) request.device = options.device;
  if (options.driver) request.driver = parseDriver(*options.driver, request.backend);
  return request;
}

std::vector<std::string> contextArgs(const ContextOptions& options) {
  const ContextRequest r = toContextRequest(options);
  return stackArgs({r.backend, r.device, r.driver});
}

}  // namespace texbench
