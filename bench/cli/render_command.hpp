#pragma once
#include <CLI/CLI.hpp>

#include <functional>

namespace texbench {

// `texbench render`: one frame of one technique, written as an image.
std::function<int()> addRenderCommand(CLI::App& app);

}  // namespace texbench
