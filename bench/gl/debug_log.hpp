#pragma once
// KHR_debug output collected per context. The driver calls back from inside GL calls, where
// throwing would unwind through C frames; so messages are stored here and raised as GlError at
// the next Context::check.
#include <string>
#include <vector>

#include "gl/gl.hpp"

namespace texbench {

class DebugLog {
 public:
  DebugLog() = default;
  ~DebugLog() = default;
  DebugLog(const DebugLog&) = delete;
  DebugLog& operator=(const DebugLog&) = delete;

  // Enables synchronous debug output on the current context with this object as the sink.
  // The object must outlive the context's use (Context owns it).
  void install();

  // The high-severity messages since the last call, each "type id: text".
  std::vector<std::string> takeErrors();

  // Called by the GL callback; public for the callback only.
  void record(GLenum type, GLuint id, GLenum severity, const char* message);

 private:
  static constexpr std::size_t kMaxKept = 32;  // a broken loop can emit thousands per frame
  std::vector<std::string> errors_;
  std::size_t dropped_ = 0;
};

std::string glErrorName(GLenum error);

}  // namespace texbench
