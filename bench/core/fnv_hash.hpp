#pragma once
// FNV-1a, 64 bits: the fingerprint of shader sources and of frames. Not cryptographic; stable
// across platforms, so a hash in one run's report matches another's.
#include <cstdint>
#include <cstdio>
#include <string>
#include <string_view>

namespace texbench {

class Fnv1a {
 public:
  void add(std::string_view bytes) {
    for (const char c : bytes) addByte(static_cast<unsigned char>(c));
  }
  void addByte(std::uint8_t b) { h_ = (h_ ^ b) * 1099511628211ull; }
  std::uint64_t value() const { return h_; }
  std::string hex() const {  // 16 lowercase hex digits
    char buf[17];
    std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h_));
    return buf;
  }

 private:
  std::uint64_t h_ = 1469598103934665603ull;
};

}  // namespace texbench
