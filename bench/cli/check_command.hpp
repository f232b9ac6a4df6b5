#pragma once
// `texbench check DIR... [--kind run|compile|frontier]`: reads each directory with the one reader
// every consumer of its kind uses (readRun, readCompileRun, readFrontierDir) and says whether it
// is whole. scripts/plot calls it before it draws, so that the page refuses what compare,
// claims and frontier refuse, in the same words (issue 47: the readers disagreed).
#include <CLI/CLI.hpp>

#include <functional>

namespace texbench {

std::function<int()> addCheckCommand(CLI::App& app);

}  // namespace texbench
