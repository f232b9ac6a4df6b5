#include "gl/context.hpp"

#include <string>

#include "core/errors.hpp"
#include "gl/debug_log.hpp"
#include "gl/egl_context.hpp"
#include "gl/gl.hpp"
#include "gl/osmesa_context.hpp"

namespace texbench {

std::string toString(GlVersion version) {
  return std::to_string(version.major) + "." + std::to_string(version.minor);
}

std::vector<GlVersion> contextVersionLadder() {
  return {{4, 5}, {4, 4}, {4, 3}, {4, 2}, {4, 1}, {4, 0}, {3, 3}};
}

std::vector<GlVersion> esContextVersionLadder() { return {{3, 2}, {3, 1}, {3, 0}}; }

Context::Context(ContextInfo info) : info_(std::move(info)) {}
Context::~Context() = default;

void Context::loadGl(bool debug) {
  struct Loader {
    static GLADapiproc load(void* self, const char* name) {
      return reinterpret_cast<GLADapiproc>(static_cast<const Context*>(self)->procAddress(name));
    }
  };
  if (gladLoadGLUserPtr(&Loader::load, this) == 0) {
    throw EnvironmentError("the GL loader found no usable entry points on " +
                           std::string(backendName(info_.backend)) + " device '" + info_.device.name +
                           "'; try the other --backend");
  }
  // glad's desktop loader reads "OpenGL ES 3.2" as version 3.2 and so skips the entry points
  // desktop GL has only from 4.0, though GL ES 3.2 has them under the same names: the ones
  // texbench calls are filled here (glPatchParameteri: tessellation).
  if (info_.api == GlApi::gles && glad_glPatchParameteri == nullptr)
    glad_glPatchParameteri = reinterpret_cast<PFNGLPATCHPARAMETERIPROC>(procAddress("glPatchParameteri"));
  GLint major = 0;
  GLint minor = 0;
  glGetIntegerv(GL_MAJOR_VERSION, &major);
  glGetIntegerv(GL_MINOR_VERSION, &minor);
  info_.version = {major, minor};
  if (debug && GLAD_GL_KHR_debug) {
    debug_ = std::make_unique<DebugLog>();
    debug_->install();
  } else if (debug) {
    info_.notes.emplace_back("KHR_debug is unavailable: GL errors are checked with glGetError only");
  }
}

void Context::check(std::string_view where) {
  std::string problems;
  for (int i = 0; i < 16; ++i) {  // bounded: a lost context can report errors forever
    const GLenum error = glGetError();
    if (error == GL_NO_ERROR) break;
    if (!problems.empty()) problems += "; ";
    problems += glErrorName(error);
  }
  if (debug_) {
    for (const std::string& message : debug_->takeErrors()) {
      if (!problems.empty()) problems += "; ";
      problems += message;
    }
  }
  if (!problems.empty()) throw GlError("GL error during " + std::string(where) + ": " + problems);
}

std::unique_ptr<Context> createContext(const ContextRequest& request) {
  std::unique_ptr<Context> context = request.backend == Backend::egl
                                         ? createEglContext(request.device, request.debug, request.api)
                                         : createOsmesaContext(request.device, request.driver);
  context->loadGl(request.debug);
  if (request.driver) {
    // Mesa falls back to its default driver when GALLIUM_DRIVER names one it lacks; a run that
    // says softpipe must be softpipe, so the renderer string is checked, not trusted.
    const auto* renderer = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
    const std::string_view asked = driverName(*request.driver);
    if (renderer == nullptr || std::string_view(renderer).substr(0, asked.size()) != asked) {
      throw EnvironmentError("--driver " + std::string(asked) + ": OSMesa made a '" +
                             (renderer ? renderer : "?") + "' context instead; this Mesa lacks " +
                             std::string(asked) + ", see `texbench info --all`");
    }
  }
  return context;
}

std::vector<DeviceInfo> listDevices(Backend backend) {
  return backend == Backend::egl ? listEglDevices() : listOsmesaDevices();
}

}  // namespace texbench
