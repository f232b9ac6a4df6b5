#include "gl/osmesa_context.hpp"

// glad's header first: it stands in for GL/gl.h, which osmesa.h would otherwise pull in.
#include "gl/gl.hpp"
// clang-format off
#include <GL/osmesa.h>
// clang-format on

#include <array>
#include <cstdlib>
#include <string>

#include "core/errors.hpp"

namespace texbench {
namespace {

DeviceInfo osmesaDevice() {
  return DeviceInfo{0, "OSMesa (Mesa software rasteriser)", false, ""};
}

class OsmesaContext final : public Context {
 public:
  OsmesaContext(ContextInfo info, OSMesaContext context) : Context(std::move(info)), context_(context) {}
  OsmesaContext(const OsmesaContext&) = delete;
  OsmesaContext& operator=(const OsmesaContext&) = delete;
  ~OsmesaContext() override {
    OSMesaMakeCurrent(nullptr, nullptr, GL_UNSIGNED_BYTE, 0, 0);
    OSMesaDestroyContext(context_);
  }
  // OSMesaMakeCurrent keeps a pointer to this buffer; it must not move, hence the heap array.
  void makeCurrent() {
    if (!OSMesaMakeCurrent(context_, buffer_->data(), GL_UNSIGNED_BYTE, 1, 1)) {
      throw EnvironmentError("OSMesaMakeCurrent failed; try --backend egl");
    }
  }

 protected:
  GlProc procAddress(const char* name) const override { return OSMesaGetProcAddress(name); }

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
    OSMesaContext raw = OSMesaCreateContextAttribs(attribs, nullptr);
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
