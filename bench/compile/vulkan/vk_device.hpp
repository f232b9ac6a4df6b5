#pragma once
// A Vulkan device that compiles pipelines and says what its compiler made of them
// (VK_KHR_pipeline_executable_properties): RADV's null device for an AMD family, ANV on the Intel
// drm-shim, or the machine's own GPU. Instance and device are owned here (move-only), so a target's
// process destroys them however its work ends.
#include <cstdint>
#include <string>

#include <vulkan/vulkan.h>

namespace texbench {

// Which physical device to take: the one whose name holds `name_tag` (the ICD chosen by the
// environment lists only its own), or with `hardware_only` the first that is not a CPU.
struct DeviceChoice {
  std::string name_tag;
  bool hardware_only = false;
};

struct VulkanDeviceInfo {
  std::string name;         // "AMD RADV NAVI21" / "Null hardware (RADV NAVI21)"? as the driver says
  std::string driver_name;  // VkPhysicalDeviceDriverProperties: "radv", "Intel open-source Mesa driver"
  std::string driver_info;  // "Mesa 22.3.6"
  std::string api_version;  // "1.3.230"
  std::uint32_t vendor_id = 0, device_id = 0;
  bool tessellation = false;
};

class VulkanDevice {
 public:
  // Throws EnvironmentError (exit 2) naming what is missing: no Vulkan loader or driver, no such
  // device, or a device without pipeline statistics.
  explicit VulkanDevice(const DeviceChoice& choice);
  ~VulkanDevice();
  VulkanDevice(const VulkanDevice&) = delete;
  VulkanDevice& operator=(const VulkanDevice&) = delete;

  VkDevice device() const { return device_; }
  const VulkanDeviceInfo& info() const { return info_; }
  PFN_vkGetPipelineExecutablePropertiesKHR executableProperties() const { return executable_properties_; }
  PFN_vkGetPipelineExecutableStatisticsKHR executableStatistics() const { return executable_statistics_; }

 private:
  VkInstance instance_ = VK_NULL_HANDLE;
  VkDevice device_ = VK_NULL_HANDLE;
  VulkanDeviceInfo info_;
  PFN_vkGetPipelineExecutablePropertiesKHR executable_properties_ = nullptr;
  PFN_vkGetPipelineExecutableStatisticsKHR executable_statistics_ = nullptr;
};

// "1.3.230" from a VkPhysicalDeviceProperties::apiVersion.
std::string vulkanVersionName(std::uint32_t version);

}  // namespace texbench
