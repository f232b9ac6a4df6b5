#pragma once
#include <CLI/CLI.hpp>

#include <functional>

namespace texbench {

// `texbench matrix RUN_DIR...`: runs of one suite on different stacks side by side; exit 0, or 2
// when the runs cannot be put together.
std::function<int()> addMatrixCommand(CLI::App& app);

}  // namespace texbench
