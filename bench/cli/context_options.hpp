#pragma once
// The flags every GL-using subcommand shares (--backend, --device, --driver), parsed once into a
// ContextRequest at the edge.
#include <CLI/CLI.hpp>

#include <optional>
#include <string>

#include "gl/context.hpp"

namespace texbench {

struct ContextOptions {
  std::string backend = "egl";
  std::optional<int> device;  // not given: prefer hardware
  std::optional<std::string> driver;  // not given: Mesa's default (or the user's GALLIUM_DRIVER)
  std::string api = "gl";             // --api: gl or gles
  std::string target;  // a compile-only stack (`info` describes it; everything that draws refuses it)
};

void addContextOptions(CLI::App& command, ContextOptions& options);

// Throws UsageError for an unknown backend or driver, a driver on EGL, a negative device, or a
// compile target (--target: nothing is drawn on one, so nothing can be timed or rendered).
ContextRequest toContextRequest(const ContextOptions& options);

// The same options as command-line arguments, for a child process that must make the same
// context ("--backend osmesa --driver softpipe"); throws as toContextRequest does.
std::vector<std::string> contextArgs(const ContextOptions& options);

}  // namespace texbench
