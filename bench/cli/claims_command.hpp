#pragma once
// `texbench claims RUN_DIR... [--format text|markdown|json]`: the thesis's claims judged on
// each run.
#include <CLI/CLI.hpp>

#include <functional>

namespace texbench {

std::function<int()> addClaimsCommand(CLI::App& app);

}  // namespace texbench
