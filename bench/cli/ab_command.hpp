#pragma once
#include <CLI/CLI.hpp>

#include <functional>
#include <string>
#include <vector>

namespace texbench {

// `texbench ab`: one suite measured by two executables (or one with two settings) in alternating
// launches, into DIR/base and DIR/current, which `texbench compare` then judges as pairs.
// `argv` is recorded in both meta.json files as the command line.
std::function<int()> addAbCommand(CLI::App& app, std::vector<std::string> argv);

}  // namespace texbench
