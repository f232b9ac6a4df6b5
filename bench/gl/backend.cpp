#include "gl/backend.hpp"

#include <array>

#include "core/errors.hpp"

namespace texbench {

Backend parseBackend(std::string_view text) {
  if (text == "egl") return Backend::egl;
  if (text == "osmesa") return Backend::osmesa;
  throw UsageError("unknown backend '" + std::string(text) + "'; use --backend egl or --backend osmesa");
}

std::string_view backendName(Backend backend) {
  switch (backend) {
    case Backend::egl:
      return "egl";
    case Backend::osmesa:
      return "osmesa";
  }
  return "unknown";
}

GlApi parseApi(std::string_view text) {
  if (text == "gl") return GlApi::gl;
  if (text == "gles") return GlApi::gles;
  throw UsageError("unknown --api '" + std::string(text) + "'; use --api gl (desktop OpenGL, the default) or --api gles (OpenGL ES 3)");
}

std::string_view apiName(GlApi api) { return api == GlApi::gles ? "gles" : "gl"; }

std::span<const GalliumDriver> galliumDrivers() {
  static constexpr std::array<GalliumDriver, 2> kAll = {GalliumDriver::llvmpipe, GalliumDriver::softpipe};
  return kAll;
}

std::string_view driverName(GalliumDriver driver) {
  switch (driver) {
    case GalliumDriver::llvmpipe:
      return "llvmpipe";
    case GalliumDriver::softpipe:
      return "softpipe";
  }
  return "unknown";
}

GalliumDriver parseDriver(std::string_view text, Backend backend) {
  std::string names;
  for (GalliumDriver d : galliumDrivers()) names.append(names.empty() ? "" : ", ").append(driverName(d));
  if (backend != Backend::osmesa) {
    throw UsageError("--driver " + std::string(text) + " needs --backend osmesa (OSMesa's Gallium driver: " +
                     names + "); EGL picks its driver by --device");
  }
  for (GalliumDriver d : galliumDrivers())
    if (driverName(d) == text) return d;
  throw UsageError("unknown --driver '" + std::string(text) + "'; OSMesa's drivers are " + names);
}

std::vector<std::string> stackArgs(const StackRequest& stack) {
  if (!stack.target.empty()) return {"--target", stack.target};
  std::vector<std::string> a{"--backend", std::string(backendName(stack.backend))};
  if (stack.device) a.insert(a.end(), {"--device", std::to_string(*stack.device)});
  if (stack.driver) a.insert(a.end(), {"--driver", std::string(driverName(*stack.driver))});
  if (stack.api == GlApi::gles) a.insert(a.end(), {"--api", "gles"});
  return a;
}

std::string stackFlags(const StackRequest& stack) {
  std::string s;
  for (const std::string& a : stackArgs(stack)) s += (s.empty() ? "" : " ") + a;
  return s;
}

}  // namespace texbench
