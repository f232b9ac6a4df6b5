#pragma once
// A Vulkan compile target's device, inside the target's process (after enterTarget): RADV's null
// device for the AMD family asked, ANV or hasvk on the Intel shim, or this machine's GPU; checked to
// be the device and the Mesa asked for, never another one filed under the target's name.
#include <memory>

#include <nlohmann/json.hpp>

#include "compile/targets.hpp"
#include "compile/vulkan/vk_device.hpp"

namespace texbench {

struct VulkanTarget {
  const CompileTarget* target = nullptr;
  std::unique_ptr<VulkanDevice> device;
  std::string vendor;        // compile.csv's: the target's, or for `device` its GPU's maker
  std::string dialect;       // whose statistic names its driver uses: "amd" (RADV), "intel" (ANV), "" (by words)
  std::string mesa_version;  // "" for a driver that is not Mesa's
  std::string drm_shim;      // the shim's library, for ANV; ""
};

// Throws EnvironmentError (exit 2) saying what is missing or what answered instead.
VulkanTarget openVulkanTarget(const CompileTarget& target);

// What `info --target` says of it, in the keys targetInfoJson uses for a GL target.
nlohmann::ordered_json vulkanTargetInfoJson(const VulkanTarget& t);

// A PCI vendor id as compile.csv's vendor: 0x10de nvidia, 0x1002 amd, 0x8086 intel, else "0x...".
std::string vendorOfPciId(std::uint32_t id);

}  // namespace texbench
