#pragma once
#include <string>
#include <string_view>

namespace texbench {

// How texbench gets a headless GL context. EGL's device platform is the default; OSMesa is
// the fallback for systems without a usable EGL device (it left recent Mesa releases).
enum class Backend { egl, osmesa };

// Parses a --backend value; throws UsageError naming the value and the choices.
Backend parseBackend(std::string_view text);
std::string_view backendName(Backend backend);

}  // namespace texbench
