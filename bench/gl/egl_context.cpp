#include "gl/egl_context.hpp"

#include <EGL/egl.h>
#include <EGL/eglext.h>

#include <algorithm>
#include <string>
#include <string_view>

#include "core/errors.hpp"

#ifndef EGL_RENDERER_EXT
#define EGL_RENDERER_EXT 0x335F  // EGL_EXT_device_query_name, missing from older eglext.h
#endif

namespace texbench {
namespace {

constexpr std::string_view kTryOsmesa = "try --backend osmesa";

bool hasExtension(const char* list, std::string_view name) {
  if (list == nullptr) return false;
  std::string_view all(list);
  std::size_t pos = 0;
  while ((pos = all.find(name, pos)) != std::string_view::npos) {
    const bool starts = pos == 0 || all[pos - 1] == ' ';
    const std::size_t end = pos + name.size();
    if (starts && (end == all.size() || all[end] == ' ')) return true;
    pos = end;
  }
  return false;
}

std::string eglErrorName(EGLint error) {
  switch (error) {
    case EGL_SUCCESS:
      return "EGL_SUCCESS";
    case EGL_NOT_INITIALIZED:
      return "EGL_NOT_INITIALIZED";
    case EGL_BAD_ACCESS:
      return "EGL_BAD_ACCESS";
    case EGL_BAD_ALLOC:
      return "EGL_BAD_ALLOC";
    case EGL_BAD_ATTRIBUTE:
      return "EGL_BAD_ATTRIBUTE";
    case EGL_BAD_CONFIG:
      return "EGL_BAD_CONFIG";
    case EGL_BAD_CONTEXT:
      return "EGL_BAD_CONTEXT";
    case EGL_BAD_DISPLAY:
      return "EGL_BAD_DISPLAY";
    case EGL_BAD_MATCH:
      return "EGL_BAD_MATCH";
    case EGL_BAD_PARAMETER:
      return "EGL_BAD_PARAMETER";
    default:
      return "EGL error " + std::to_string(error);
  }
}

// The EXT entry points are not exported by libEGL (glvnd); they come from eglGetProcAddress.
struct EglDeviceApi {
  PFNEGLQUERYDEVICESEXTPROC queryDevices = nullptr;
  PFNEGLQUERYDEVICESTRINGEXTPROC queryDeviceString = nullptr;
  PFNEGLGETPLATFORMDISPLAYEXTPROC getPlatformDisplay = nullptr;
};

EglDeviceApi loadDeviceApi() {
  const char* client = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
  const bool enumeration =
      hasExtension(client, "EGL_EXT_device_enumeration") || hasExtension(client, "EGL_EXT_device_base");
  if (!enumeration || !hasExtension(client, "EGL_EXT_platform_device")) {
    throw EnvironmentError(
        "EGL here lacks device enumeration (EGL_EXT_device_enumeration and "
        "EGL_EXT_platform_device); " +
        std::string(kTryOsmesa));
  }
  EglDeviceApi api;
  api.queryDevices = reinterpret_cast<PFNEGLQUERYDEVICESEXTPROC>(eglGetProcAddress("eglQueryDevicesEXT"));
  api.queryDeviceString =
      reinterpret_cast<PFNEGLQUERYDEVICESTRINGEXTPROC>(eglGetProcAddress("eglQueryDeviceStringEXT"));
  api.getPlatformDisplay =
      reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(eglGetProcAddress("eglGetPlatformDisplayEXT"));
  if (!api.queryDevices || !api.queryDeviceString || !api.getPlatformDisplay) {
    throw EnvironmentError("EGL advertises device enumeration but lacks its entry points; " +
                           std::string(kTryOsmesa));
  }
  return api;
}

struct EglDevice {
  EGLDeviceEXT handle = EGL_NO_DEVICE_EXT;
  DeviceInfo info;
};

DeviceInfo describe(const EglDeviceApi& api, EGLDeviceEXT device, int index) {
  DeviceInfo info;
  info.index = index;
  const char* ext = api.queryDeviceString(device, EGL_EXTENSIONS);
  info.extensions = ext ? ext : "";
  // Mesa marks its software rasteriser; every other device is a GPU (DRM or NVIDIA's CUDA).
  info.hardware = !hasExtension(ext, "EGL_MESA_device_software");
  const char* name = nullptr;
  if (hasExtension(ext, "EGL_EXT_device_query_name")) name = api.queryDeviceString(device, EGL_RENDERER_EXT);
  if (!name && hasExtension(ext, "EGL_EXT_device_drm"))
    name = api.queryDeviceString(device, EGL_DRM_DEVICE_FILE_EXT);
  if (name)
    info.name = name;
  else
    info.name = info.hardware ? "EGL device " + std::to_string(index) : "Mesa software rasteriser";
  return info;
}

std::vector<EglDevice> enumerate(const EglDeviceApi& api) {
  EGLint count = 0;
  if (!api.queryDevices(0, nullptr, &count) || count <= 0) {
    throw EnvironmentError(
        "EGL lists no devices (no GPU driver and no Mesa software device); "
        "install libegl-mesa0 with scripts/setup or " +
        std::string(kTryOsmesa));
  }
  std::vector<EGLDeviceEXT> handles(static_cast<std::size_t>(count));
  api.queryDevices(count, handles.data(), &count);
  std::vector<EglDevice> devices;
  devices.reserve(handles.size());
  for (EGLint i = 0; i < count; ++i) devices.push_back({handles[i], describe(api, handles[i], i)});
  return devices;
}

std::vector<DeviceInfo> infosOf(const std::vector<EglDevice>& devices) {
  std::vector<DeviceInfo> out;
  out.reserve(devices.size());
  for (const EglDevice& d : devices) out.push_back(d.info);
  return out;
}

std::string listing(const std::vector<EglDevice>& devices) {
  std::string out;
  for (const EglDevice& d : devices) {
    if (!out.empty()) out += ", ";
    out += std::to_string(d.info.index) + ": " + d.info.name;
  }
  return out;
}

class EglContext final : public Context {
 public:
  EglContext(ContextInfo info, EGLDisplay display, EGLContext context)
      : Context(std::move(info)), display_(display), context_(context) {}
  EglContext(const EglContext&) = delete;
  EglContext& operator=(const EglContext&) = delete;
  ~EglContext() override {
    eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    eglDestroyContext(display_, context_);
    eglTerminate(display_);
    eglReleaseThread();
  }

 protected:
  GlProc procAddress(const char* name) const override { return eglGetProcAddress(name); }

 private:
  EGLDisplay display_;
  EGLContext context_;
};

// Tries each version of the ladder on one device; returns the context or the reason it failed.
// `earlier` names the devices that failed before it: a context made after a fallback says so.
std::unique_ptr<Context> tryDevice(const EglDeviceApi& api, const EglDevice& device,
                                   const std::vector<DeviceInfo>& all, bool debug, GlApi gl_api, std::string& failure,
                                   const std::string& earlier) {
  const bool es = gl_api == GlApi::gles;
  EGLDisplay display = api.getPlatformDisplay(EGL_PLATFORM_DEVICE_EXT, device.handle, nullptr);
  EGLint major = 0;
  EGLint minor = 0;
  if (display == EGL_NO_DISPLAY || !eglInitialize(display, &major, &minor)) {
    failure = "eglInitialize failed (" + eglErrorName(eglGetError()) + ")";
    return nullptr;
  }
  const char* ext = eglQueryString(display, EGL_EXTENSIONS);
  if (!hasExtension(ext, "EGL_KHR_surfaceless_context") || !eglBindAPI(es ? EGL_OPENGL_ES_API : EGL_OPENGL_API)) {
    failure = es ? "the display lacks EGL_KHR_surfaceless_context or OpenGL ES"
                 : "the display lacks EGL_KHR_surfaceless_context or desktop OpenGL";
    eglTerminate(display);
    return nullptr;
  }
  EGLConfig config = EGL_NO_CONFIG_KHR;
  if (!hasExtension(ext, "EGL_KHR_no_config_context")) {
    const EGLint want[] = {EGL_RENDERABLE_TYPE, es ? EGL_OPENGL_ES3_BIT : EGL_OPENGL_BIT, EGL_NONE};
    EGLint n = 0;
    if (!eglChooseConfig(display, want, &config, 1, &n) || n < 1) {
      failure = "no OpenGL config and no EGL_KHR_no_config_context";
      eglTerminate(display);
      return nullptr;
    }
  }
  ContextInfo info{Backend::egl, device.info, all, std::nullopt, gl_api, {}, {}, {}};
  if (!earlier.empty()) {
    // Not silent: the renderer that runs is not the one preferred, and the user must see why.
    info.fallback = "fell back to device " + std::to_string(device.info.index) + " (" + device.info.name +
                    ") because " + earlier + "; pass --device to choose";
    info.notes.push_back(info.fallback);
  }
  // EGL_CONTEXT_OPENGL_DEBUG is EGL 1.5's; a 1.4 display refuses it (EGL_BAD_ATTRIBUTE) even as
  // EGL_FALSE. nouveau's nv50 display is 1.4 (measured), and EGL_KHR_create_context's flag
  // gives the same debug context there.
  const bool egl15 = major > 1 || (major == 1 && minor >= 5);
  const EGLint debug_key = egl15 ? EGL_CONTEXT_OPENGL_DEBUG : EGL_CONTEXT_FLAGS_KHR;
  const EGLint debug_value = egl15 ? (debug ? EGL_TRUE : EGL_FALSE) : (debug ? EGL_CONTEXT_OPENGL_DEBUG_BIT_KHR : 0);
  const std::string kind = es ? "OpenGL ES " : "OpenGL ";
  for (const GlVersion& v : es ? esContextVersionLadder() : contextVersionLadder()) {
    // clang-format off: one attribute pair a line; an ES context has no profile
    const EGLint attribs[] = {EGL_CONTEXT_MAJOR_VERSION,
                              v.major,
                              EGL_CONTEXT_MINOR_VERSION,
                              v.minor,
                              debug_key,
                              debug_value,
                              es ? EGL_NONE : EGL_CONTEXT_OPENGL_PROFILE_MASK,
                              EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT,
                              EGL_NONE};
    // clang-format on
    EGLContext context = eglCreateContext(display, config, EGL_NO_CONTEXT, attribs);
    if (context == EGL_NO_CONTEXT) {
      info.notes.push_back(kind + toString(v) + (es ? "" : " core") + " refused (" + eglErrorName(eglGetError()) + ")");
      continue;
    }
    if (!eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, context)) {
      failure = "eglMakeCurrent failed (" + eglErrorName(eglGetError()) + ")";
      eglDestroyContext(display, context);
      eglTerminate(display);
      return nullptr;
    }
    return std::make_unique<EglContext>(std::move(info), display, context);
  }
  failure = std::string(es ? "no OpenGL ES 3.0 context or better (" : "no OpenGL 3.3 core context or better (") +
            oneLine(info.notes.back()) + ")";
  eglTerminate(display);
  return nullptr;
}

}  // namespace

std::vector<DeviceInfo> listEglDevices() {
  return infosOf(enumerate(loadDeviceApi()));
}

std::unique_ptr<Context> createEglContext(std::optional<int> device, bool debug, GlApi gl_api) {
  const EglDeviceApi api = loadDeviceApi();
  const std::vector<EglDevice> devices = enumerate(api);
  const std::vector<DeviceInfo> infos = infosOf(devices);

  std::vector<const EglDevice*> order;
  if (device) {
    if (*device < 0 || *device >= static_cast<int>(devices.size())) {
      throw UsageError("--device " + std::to_string(*device) + " is out of range: EGL lists " +
                       std::to_string(devices.size()) + " device(s) (" + listing(devices) +
                       "); pick one of those indices");
    }
    order.push_back(&devices[static_cast<std::size_t>(*device)]);
  } else {
    order.reserve(devices.size());
    for (const EglDevice& d : devices) order.push_back(&d);
    // Hardware first; stable so that among equals the driver's own order stands.
    std::stable_partition(order.begin(), order.end(), [](const EglDevice* d) { return d->info.hardware; });
  }
  std::string failures;
  for (const EglDevice* d : order) {
    std::string failure;
    if (auto context = tryDevice(api, *d, infos, debug, gl_api, failure, failures)) return context;
    if (!failures.empty()) failures += "; ";
    failures += "device " + std::to_string(d->info.index) + " (" + d->info.name + "): " + failure;
  }
  throw EnvironmentError("no EGL context could be made: " + failures + "; " + std::string(kTryOsmesa));
}

}  // namespace texbench
