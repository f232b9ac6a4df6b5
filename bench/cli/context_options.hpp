#pragma once
// The flags every GL-using subcommand shares (--backend, --device), parsed once into a
// ContextRequest at the edge.
#include <CLI/CLI.hpp>

#include <string>

#include "gl/context.hpp"

namespace texbench {

struct ContextOptions {
  std::string backend = "egl";
  int device = -1;  // -1: not given, prefer hardware
};

void addContextOptions(CLI::App& command, ContextOptions& options);

// Throws UsageError for an unknown backend or a negative device.
ContextRequest toContextRequest(const ContextOptions& options);

}  // namespace texbench
