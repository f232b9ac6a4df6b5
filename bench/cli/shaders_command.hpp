#pragma once
#include <CLI/CLI.hpp>

#include <functional>

namespace texbench {

// `texbench shaders --out DIR [--technique NAME]`: writes the final GLSL of every program of
// every technique and form (shadow off and on where it has one), as the driver receives it.
std::function<int()> addShadersCommand(CLI::App& app);

}  // namespace texbench
