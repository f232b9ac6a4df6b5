#pragma once
#include <CLI/CLI.hpp>

#include <functional>
#include <string>
#include <vector>

namespace texbench {

// `texbench compile --suite S --targets LIST --out DIR`: every config of the suite compiled by
// every GPU compiler the drm-shim reaches (compile/targets.hpp), each target in its own process,
// into compile.csv, compile.json and meta.json.
std::function<int()> addCompileCommand(CLI::App& app, std::vector<std::string> argv);

}  // namespace texbench
