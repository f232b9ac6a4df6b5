#include "timing/frame_clock.hpp"

#include "gl/query_wait.hpp"

namespace texbench {

double FrameClock::readNanoseconds() const {
  // The frame ended in glFinish: its result is due now, and a device that runs nothing is named.
  return static_cast<double>(waitQueryResult(query_.id(), "GL_TIME_ELAPSED"));
}

}  // namespace texbench
