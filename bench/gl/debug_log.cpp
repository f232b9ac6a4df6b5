#include "gl/debug_log.hpp"

#include <cstdio>
#include <string>

namespace texbench {
namespace {

void GLAD_API_PTR onDebugMessage(GLenum source, GLenum type, GLuint id, GLenum severity, GLsizei /*length*/,
                                 const GLchar* message, const void* user) {
  // const_cast: GL hands the user pointer back as const; the log is ours and mutable.
  auto* log = static_cast<DebugLog*>(const_cast<void*>(user));
  // Notifications are what a back-end compiler says of its programs (statistics from the
  // shader compiler, SIMD widths dropped as performance notes): no error, kept when asked.
  if (severity == GL_DEBUG_SEVERITY_NOTIFICATION &&
      (source == GL_DEBUG_SOURCE_SHADER_COMPILER || type == GL_DEBUG_TYPE_PERFORMANCE)) {
    log->recordNote(message);
    return;
  }
  // Compiler diagnostics arrive here too (Mesa sends them as high-severity errors), but
  // buildProgram reports them already, with file names put back: not twice.
  if (source == GL_DEBUG_SOURCE_SHADER_COMPILER) return;
  log->record(type, id, severity, message);
}

std::string typeName(GLenum type) {
  switch (type) {
    case GL_DEBUG_TYPE_ERROR:
      return "error";
    case GL_DEBUG_TYPE_DEPRECATED_BEHAVIOR:
      return "deprecated";
    case GL_DEBUG_TYPE_UNDEFINED_BEHAVIOR:
      return "undefined behaviour";
    case GL_DEBUG_TYPE_PORTABILITY:
      return "portability";
    case GL_DEBUG_TYPE_PERFORMANCE:
      return "performance";
    default:
      return "other";
  }
}

}  // namespace

void DebugLog::install() {
  glEnable(GL_DEBUG_OUTPUT);
  // Synchronous, so a message arrives inside the call that caused it and the next check sees it.
  glEnable(GL_DEBUG_OUTPUT_SYNCHRONOUS);
  glDebugMessageCallback(&onDebugMessage, this);
  glDebugMessageControl(GL_DONT_CARE, GL_DONT_CARE, GL_DONT_CARE, 0, nullptr, GL_TRUE);
}

void DebugLog::record(GLenum type, GLuint id, GLenum severity, const char* message) {
  if (severity != GL_DEBUG_SEVERITY_HIGH) return;
  if (errors_.size() >= kMaxKept) {
    ++dropped_;
    return;
  }
  errors_.push_back("KHR_debug " + typeName(type) + " " + std::to_string(id) + ": " +
                    (message ? message : ""));
}

void DebugLog::recordNote(const char* message) {
  if (keep_notes_ && message && notes_.size() < kMaxNotes) notes_.emplace_back(message);
}

std::vector<std::string> DebugLog::takeCompilerNotes() {
  std::vector<std::string> out;
  out.swap(notes_);
  return out;
}

std::vector<std::string> DebugLog::takeErrors() {
  std::vector<std::string> out;
  out.swap(errors_);
  if (dropped_ > 0) {
    out.push_back(std::to_string(dropped_) + " more high-severity messages dropped");
    dropped_ = 0;
  }
  return out;
}

std::string glErrorName(GLenum error) {
  switch (error) {
    case GL_INVALID_ENUM:
      return "GL_INVALID_ENUM";
    case GL_INVALID_VALUE:
      return "GL_INVALID_VALUE";
    case GL_INVALID_OPERATION:
      return "GL_INVALID_OPERATION";
    case GL_INVALID_FRAMEBUFFER_OPERATION:
      return "GL_INVALID_FRAMEBUFFER_OPERATION";
    case GL_OUT_OF_MEMORY:
      return "GL_OUT_OF_MEMORY";
    case GL_STACK_OVERFLOW:
      return "GL_STACK_OVERFLOW";
    case GL_STACK_UNDERFLOW:
      return "GL_STACK_UNDERFLOW";
    default:
      return "GL error 0x" + [error] {
        char buf[16];
        std::snprintf(buf, sizeof buf, "%04X", error);
        return std::string(buf);
      }();
  }
}

}  // namespace texbench
