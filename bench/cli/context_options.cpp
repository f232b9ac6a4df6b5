#include "cli/context_options.hpp"

#include "core/errors.hpp"

namespace texbench {

void addContextOptions(CLI::App& command, ContextOptions& options) {
  command.add_option("--backend", options.backend, "Context backend: egl (default) or osmesa");
  command.add_option("--device", options.device,
                     "Device index from `texbench info` (default: the first hardware device, "
                     "else the software one)");
}

ContextRequest toContextRequest(const ContextOptions& options) {
  ContextRequest request;
  request.backend = parseBackend(options.backend);
  if (options.device < -1) {
    throw UsageError("--device " + std::to_string(options.device) +
                     " is negative; use an index from `texbench info`");
  }
  if (options.device >= 0) request.device = options.device;
  return request;
}

}  // namespace texbench
