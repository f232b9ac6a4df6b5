#pragma once
// CLI11's refusals in texbench's words: "Could not convert: --jobs = 1e3" and "--out: At Most 1
// required but received 2" name the option but not what it takes or what went wrong (issue 47).
#include <CLI/CLI.hpp>

#include <string>

namespace texbench {

// The one line for a parse error of `command` (argv[1], "" when none): the known shapes
// rewritten (a value that does not convert, an option given twice, one without its value), any
// other as CLI11 words it; either way followed by where the help is.
std::string parseErrorMessage(const CLI::App& app, const std::string& command, const CLI::ParseError& e);

}  // namespace texbench
