#include "compile/vulkan/vk_device.hpp"

#include <cstring>
#include <vector>

#include "core/errors.hpp"

namespace texbench {
namespace {

std::vector<VkPhysicalDevice> physicalDevices(VkInstance instance) {
  std::uint32_t count = 0;
  vkEnumeratePhysicalDevices(instance, &count, nullptr);
  std::vector<VkPhysicalDevice> out(count);
  if (count > 0) vkEnumeratePhysicalDevices(instance, &count, out.data());
  out.resize(count);
  return out;
}

bool hasExtension(VkPhysicalDevice d, const char* name) {
  std::uint32_t count = 0;
  vkEnumerateDeviceExtensionProperties(d, nullptr, &count, nullptr);
  std::vector<VkExtensionProperties> list(count);
  if (count > 0) vkEnumerateDeviceExtensionProperties(d, nullptr, &count, list.data());
  for (const VkExtensionProperties& e : list)
    if (std::strcmp(e.extensionName, name) == 0) return true;
  return false;
}

VulkanDeviceInfo describe(VkPhysicalDevice d) {
  VkPhysicalDeviceDriverProperties driver{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_DRIVER_PROPERTIES};
  VkPhysicalDeviceProperties2 props{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_PROPERTIES_2};
  const bool has_driver = hasExtension(d, VK_KHR_DRIVER_PROPERTIES_EXTENSION_NAME);
  if (has_driver) props.pNext = &driver;
  vkGetPhysicalDeviceProperties2(d, &props);
  VkPhysicalDeviceFeatures features{};
  vkGetPhysicalDeviceFeatures(d, &features);
  VulkanDeviceInfo info;
  info.name = props.properties.deviceName;
  if (has_driver) {
    info.driver_name = driver.driverName;
    info.driver_info = driver.driverInfo;
  }
  info.api_version = vulkanVersionName(props.properties.apiVersion);
  info.vendor_id = props.properties.vendorID;
  info.device_id = props.properties.deviceID;
  info.tessellation = features.tessellationShader == VK_TRUE;
  return info;
}

VkPhysicalDevice choose(VkInstance instance, const DeviceChoice& choice, std::string& seen) {
  for (VkPhysicalDevice d : physicalDevices(instance)) {
    VkPhysicalDeviceProperties p{};
    vkGetPhysicalDeviceProperties(d, &p);
    seen.append(seen.empty() ? "" : ", ").append(p.deviceName);
    if (choice.hardware_only && p.deviceType == VK_PHYSICAL_DEVICE_TYPE_CPU) continue;
    if (!choice.name_tag.empty() && std::strstr(p.deviceName, choice.name_tag.c_str()) == nullptr) continue;
    return d;
  }
  return VK_NULL_HANDLE;
}

}  // namespace

std::string vulkanVersionName(std::uint32_t v) {
  return std::to_string(VK_API_VERSION_MAJOR(v)) + "." + std::to_string(VK_API_VERSION_MINOR(v)) + "." +
         std::to_string(VK_API_VERSION_PATCH(v));
}

VulkanDevice::VulkanDevice(const DeviceChoice& choice) {
  VkApplicationInfo app{VK_STRUCTURE_TYPE_APPLICATION_INFO};
  app.pApplicationName = "texbench compile";
  app.apiVersion = VK_API_VERSION_1_1;
  VkInstanceCreateInfo ici{VK_STRUCTURE_TYPE_INSTANCE_CREATE_INFO};
  ici.pApplicationInfo = &app;
  if (const VkResult r = vkCreateInstance(&ici, nullptr, &instance_); r != VK_SUCCESS)
    throw EnvironmentError("no Vulkan instance (vkCreateInstance returned " + std::to_string(r) +
                           "): install mesa-vulkan-drivers and libvulkan1 (scripts/setup does)");
  std::string seen;
  const VkPhysicalDevice physical = choose(instance_, choice, seen);
  if (physical == VK_NULL_HANDLE) {
    vkDestroyInstance(instance_, nullptr);
    throw EnvironmentError(std::string("no Vulkan device ") +
                           (choice.hardware_only ? "that is a GPU" : "named '" + choice.name_tag + "'") +
                           (seen.empty() ? " (Vulkan lists none)" : " (Vulkan lists: " + seen + ")"));
  }
  info_ = describe(physical);
  if (!hasExtension(physical, VK_KHR_PIPELINE_EXECUTABLE_PROPERTIES_EXTENSION_NAME)) {
    vkDestroyInstance(instance_, nullptr);
    throw EnvironmentError(info_.name + "'s driver has no VK_KHR_pipeline_executable_properties: it does not say what "
                           "its compiler made of a pipeline");
  }
  const float priority = 1.0f;
  VkDeviceQueueCreateInfo queue{VK_STRUCTURE_TYPE_DEVICE_QUEUE_CREATE_INFO};
  queue.queueFamilyIndex = 0;
  queue.queueCount = 1;
  queue.pQueuePriorities = &priority;
  VkPhysicalDevicePipelineExecutablePropertiesFeaturesKHR exec{
      VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_PIPELINE_EXECUTABLE_PROPERTIES_FEATURES_KHR};
  exec.pipelineExecutableInfo = VK_TRUE;
  VkPhysicalDeviceFeatures have{};
  vkGetPhysicalDeviceFeatures(physical, &have);
  VkPhysicalDeviceFeatures features{};
  features.tessellationShader = have.tessellationShader;
  features.geometryShader = have.geometryShader;
  const char* extensions[] = {VK_KHR_PIPELINE_EXECUTABLE_PROPERTIES_EXTENSION_NAME};
  VkDeviceCreateInfo dci{VK_STRUCTURE_TYPE_DEVICE_CREATE_INFO};
  dci.pNext = &exec;
  dci.queueCreateInfoCount = 1;
  dci.pQueueCreateInfos = &queue;
  dci.enabledExtensionCount = 1;
  dci.ppEnabledExtensionNames = extensions;
  dci.pEnabledFeatures = &features;
  if (const VkResult r = vkCreateDevice(physical, &dci, nullptr, &device_); r != VK_SUCCESS) {
    vkDestroyInstance(instance_, nullptr);
    throw EnvironmentError("could not create a Vulkan device on " + info_.name + " (vkCreateDevice returned " +
                           std::to_string(r) + ")");
  }
  executable_properties_ = reinterpret_cast<PFN_vkGetPipelineExecutablePropertiesKHR>(
      vkGetDeviceProcAddr(device_, "vkGetPipelineExecutablePropertiesKHR"));
  executable_statistics_ = reinterpret_cast<PFN_vkGetPipelineExecutableStatisticsKHR>(
      vkGetDeviceProcAddr(device_, "vkGetPipelineExecutableStatisticsKHR"));
  if (!executable_properties_ || !executable_statistics_) {
    vkDestroyDevice(device_, nullptr);
    vkDestroyInstance(instance_, nullptr);
    throw EnvironmentError(info_.name + " lists VK_KHR_pipeline_executable_properties but gives none of its functions");
  }
}

VulkanDevice::~VulkanDevice() {
  if (device_ != VK_NULL_HANDLE) vkDestroyDevice(device_, nullptr);
  if (instance_ != VK_NULL_HANDLE) vkDestroyInstance(instance_, nullptr);
}

}  // namespace texbench
