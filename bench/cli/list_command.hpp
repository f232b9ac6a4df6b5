#pragma once
#include <CLI/CLI.hpp>

#include <functional>

namespace texbench {

// `texbench list [--meshes] [--textures] [--mappings] [--json]`: what texbench can render with.
std::function<int()> addListCommand(CLI::App& app);

}  // namespace texbench
