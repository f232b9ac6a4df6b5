#pragma once
// The one primitive that times a frame, for the runner, the timer-trust check and `render`, so
// that the check vouches for the very loop it gates. A frame is timed two ways at once: wall
// time (steady_clock) from after a glFinish that drains earlier work to after the glFinish that
// ends the frame, and, when asked, GPU time from a GL_TIME_ELAPSED query around the frame's
// calls, read right after that glFinish.
//
// Why no ring of queries read frames later (what this clock replaced): every frame ends in
// glFinish, so its query's result is ready when it is read, and reading it does not wait for
// the GPU. Measured on this machine kind (docs/timing.md, "One frame clock"): the lagged ring
// and the immediate read give the same frame medians and the same harness overhead per frame
// within noise on llvmpipe and softpipe.
#include <utility>

#include "gl/gl.hpp"
#include "gl/handles.hpp"
#include "core/clock.hpp"

namespace texbench {

struct FrameTime {
  double cpu_ms = 0;
  double gpu_ms = -1;  // -1 without a query
};

class FrameClock {
 public:
  // gpu_queries: also time each frame with a GL_TIME_ELAPSED query (needs a current context
  // whose driver has timer queries).
  explicit FrameClock(bool gpu_queries) : query_(gpu_queries ? createQuery() : Query{}) {}

  bool timesGpu() const { return static_cast<bool>(query_); }

  // Draws one frame (`draw` issues its GL calls) and times it; returns when the frame is done.
  template <class Draw>
  FrameTime time(Draw&& draw) const {
    glFinish();  // the frame's time holds this frame's work only
    const Clock::time_point start = Clock::now();
    if (query_) glBeginQuery(GL_TIME_ELAPSED, query_.id());
    std::forward<Draw>(draw)();
    if (query_) glEndQuery(GL_TIME_ELAPSED);
    glFinish();
    FrameTime t{msSince(start), -1};
    if (query_) t.gpu_ms = readNanoseconds() / 1e6;
    return t;
  }

 private:
  Query query_;
  double readNanoseconds() const;
};

}  // namespace texbench
