#pragma once
// The command line's small value syntaxes, parsed once into typed values. Each throws
// UsageError naming the flag and the value.
#include <string>
#include <string_view>
#include <utility>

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

}  // namespace texbench
