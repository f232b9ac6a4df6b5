#include "gl/shader_log.hpp"

#include <regex>

namespace texbench {
namespace {

// "file:line" for a reported source number and line; the line's own file index (see
// kFileLineStride) wins over the source number.
std::string location(const std::string& source, const std::string& line, std::span<const std::string> files) {
  unsigned long index = std::stoul(source);
  unsigned long number = std::stoul(line);
  if (number > static_cast<unsigned long>(kFileLineStride)) {
    index = number / kFileLineStride;
    number %= kFileLineStride;
  }
  const std::string name = index < files.size() ? files[index] : "source string " + std::to_string(index);
  return name + ":" + std::to_string(number);
}

std::string annotateLine(const std::string& line, std::span<const std::string> files) {
  // Built once per process: the log path is cold, but regex construction is not free.
  static const std::regex mesa(R"(^(\d+):(\d+)\((\d+)\): (.*)$)");
  static const std::regex nvidia(R"(^(\d+)\((\d+)\) ?: (.*)$)");
  static const std::regex amd(R"(^(ERROR|WARNING): (\d+):(\d+): (.*)$)");
  std::smatch m;
  if (std::regex_match(line, m, mesa)) {
    return location(m[1], m[2], files) + ":" + m[3].str() + ": " + m[4].str();
  }
  if (std::regex_match(line, m, nvidia)) {
    return location(m[1], m[2], files) + ": " + m[3].str();
  }
  if (std::regex_match(line, m, amd)) {
    std::string kind = m[1] == "ERROR" ? "error" : "warning";
    return location(m[2], m[3], files) + ": " + kind + ": " + m[4].str();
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
