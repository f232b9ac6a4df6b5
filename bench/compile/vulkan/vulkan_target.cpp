#include "compile/vulkan/vulkan_target.hpp"

#include <cstdio>

#include "core/errors.hpp"

namespace texbench {

std::string vendorOfPciId(std::uint32_t id) {
  switch (id) {
    case 0x10de:
      return "nvidia";
    case 0x1002:
      return "amd";
    case 0x8086:
      return "intel";
    // The phones' and boards' makers: as their Vulkan drivers report them (PCI-SIG ids; Vivante
    // has Khronos's VK_VENDOR_ID_VIV).
    case 0x5143:
      return "qualcomm";
    case 0x13b5:
      return "arm";
    case 0x14e4:
      return "broadcom";
    case 0x10001:
      return "vivante";
    default: {
      char buf[16];
      std::snprintf(buf, sizeof buf, "0x%04x", id);
      return buf;
    }
  }
}

VulkanTarget openVulkanTarget(const CompileTarget& target) {
  if (target.api != CompileApi::vulkan) throw UsageError(std::string(target.name) + " compiles through GL, not Vulkan");
  VulkanTarget t;
  t.target = &target;
  const bool own_gpu = target.name == deviceTarget().name;
  DrmShim shim;
  if (!target.shim.empty()) {
    shim = findDrmShim(target.shim);
    t.drm_shim = shim.library;
  }
  t.device = std::make_unique<VulkanDevice>(DeviceChoice{std::string(target.renderer_tag), own_gpu});
  const VulkanDeviceInfo& info = t.device->info();
  t.vendor = own_gpu ? vendorOfPciId(info.vendor_id) : std::string(target.vendor);
  t.mesa_version = mesaVersionOf(info.driver_info);
  // By the driver, not the maker: AMDVLK on an AMD GPU does not name its statistics as RADV does.
  t.dialect = info.driver_name == "radv" ? "amd"
              : info.driver_name.find("Intel open-source Mesa") != std::string::npos ? "intel"
              : info.driver_name.find("turnip") != std::string::npos                 ? "qualcomm"
                                                                                    : "other";
  if (!own_gpu && t.mesa_version.empty())
    throw EnvironmentError(std::string(target.name) + " answered with " + info.name + " (" + info.driver_info +
                           "), which is not Mesa's " + std::string(target.driver));
  // ANV on the Intel shim: the shim and the driver must be one Mesa, as for iris.
  if (!shim.mesa_version.empty() && shim.mesa_version != t.mesa_version)
    throw EnvironmentError("the drm-shim at " + shim.library + " was built from Mesa " + shim.mesa_version +
                           ", but " + std::string(target.driver) + " is Mesa " + t.mesa_version +
                           "; rebuild it with scripts/drm-shim");
  return t;
}

nlohmann::ordered_json vulkanTargetInfoJson(const VulkanTarget& t) {
  const CompileTarget& target = *t.target;
  const VulkanDeviceInfo& info = t.device->info();
  const bool own_gpu = target.name == deviceTarget().name;
  const std::string reason = own_gpu ? "compile-only: texbench times frames through GL; this entry reads what the "
                                       "GPU's own Vulkan compiler makes of each program"
                                     : "compile-only: the device executes nothing, so no frame is timed";
  char ids[32];
  std::snprintf(ids, sizeof ids, "0x%04x:0x%04x", info.vendor_id, info.device_id);
  return {{"target", target.name},
          {"compile_only", true},
          {"api", "vulkan"},
          {"backend", "vulkan"},
          {"gpu_vendor", t.vendor},
          {"driver", own_gpu ? info.driver_name : std::string(target.driver)},
          {"generation", target.generation},
          {"vendor", info.driver_name},
          {"renderer", info.name},
          {"pci_id", ids},
          {"chip", target.env_key.empty() ? std::string() : std::string(target.env_key) + "=" + std::string(target.env_value)},
          {"version", "Vulkan " + info.api_version + " (" + info.driver_info + ")"},
          {"glsl_version", "SPIR-V 1.3 from GLSL by glslang (relaxed Vulkan rules)"},
          {"context_version", info.api_version},
          {"tessellation_shaders", info.tessellation},
          {"mesa_version", t.mesa_version},
          {"drm_shim", t.drm_shim},
          {"timer_query", {{"trusted", false}, {"reason", reason}}},
          {"timing_source", "none"},
          {"limitations", nlohmann::ordered_json::array()},
          {"reason", reason}};
}

}  // namespace texbench
