#pragma once
// A headless OpenGL context, made current on the calling thread for its whole life, with the
// GL loader filled from it. One context per process: glad's entry points are process-wide.
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "gl/backend.hpp"

namespace texbench {

class DebugLog;

struct GlVersion {
  int major = 0;
  int minor = 0;
  friend bool operator==(const GlVersion&, const GlVersion&) = default;
  friend auto operator<=>(const GlVersion&, const GlVersion&) =
      default;  // NOLINT(modernize-use-nullptr): clang-tidy 14 flags the 0 inside a defaulted <=>
};
std::string toString(GlVersion version);

#ifdef NDEBUG
inline constexpr bool kDebugBuild = false;
#else
inline constexpr bool kDebugBuild = true;
#endif

struct ContextRequest {
  Backend backend = Backend::egl;
  std::optional<int> device;  // index into the backend's device list; none = prefer hardware
  std::optional<GalliumDriver> driver;  // OSMesa only: GALLIUM_DRIVER, set before the context
  GlApi api = GlApi::gl;      // gles: an OpenGL ES 3.x context (EGL only)
  bool debug = kDebugBuild;   // KHR_debug messages of high severity become GlErrors
};

struct DeviceInfo {
  int index = 0;
  std::string name;
  bool hardware = false;
  std::string extensions;  // the device's own extension string, where the platform has one
};

struct ContextInfo {
  Backend backend = Backend::egl;
  DeviceInfo device;                // the one that runs
  std::vector<DeviceInfo> devices;  // every device the backend listed
  std::optional<GalliumDriver> driver;  // the one asked for (--driver); none = Mesa's default
  GlApi api = GlApi::gl;            // what the context speaks: desktop GL core, or GL ES
  GlVersion version;                // what the context reports, at least the one asked for
  std::vector<std::string> notes;   // what was tried and refused on the way, for the user
  std::string fallback;             // why preferred devices were passed over; empty when none was
};

// The GL versions asked for, best first: 4.5 core is the target; lower ones are accepted
// when that is all a driver offers, and capabilities.hpp says what each rules out.
std::vector<GlVersion> contextVersionLadder();
// The same for OpenGL ES: 3.2 (tessellation, geometry) down to 3.0, the first with GLSL ES 3.00,
// which every technique but tessellation needs at least (tests validate each as `300 es`).
std::vector<GlVersion> esContextVersionLadder();

using GlProc = void (*)();

class Context {
 public:
  Context(const Context&) = delete;
  Context& operator=(const Context&) = delete;
  virtual ~Context();

  const ContextInfo& info() const { return info_; }
  bool debugEnabled() const { return debug_ != nullptr; }
  // The KHR_debug sink (null without KHR_debug or a debug context): `texbench compile` reads
  // the compiler's notes from it.
  DebugLog* debugLog() const { return debug_.get(); }

  // Throws GlError when GL recorded an error or KHR_debug a message of high severity since the
  // last check; `where` names the step, for the message.
  void check(std::string_view where);

 protected:
  explicit Context(ContextInfo info);
  virtual GlProc procAddress(const char* name) const = 0;

 private:
  friend std::unique_ptr<Context> createContext(const ContextRequest& request);
  void loadGl(bool debug);

  ContextInfo info_;
  std::unique_ptr<DebugLog> debug_;
};

// Makes the context the request names, current on this thread, with GL loaded. Throws
// EnvironmentError (no device, no context of 3.3 core or better, a --driver the library did not
// honour) or UsageError (bad --device).
std::unique_ptr<Context> createContext(const ContextRequest& request);

// The devices a backend offers, without making a context (for `texbench info`).
std::vector<DeviceInfo> listDevices(Backend backend);

}  // namespace texbench
