#include "timing/frame_timer.hpp"

#include "gl/gl.hpp"
#include "timing/clock.hpp"

namespace texbench {

FrameTimer::FrameTimer(bool gpu_queries) : gpu_(gpu_queries) {
  if (gpu_)
    for (Query& q : queries_) q = createQuery();
}

void FrameTimer::read(std::size_t slot, const std::function<void(std::size_t, double)>& late) {
  if (!pending_[slot]) return;
  GLuint64 ns = 0;
  glGetQueryObjectui64v(queries_[slot].id(), GL_QUERY_RESULT, &ns);
  pending_[slot] = false;
  late(frame_of_[slot], static_cast<double>(ns) / 1e6);
}

double FrameTimer::frame(const std::function<void()>& draw,
                         const std::function<void(std::size_t, double)>& late) {
  const std::size_t slot = next_ % kRing;
  // The slot's previous query is kRing frames old: done, so this read does not wait.
  if (gpu_) read(slot, late);
  const auto start = Clock::now();
  if (gpu_) glBeginQuery(GL_TIME_ELAPSED, queries_[slot].id());
  draw();
  if (gpu_) glEndQuery(GL_TIME_ELAPSED);
  glFinish();
  const double ms = msSince(start);
  if (gpu_) {
    pending_[slot] = true;
    frame_of_[slot] = next_;
  }
  ++next_;
  return ms;
}

void FrameTimer::drain(const std::function<void(std::size_t, double)>& late) {
  if (!gpu_) return;
  for (std::size_t slot = 0; slot < kRing; ++slot) read(slot, late);
}

}  // namespace texbench
