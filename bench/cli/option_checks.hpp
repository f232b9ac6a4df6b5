#pragma once
// Checks on an option's text before CLI11 converts it, for the values whose conversion would
// otherwise change what the user wrote: CLI11 reads "-1" into a uint64_t as 2^64-1 and clamps
// 2^64 to it (issue 28). Parsed by core/parse.hpp's rules, one message for every command.
#include <CLI/CLI.hpp>

#include "core/errors.hpp"
#include "core/parse.hpp"

namespace texbench {

inline CLI::Option* seedOption(CLI::Option* option) {
  return option->check(CLI::Validator(
      [](std::string& text) -> std::string {
        try {
          parseSeed("", text);
          return "";
        } catch (const UsageError&) {
          return quoteValue(text) + " is not a seed (a whole number in 0..18446744073709551615)";
        }
      },
      "SEED"));
}

}  // namespace texbench
