#include "timing/frame_clock.hpp"

namespace texbench {

double FrameClock::readNanoseconds() const {
  GLuint64 ns = 0;
  glGetQueryObjectui64v(query_.id(), GL_QUERY_RESULT, &ns);
  return static_cast<double>(ns);
}

}  // namespace texbench
