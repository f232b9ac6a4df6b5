#include "gl/backend.hpp"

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

}  // namespace texbench
