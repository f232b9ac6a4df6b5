#pragma once
#include <CLI/CLI.hpp>

#include <functional>

namespace texbench {

// `texbench merge --out DIR RUN_DIR...`: joins the shards of one suite into one run directory.
std::function<int()> addMergeCommand(CLI::App& app);

}  // namespace texbench
