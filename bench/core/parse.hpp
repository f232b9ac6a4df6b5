#pragma once
// The command line's small value syntaxes, parsed once into typed values. Each throws
// UsageError naming the flag and the value.
#include <cstdint>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace texbench {

struct StepCounts {
  int linear = 0;
  int binary = -1;  // -1: not given
};
StepCounts parseSteps(std::string_view text);                      // "16" or "10,5"; positive integers
std::pair<int, int> parseSize(std::string_view text);              // "512x512"; positive
bool parseOnOff(std::string_view flag, std::string_view text);     // "on" / "off"
std::pair<std::string, double> parseParam(std::string_view text);  // "name=value"
double parseNumber(std::string_view flag, std::string_view text);  // a finite number

// A seed: decimal digits only, 0..2^64-1. "-1" and "18446744073709551616" are refused, where a
// library's conversion wrapped the one and clamped the other (issue 28).
std::uint64_t parseSeed(std::string_view flag, std::string_view text);

// A side's flags given as one string (`ab --base-args "--size '64x64'"`), split as a POSIX
// shell splits words: blanks separate; '...' keeps everything literally; "..." keeps all but
// \" and \\; a backslash outside quotes keeps the next character. An unclosed quote or a
// trailing backslash is refused naming the flag and where, never guessed at.
std::vector<std::string> splitArguments(std::string_view flag, std::string_view text);

// "0,45,75" at each `sep`, each item as it is (an empty one kept, for its parser to refuse).
std::vector<std::string> splitList(std::string_view text, char sep = ',');

}  // namespace texbench
