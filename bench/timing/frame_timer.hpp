#pragma once
// Times frames two ways at once: wall time (steady_clock) from before the frame's first call to
// after the glFinish that ends it, and GPU time from a ring of GL_TIME_ELAPSED queries whose
// results are read kLag frames later, when the GPU has long finished them, so reading never
// stalls the pipeline. Which one a result reports follows the timer-trust check.
#include <array>
#include <functional>
#include <optional>

#include "gl/handles.hpp"

namespace texbench {

struct FrameSample {
  double cpu_ms = 0;
  double gpu_ms = -1;  // -1 until its query is read (or when the driver has none)
};

class FrameTimer {
 public:
  explicit FrameTimer(bool gpu_queries);

  // Runs one frame (draw, then glFinish) and times it. Returns the wall time now and, when a
  // query from kLag frames ago is read, that frame's GPU time through `late`.
  double frame(const std::function<void()>& draw, const std::function<void(std::size_t, double)>& late);
  // Reads every query still in flight (after the last frame of a measurement).
  void drain(const std::function<void(std::size_t, double)>& late);

 private:
  static constexpr std::size_t kLag = 3;
  static constexpr std::size_t kRing = kLag + 1;
  bool gpu_;
  std::array<Query, kRing> queries_;
  std::array<std::size_t, kRing> frame_of_{};
  std::array<bool, kRing> pending_{};
  std::size_t next_ = 0;

  void read(std::size_t slot, const std::function<void(std::size_t, double)>& late);
};

}  // namespace texbench
