#pragma once
#include <CLI/CLI.hpp>

#include <functional>
#include <string>
#include <vector>

namespace texbench {

// `texbench info`: the backend, device and driver, and whether GPU timer queries measure
// rendering here. Registers the subcommand; the returned action runs it and gives the exit code.
std::function<int()> addInfoCommand(CLI::App& app, std::vector<std::string> argv);

}  // namespace texbench
