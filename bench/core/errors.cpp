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

}  // namespace texbench
