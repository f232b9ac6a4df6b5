#pragma once
#include <memory>
#include <optional>
#include <vector>

#include "gl/context.hpp"

namespace texbench {

// OSMesa: Mesa's off-screen library, one software device; a core context rendering into an
// FBO (its own 1x1 buffer is only there to make it current).
// `driver` is handed to Mesa as GALLIUM_DRIVER, which it reads when the first context is made.
std::unique_ptr<Context> createOsmesaContext(std::optional<int> device, std::optional<GalliumDriver> driver);
std::vector<DeviceInfo> listOsmesaDevices();

}  // namespace texbench
