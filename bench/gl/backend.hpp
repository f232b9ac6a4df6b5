#pragma once
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace texbench {

// How texbench gets a headless GL context. EGL's device platform is the default; OSMesa is
// the fallback for systems without a usable EGL device (it left recent Mesa releases).
enum class Backend { egl, osmesa };

// Parses a --backend value; throws UsageError naming the value and the choices.
Backend parseBackend(std::string_view text);
std::string_view backendName(Backend backend);

// The API a context speaks: desktop OpenGL (core profile), or OpenGL ES 3.x, the API of phones,
// tablets and boards (Adreno, Mali, VideoCore), reached through EGL only. Techniques are the same
// programs either way: shader_assembly writes them as GLSL ES for an ES context.
enum class GlApi { gl, gles };
// Parses an --api value; throws UsageError naming the value and the choices.
GlApi parseApi(std::string_view text);
std::string_view apiName(GlApi api);  // "gl", "gles"

// The Gallium drivers Debian's OSMesa is built with: Mesa's two CPU rasterisers. llvmpipe
// compiles shaders to SIMD code and rasterises in threads; softpipe interprets them on one
// thread, slowly, but its timer queries measure the rendering (platform notes).
enum class GalliumDriver { llvmpipe, softpipe };

std::span<const GalliumDriver> galliumDrivers();
std::string_view driverName(GalliumDriver driver);
// Parses a --driver value for `backend`; throws UsageError for an unknown name (listing the
// drivers) or for a backend that does not take one (EGL picks its driver by device).
GalliumDriver parseDriver(std::string_view text, Backend backend);

// The stack a context was asked for, as the user names it on the command line:
// "--backend osmesa --driver softpipe", "--backend egl --device 1".
struct StackRequest {
  Backend backend = Backend::egl;
  std::optional<int> device;
  std::optional<GalliumDriver> driver;
  GlApi api = GlApi::gl;  // gles: "--api gles" (EGL only)
  // A compile-only stack: a GPU compiler started on Mesa's drm-shim ("tgl"; compile/targets.hpp).
  // Its flags are `--target NAME`; backend and device are then the shim's own.
  std::string target;
};
// The flags that pick the stack, as arguments (for a child process) and as one line (for people).
std::vector<std::string> stackArgs(const StackRequest& stack);
std::string stackFlags(const StackRequest& stack);

}  // namespace texbench
