#include "core/errors.hpp"

namespace texbench {

std::string oneLine(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  bool pending_break = false;
  for (char c : text) {
    if (c == '\n' || c == '\r') {
      pending_break = !out.empty();
      continue;
    }
    if (pending_break) {
      out += "; ";
      pending_break = false;
    }
    out += c;
  }
  return out;
}

namespace {

void appendPrintable(std::string& out, char c) {
  const auto u = static_cast<unsigned char>(c);
  if (u < 0x20 || u == 0x7f) {
    static const char* const hex = "0123456789abcdef";
    out += "\\x";
    out += hex[u >> 4];
    out += hex[u & 15];
  } else {
    out += c;
  }
}

}  // namespace

std::string quoteValue(std::string_view value, std::size_t cap) {
  std::string out = "'";
  for (std::size_t i = 0; i < value.size() && i < cap; ++i) appendPrintable(out, value[i]);
  out += "'";
  if (value.size() > cap) out += "... (" + std::to_string(value.size()) + " characters)";
  return out;
}

std::string printableMessage(const std::string& message) {
  const std::string line = oneLine(message);
  std::string out;
  for (std::size_t i = 0; i < line.size() && out.size() < kMaxMessage; ++i) appendPrintable(out, line[i]);
  if (out.size() >= kMaxMessage && line.size() > kMaxMessage)
    out += "... (message cut at " + std::to_string(kMaxMessage) + " of " + std::to_string(line.size()) + " characters)";
  return out;
}

}  // namespace texbench
