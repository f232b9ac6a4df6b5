#pragma once
#include <CLI/CLI.hpp>

#include <functional>

namespace texbench {

// `texbench history add|merge|list|changes|page`: frame times across commits in one SQLite file
// (bench/history/). docs/commands/history.md is the reference.
std::function<int()> addHistoryCommand(CLI::App& app);

}  // namespace texbench
