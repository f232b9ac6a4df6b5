#pragma once
#include <CLI/CLI.hpp>

#include <functional>

namespace texbench {

// `texbench new-technique NAME [--from TECHNIQUE] --out DIR`: a technique folder that runs as it
// is, a built-in's manifest and stages copied and renamed, the manifest's keys explained.
std::function<int()> addNewTechniqueCommand(CLI::App& app);

}  // namespace texbench
