#include "core/parse.hpp"

#include <charconv>
#include <cmath>
#include <cstdlib>

#include "core/errors.hpp"

namespace texbench {
namespace {

// A whole number of at least `min` (1: positive; 0 where none is a meaningful count).
int wholeInt(std::string_view flag, std::string_view text, int min) {
  int v = 0;
  const auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  if (ec != std::errc() || ptr != text.data() + text.size() || text.empty()) {
    throw UsageError(std::string(flag) + " " + quoteValue(text) + " is not a whole number");
  }
  if (v < min)
    throw UsageError(std::string(flag) + " " + std::to_string(v) + (min == 1 ? " must be positive" : " must be 0 or more"));
  return v;
}

int positiveInt(std::string_view flag, std::string_view text) { return wholeInt(flag, text, 1); }

}  // namespace

StepCounts parseSteps(std::string_view text) {
  const std::size_t comma = text.find(',');
  StepCounts s;
  s.linear = positiveInt("--steps", text.substr(0, comma));
  // 0 binary steps is the linear search alone (relief, cone): the baseline for what refinement buys.
  if (comma != std::string_view::npos) s.binary = wholeInt("--steps", text.substr(comma + 1), 0);
  return s;
}

std::pair<int, int> parseSize(std::string_view text) {
  const std::size_t x = text.find('x');
  if (x == std::string_view::npos)
    throw UsageError("--size " + quoteValue(text) + " is not WIDTHxHEIGHT (e.g. 512x512)");
  // The whole value in the message: "--size '9x'" says more than "'' is not a whole number".
  try {
    return {positiveInt("--size", text.substr(0, x)), positiveInt("--size", text.substr(x + 1))};
  } catch (const UsageError&) {
    throw UsageError("--size " + quoteValue(text) + " is not WIDTHxHEIGHT in positive whole pixels (e.g. 512x512)");
  }
}

bool parseOnOff(std::string_view flag, std::string_view text) {
  if (text == "on") return true;
  if (text == "off") return false;
  throw UsageError(std::string(flag) + " " + quoteValue(text) + " is neither on nor off");
}

double parseNumber(std::string_view flag, std::string_view text) {
  // Decimal or scientific, nothing around it: strtod also read hex ("0x2d" as 45, "0x1p-1" as
  // 0.5) and skipped leading blanks (' 0' taken, '0 ' refused), neither of which a user means.
  double v = 0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v, std::chars_format::general);
  if (text.empty() || ec != std::errc() || end != text.data() + text.size() || !std::isfinite(v))
    throw UsageError(std::string(flag) + " " + quoteValue(text) + " is not a number (decimal, such as 45, 0.5 or 1e-3)");
  return v;
}

std::pair<std::string, double> parseParam(std::string_view text) {
  const std::size_t eq = text.find('=');
  if (eq == std::string_view::npos || eq == 0) {
    throw UsageError("--param " + quoteValue(text) + " is not name=value");
  }
  return {std::string(text.substr(0, eq)),
          parseNumber("--param " + std::string(text.substr(0, eq)), text.substr(eq + 1))};
}

std::uint64_t parseSeed(std::string_view flag, std::string_view text) {
  std::uint64_t v = 0;
  const bool digits = !text.empty() && text.find_first_not_of("0123456789") == std::string_view::npos;
  const auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  if (!digits || ec != std::errc() || ptr != text.data() + text.size())
    throw UsageError(std::string(flag) + " " + quoteValue(text) + " is not a seed (a whole number in 0..18446744073709551615)");
  return v;
}

std::vector<std::string> splitArguments(std::string_view flag, std::string_view text) {
  std::vector<std::string> words;
  std::string word;
  bool in_word = false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (c == ' ' || c == '\t' || c == '\n') {
      if (in_word) words.push_back(std::move(word));
      word.clear();
      in_word = false;
      continue;
    }
    in_word = true;
    if (c == '\'' || c == '"') {
      const std::size_t open = i;
      for (++i; i < text.size() && text[i] != c; ++i) {
        if (c == '"' && text[i] == '\\' && i + 1 < text.size() && (text[i + 1] == '"' || text[i + 1] == '\\')) ++i;
        word += text[i];
      }
      if (i >= text.size()) {
        throw UsageError(std::string(flag) + " " + quoteValue(text) + ": the " + (c == '"' ? "\"" : "'") +
                         " at character " + std::to_string(open + 1) + " is never closed");
      }
    } else if (c == '\\') {
      if (++i >= text.size())
        throw UsageError(std::string(flag) + " " + quoteValue(text) + " ends in a backslash that escapes nothing");
      word += text[i];
    } else {
      word += c;
    }
  }
  if (in_word) words.push_back(std::move(word));
  return words;
}

std::vector<std::string> splitList(std::string_view text, char sep) {
  std::vector<std::string> out;
  std::size_t start = 0;
  while (true) {
    const std::size_t end = text.find(sep, start);
    out.emplace_back(text.substr(start, end == std::string_view::npos ? std::string_view::npos : end - start));
    if (end == std::string_view::npos) return out;
    start = end + 1;
  }
}

}  // namespace texbench
