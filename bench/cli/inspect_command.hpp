#pragma once
#include <CLI/CLI.hpp>

#include <functional>

namespace texbench {

// `texbench inspect`: builds one mesh and one texture set as a run would, uploads them, and
// reports their sizes and what each step cost; optionally writes the maps out as images.
std::function<int()> addInspectCommand(CLI::App& app);

}  // namespace texbench
