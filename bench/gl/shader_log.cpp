#include "gl/shader_log.hpp"

#include <re2/re2.h>

#include <charconv>

namespace texbench {
namespace {

// "file:line" for a reported source number and line; the line's own file index (see
// kFileLineStride) wins over the source number. Empty for numbers no driver writes (a digit
// string past 2^64), so that the line is kept as the driver wrote it.
std::string location(const std::string& source, const std::string& line, std::span<const std::string> files) {
  unsigned long index = 0, number = 0;
  const auto whole = [](const std::string& digits, unsigned long& out) {
    const auto [end, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), out);
    return ec == std::errc() && end == digits.data() + digits.size();
  };
  if (!whole(source, index) || !whole(line, number)) return "";
  if (number > static_cast<unsigned long>(kFileLineStride)) {
    index = number / kFileLineStride;
    number %= kFileLineStride;
  }
  const std::string name = index < files.size() ? files[index] : "source string " + std::to_string(index);
  return name + ":" + std::to_string(number);
}

// RE2 (core/pattern.hpp says why): a driver's line may be as long as the source line it quotes,
// and std::regex matched `(.*)` by recursing per character.
std::string annotateLine(const std::string& line, std::span<const std::string> files) {
  // Built once per process: the log path is cold, but compiling a pattern is not free.
  static const re2::RE2 mesa(R"((\d+):(\d+)\((\d+)\): (.*))");
  static const re2::RE2 nvidia(R"((\d+)\((\d+)\) ?: (.*))");
  static const re2::RE2 amd(R"((ERROR|WARNING): (\d+):(\d+): (.*))");
  std::string a, b, c, d;
  if (re2::RE2::FullMatch(line, mesa, &a, &b, &c, &d)) {
    const std::string where = location(a, b, files);
    return where.empty() ? line : where + ":" + c + ": " + d;
  }
  if (re2::RE2::FullMatch(line, nvidia, &a, &b, &c)) {
    const std::string where = location(a, b, files);
    return where.empty() ? line : where + ": " + c;
  }
  if (re2::RE2::FullMatch(line, amd, &a, &b, &c, &d)) {
    const std::string where = location(b, c, files);
    return where.empty() ? line : where + ": " + (a == "ERROR" ? "error" : "warning") + ": " + d;
  }
  return line;
}

}  // namespace

std::string lineDirective(int file_index, int line) {
  // #line names the number of the *next* line; file 0 keeps plain numbers so that a
  // single-file shader reads as the file does.
  const int number = file_index == 0 ? line : file_index * kFileLineStride + line;
  return "#line " + std::to_string(number) + " " + std::to_string(file_index);
}

std::string annotateShaderLog(std::string_view log, std::span<const std::string> files) {
  std::string out;
  std::size_t start = 0;
  while (start < log.size()) {
    std::size_t end = log.find('\n', start);
    if (end == std::string_view::npos) end = log.size();
    std::string line(log.substr(start, end - start));
    while (!line.empty() && (line.back() == '\r' || line.back() == '\0')) line.pop_back();
    if (!line.empty()) {
      if (!out.empty()) out += '\n';
      out += annotateLine(line, files);
    }
    start = end + 1;
  }
  return out;
}

}  // namespace texbench
