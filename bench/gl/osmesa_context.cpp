#include "gl/osmesa_context.hpp"

// glad's header first: it stands in for GL/gl.h, which osmesa.h would otherwise pull in.
#include "gl/gl.hpp"
// clang-format off
#include <GL/osmesa.h>
// clang-format on

#include <dlfcn.h>

#include <array>
#include <cstdlib>
#include <string>

#include "core/errors.hpp"

namespace texbench {
namespace {

// libOSMesa, loaded when an OSMesa context is asked for: it links Mesa's gallium with LLVM,
// 0.12 s and 53 MB of every start when linked, for the one backend most commands never use.
// Kept loaded for the process (a context is one per process, and Mesa does not unload cleanly).
struct OsmesaLibrary {
  decltype(&OSMesaCreateContextAttribs) create = nullptr;
  decltype(&OSMesaMakeCurrent) make_current = nullptr;
  decltype(&OSMesaDestroyContext) destroy = nullptr;
  decltype(&OSMesaGetProcAddress) proc_address = nullptr;
  std::string why;  // why it did not load, "" when it did
};

OsmesaLibrary loadOsmesa() {
  OsmesaLibrary lib;
  void* handle = nullptr;
  std::string tried;
  // The soname Debian's libosmesa6 ships, then the development link.
  for (const char* name : {"libOSMesa.so.8", "libOSMesa.so"}) {
    handle = ::dlopen(name, RTLD_NOW | RTLD_LOCAL);
    if (handle) break;
    const char* e = ::dlerror();
    tried += std::string(tried.empty() ? "" : "; ") + (e ? e : name);
  }
  if (!handle) {
    lib.why = "--backend osmesa needs libOSMesa.so.8, which does not load (" + tried +
              "); install Debian's libosmesa6, or use --backend egl";
    return lib;
  }
  lib.create = reinterpret_cast<decltype(lib.create)>(::dlsym(handle, "OSMesaCreateContextAttribs"));
  lib.make_current = reinterpret_cast<decltype(lib.make_current)>(::dlsym(handle, "OSMesaMakeCurrent"));
  lib.destroy = reinterpret_cast<decltype(lib.destroy)>(::dlsym(handle, "OSMesaDestroyContext"));
  lib.proc_address = reinterpret_cast<decltype(lib.proc_address)>(::dlsym(handle, "OSMesaGetProcAddress"));
  if (!lib.create || !lib.make_current || !lib.destroy || !lib.proc_address)
    lib.why = "the libOSMesa that loaded lacks OSMesaCreateContextAttribs (an OSMesa older than Mesa 17); "
              "install Debian's libosmesa6, or use --backend egl";
  return lib;
}

const OsmesaLibrary& osmesa() {
  static const OsmesaLibrary lib = loadOsmesa();  // once a process, on first use
  if (!lib.why.empty()) throw ModuleError(lib.why);
  return lib;
}

DeviceInfo osmesaDevice() {
  return DeviceInfo{0, "OSMesa (Mesa software rasteriser)", false, ""};
}

class OsmesaContext final : public Context {
 public:
  OsmesaContext(ContextInfo info, OSMesaContext context) : Context(std::move(info)), context_(context) {}
  OsmesaContext(const OsmesaContext&) = delete;
  OsmesaContext& operator=(const OsmesaContext&) = delete;
  ~OsmesaContext() override {
    osmesa().make_current(nullptr, nullptr, GL_UNSIGNED_BYTE, 0, 0);
    osmesa().destroy(context_);
  }
  // OSMesaMakeCurrent keeps a pointer to this buffer; it must not move, hence the heap array.
  void makeCurrent() {
    if (!osmesa().make_current(context_, buffer_->data(), GL_UNSIGNED_BYTE, 1, 1)) {
      throw EnvironmentError("OSMesaMakeCurrent failed; try --backend egl");
    }
  }

 protected:
  GlProc procAddress(const char* name) const override { return osmesa().proc_address(name); }

 private:
  OSMesaContext context_;
  std::unique_ptr<std::array<unsigned char, 4>> buffer_ = std::make_unique<std::array<unsigned char, 4>>();
};

}  // namespace

std::vector<DeviceInfo> listOsmesaDevices() {
  return {osmesaDevice()};
}

std::unique_ptr<Context> createOsmesaContext(std::optional<int> device, std::optional<GalliumDriver> driver) {
  if (device && *device != 0) {
    throw UsageError("--device " + std::to_string(*device) +
                     " is out of range: OSMesa has one device (0: Mesa software rasteriser)");
  }
  // Mesa has no API for the choice: the environment is the interface, read once per process,
  // which is also texbench's lifetime of a context (one per process).
  if (driver) ::setenv("GALLIUM_DRIVER", std::string(driverName(*driver)).c_str(), 1);
  ContextInfo info{Backend::osmesa, osmesaDevice(), listOsmesaDevices(), driver, {}, {}, {}};
  for (const GlVersion& v : contextVersionLadder()) {
    // The default framebuffer is never drawn to (texbench renders into FBOs): no depth here.
    const int attribs[] = {OSMESA_FORMAT,
                           OSMESA_RGBA,
                           OSMESA_DEPTH_BITS,
                           0,
                           OSMESA_STENCIL_BITS,
                           0,
                           OSMESA_ACCUM_BITS,
                           0,
                           OSMESA_PROFILE,
                           OSMESA_CORE_PROFILE,
                           OSMESA_CONTEXT_MAJOR_VERSION,
                           v.major,
                           OSMESA_CONTEXT_MINOR_VERSION,
                           v.minor,
                           0};
    OSMesaContext raw = osmesa().create(attribs, nullptr);
    if (raw == nullptr) {
      info.notes.push_back("OpenGL " + toString(v) + " core refused by OSMesa");
      continue;
    }
    auto context = std::make_unique<OsmesaContext>(std::move(info), raw);
    context->makeCurrent();
    return context;
  }
  throw EnvironmentError("OSMesa made no OpenGL 3.3 core context or better; try --backend egl");
}

}  // namespace texbench
