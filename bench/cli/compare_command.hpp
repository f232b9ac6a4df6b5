#pragma once
#include <CLI/CLI.hpp>

#include <functional>

namespace texbench {

// `texbench compare BASE CURRENT`: the regression gate. Exit 0 nothing regressed, 1 something
// did (or drew something else, or no longer runs), 2 the runs cannot be compared.
std::function<int()> addCompareCommand(CLI::App& app);

}  // namespace texbench
