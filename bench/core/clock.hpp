#pragma once
// The harness's one clock: steady_clock (monotonic; wall-clock jumps do not reach it).
#include <chrono>

namespace texbench {

using Clock = std::chrono::steady_clock;

inline double msSince(Clock::time_point start) {
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}
inline double secondsSince(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

}  // namespace texbench
