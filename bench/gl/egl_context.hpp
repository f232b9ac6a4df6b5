#pragma once
#include <memory>
#include <optional>
#include <vector>

#include "gl/context.hpp"

namespace texbench {

// EGL device platform: enumerate devices, prefer hardware over Mesa's software device, make a
// surfaceless, configless core context. `device` picks one by index instead.
// `debug` asks for a debug context, so drivers that only report to those (NVIDIA) send KHR_debug
// messages too.
std::unique_ptr<Context> createEglContext(std::optional<int> device, bool debug, GlApi api = GlApi::gl);
std::vector<DeviceInfo> listEglDevices();

}  // namespace texbench
