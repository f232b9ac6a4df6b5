#include "core/errors.hpp"

#include <algorithm>
#include <cstdio>

namespace texbench {

std::string firstLineOf(const std::string& text) { return oneLine(text.substr(0, text.find('\n'))); }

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

std::size_t utf8Length(std::string_view text, std::size_t i) {
  const auto byte = [&](std::size_t k) { return static_cast<unsigned char>(text[k]); };
  const unsigned char c = byte(i);
  if (c < 0x80) return 1;
  // The lead byte says how many continuation bytes follow; overlong forms, surrogates and
  // code points past U+10FFFF are not UTF-8 (RFC 3629), as nlohmann's writer also holds.
  std::size_t n = 0;
  unsigned lo = 0x80, hi = 0xBF;
  if (c >= 0xC2 && c <= 0xDF) n = 2;
  else if (c == 0xE0) n = 3, lo = 0xA0;
  else if (c == 0xED) n = 3, hi = 0x9F;
  else if (c >= 0xE1 && c <= 0xEF) n = 3;
  else if (c == 0xF0) n = 4, lo = 0x90;
  else if (c >= 0xF1 && c <= 0xF3) n = 4;
  else if (c == 0xF4) n = 4, hi = 0x8F;
  else return 0;
  if (i + n > text.size()) return 0;
  if (byte(i + 1) < lo || byte(i + 1) > hi) return 0;
  for (std::size_t k = 2; k < n; ++k)
    if (byte(i + k) < 0x80 || byte(i + k) > 0xBF) return 0;
  return n;
}

std::size_t firstNonUtf8(std::string_view text) {
  for (std::size_t i = 0; i < text.size();) {
    const std::size_t n = utf8Length(text, i);
    if (n == 0) return i;
    i += n;
  }
  return std::string_view::npos;
}

namespace {

void appendHex(std::string& out, unsigned char u) {
  static const char* const hex = "0123456789abcdef";
  out += "\\x";
  out += hex[u >> 4];
  out += hex[u & 15];
}

// The character at text[i] as a terminal may show it, returning how many bytes it took:
// control characters and bytes that are not UTF-8 as \xNN, everything else as it is.
std::size_t appendPrintable(std::string& out, std::string_view text, std::size_t i) {
  const auto u = static_cast<unsigned char>(text[i]);
  if (u < 0x20 || u == 0x7f) {
    appendHex(out, u);
    return 1;
  }
  const std::size_t n = utf8Length(text, i);
  if (n == 0) {
    appendHex(out, u);
    return 1;
  }
  out.append(text.substr(i, n));
  return n;
}

}  // namespace

std::string numberText(double value, int digits) {
  char buf[40];  // "-1.23456789012345e+308" at digits 17 is 23 characters
  std::snprintf(buf, sizeof buf, "%.*g", std::clamp(digits, 1, 17), value);
  return buf;
}

std::string quoteValue(std::string_view value, std::size_t cap) {
  std::string out = "'";
  std::size_t i = 0;
  while (i < value.size() && i < cap) i += appendPrintable(out, value, i);
  out += "'";
  if (i < value.size()) out += "... (" + std::to_string(value.size()) + " characters)";
  return out;
}

std::string printableMessage(const std::string& message, std::size_t cap) {
  const std::string line = oneLine(message);
  // Whole characters (and whole \xNN escapes) only, up to `limit` bytes of output.
  const auto upTo = [&](std::size_t limit, std::size_t& used) {
    std::string out;
    used = 0;
    while (used < line.size()) {
      std::string piece;
      const std::size_t n = appendPrintable(piece, line, used);
      if (out.size() + piece.size() > limit) break;
      out += piece;
      used += n;
    }
    return out;
  };
  std::size_t used = 0;
  std::string out = upTo(cap, used);
  if (used == line.size()) return out;
  // Cut so that the note fits inside the cap too: the cap is the length a reader sees.
  const std::string note = "... (message cut: " + std::to_string(line.size()) + " characters)";
  return upTo(cap > note.size() ? cap - note.size() : 0, used) + note;
}

}  // namespace texbench
