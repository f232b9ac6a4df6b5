#pragma once
// `texbench frontier RUN [COMPILE] [--out DIR] [--min-psnr DB] [--views LIST] [--filter REGEX]
// [--over-views worst|mean] [--format text|json] [--plots]`: per cost source (the run's renderer, each
// compile target) the configs no other beats on both cost and PSNR (analysis/frontier.hpp),
// written to DIR (default RUN/frontier) and printed.
#include <CLI/CLI.hpp>

#include <functional>
#include <string>

namespace texbench {

std::function<int()> addFrontierCommand(CLI::App& app, std::vector<std::string> argv);

// What `run --fidelity` writes at its end: RUN/frontier of the run's own renderer, so that its
// page links a frontier. Returns one line for stderr: what was written, or why nothing was.
std::string writeRunFrontier(const std::string& run_dir);

}  // namespace texbench
