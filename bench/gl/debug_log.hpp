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

  // The back-end compiler's own reports since the last call, in order, as the driver worded
  // them (program statistics, SIMD widths dropped, recompiles: compile/compiler_notes.hpp).
  // Kept only once asked for, by `texbench compile`: other commands never read them.
  void keepCompilerNotes() { keep_notes_ = true; }
  std::vector<std::string> takeCompilerNotes();

  // Called by the GL callback; public for the callback only.
  void record(GLenum type, GLuint id, GLenum severity, const char* message);
  void recordNote(const char* message);

 private:
  static constexpr std::size_t kMaxKept = 32;  // a broken loop can emit thousands per frame
  static constexpr std::size_t kMaxNotes = 4096;  // a program has a few; a frame's worth is plenty
  std::vector<std::string> errors_;
  std::size_t dropped_ = 0;
  bool keep_notes_ = false;
  std::vector<std::string> notes_;
};

std::string glErrorName(GLenum error);

}  // namespace texbench
