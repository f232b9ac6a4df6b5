#pragma once
// Names inside a run directory that more than one part of texbench must agree on.
#include <cctype>
#include <string>

namespace texbench {

// A config's saved final frame: DIR/images/<this>. Characters a file name should not hold
// become '_' (config names keep '=' and ',').
inline std::string imageFileName(const std::string& config_name) {
  std::string out = config_name;
  for (char& c : out)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '.' || c == '=' || c == ','))
      c = '_';
  return out + ".png";
}

}  // namespace texbench
