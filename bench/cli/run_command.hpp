#pragma once
#include <CLI/CLI.hpp>

#include <functional>
#include <string>
#include <vector>

namespace texbench {

// `texbench run`: a suite's configs measured, into results.csv, samples.csv, results.json and
// meta.json.
// `argv` is recorded in meta.json as the command line.
std::function<int()> addRunCommand(CLI::App& app, std::vector<std::string> argv);

}  // namespace texbench
