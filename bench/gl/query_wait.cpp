#include "gl/query_wait.hpp"

#include <chrono>
#include <string>
#include <thread>

#include "core/clock.hpp"
#include "core/errors.hpp"

namespace texbench {

std::uint64_t waitQueryResult(GLuint query, std::string_view what, double timeout_s) {
  const auto start = Clock::now();
  auto pause = std::chrono::microseconds(20);
  GLuint available = GL_FALSE;
  glGetQueryObjectuiv(query, GL_QUERY_RESULT_AVAILABLE, &available);
  while (available == GL_FALSE) {
    if (secondsSince(start) > timeout_s) {
      const auto* renderer = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
      throw GlError("the " + std::string(what) + " query had no result " + std::to_string(static_cast<int>(timeout_s)) +
                    " s after the frame finished on " + (renderer ? renderer : "this device") +
                    ": the device is not executing commands (hung, or a compile-only stack: use texbench compile)");
    }
    glFlush();
    std::this_thread::sleep_for(pause);
    pause = std::min(pause * 2, std::chrono::microseconds(20000));
    glGetQueryObjectuiv(query, GL_QUERY_RESULT_AVAILABLE, &available);
  }
  GLuint64 value = 0;
  glGetQueryObjectui64v(query, GL_QUERY_RESULT, &value);
  return value;
}

}  // namespace texbench
