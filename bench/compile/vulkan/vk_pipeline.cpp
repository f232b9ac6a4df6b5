#include "compile/vulkan/vk_pipeline.hpp"

#include <array>
#include <cstddef>
#include <map>
#include <utility>

#include "core/errors.hpp"
#include "geometry/mesh.hpp"

namespace texbench {
namespace {

// A device-owned Vulkan object, destroyed with it (move-only, like the GL handles).
template <class H, void (*Destroy)(VkDevice, H, const VkAllocationCallbacks*)>
class Owned {
 public:
  Owned(VkDevice d, H h) : device_(d), handle_(h) {}
  ~Owned() {
    if (handle_ != VK_NULL_HANDLE) Destroy(device_, handle_, nullptr);
  }
  Owned(Owned&& o) noexcept : device_(o.device_), handle_(std::exchange(o.handle_, VK_NULL_HANDLE)) {}
  Owned(const Owned&) = delete;
  Owned& operator=(const Owned&) = delete;
  Owned& operator=(Owned&&) = delete;
  H get() const { return handle_; }

 private:
  VkDevice device_;
  H handle_;
};
using ShaderModule = Owned<VkShaderModule, vkDestroyShaderModule>;
using SetLayout = Owned<VkDescriptorSetLayout, vkDestroyDescriptorSetLayout>;
using PipelineLayout = Owned<VkPipelineLayout, vkDestroyPipelineLayout>;
using RenderPass = Owned<VkRenderPass, vkDestroyRenderPass>;
using Pipeline = Owned<VkPipeline, vkDestroyPipeline>;

void check(VkResult r, const char* what) {
  if (r != VK_SUCCESS) throw ShaderError(std::string(what) + " failed (VkResult " + std::to_string(r) + ")");
}

VkShaderStageFlagBits stageBit(ShaderStage s) {
  switch (s) {
    case ShaderStage::tess_control:
      return VK_SHADER_STAGE_TESSELLATION_CONTROL_BIT;
    case ShaderStage::tess_evaluation:
      return VK_SHADER_STAGE_TESSELLATION_EVALUATION_BIT;
    case ShaderStage::geometry:
      return VK_SHADER_STAGE_GEOMETRY_BIT;
    case ShaderStage::fragment:
      return VK_SHADER_STAGE_FRAGMENT_BIT;
    default:
      return VK_SHADER_STAGE_VERTEX_BIT;
  }
}

VkDescriptorType descriptorType(DescriptorKind k) {
  switch (k) {
    case DescriptorKind::storage_buffer:
      return VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;
    case DescriptorKind::combined_image_sampler:
      return VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER;
    case DescriptorKind::sampled_image:
      return VK_DESCRIPTOR_TYPE_SAMPLED_IMAGE;
    case DescriptorKind::sampler:
      return VK_DESCRIPTOR_TYPE_SAMPLER;
    case DescriptorKind::storage_image:
      return VK_DESCRIPTOR_TYPE_STORAGE_IMAGE;
    default:
      return VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER;
  }
}

// The mesh's attributes as gpu_mesh.cpp feeds them to GL: one interleaved buffer of Vertex.
struct MeshAttribute {
  std::uint32_t location;
  VkFormat format;
  std::uint32_t offset;
};
constexpr std::array<MeshAttribute, 4> kMeshAttributes{{
    {0, VK_FORMAT_R32G32B32_SFLOAT, offsetof(Vertex, position)},
    {1, VK_FORMAT_R32G32B32_SFLOAT, offsetof(Vertex, normal)},
    {2, VK_FORMAT_R32G32B32A32_SFLOAT, offsetof(Vertex, tangent)},
    {3, VK_FORMAT_R32G32_SFLOAT, offsetof(Vertex, uv)},
}};

std::vector<VkVertexInputAttributeDescription> vertexAttributes(const PipelineInterface& interface) {
  std::vector<VkVertexInputAttributeDescription> out;
  for (const VertexInput& in : interface.vertex_inputs) {
    const MeshAttribute* found = nullptr;
    for (const MeshAttribute& a : kMeshAttributes)
      if (a.location == in.location) found = &a;
    if (!found)
      throw ShaderError("vertex input at location " + std::to_string(in.location) +
                        " is none of the mesh's attributes (0 position, 1 normal, 2 tangent, 3 uv)");
    out.push_back({found->location, 0, found->format, found->offset});
  }
  return out;
}

std::vector<SetLayout> setLayouts(VkDevice device, const PipelineInterface& interface) {
  std::map<std::uint32_t, std::vector<VkDescriptorSetLayoutBinding>> sets;
  for (const DescriptorBinding& b : interface.bindings) {
    VkShaderStageFlags stages = 0;
    for (ShaderStage s : b.stages) stages |= stageBit(s);
    sets[b.set].push_back({b.binding, descriptorType(b.kind), b.count, stages, nullptr});
  }
  std::vector<SetLayout> out;
  const std::uint32_t count = sets.empty() ? 0 : sets.rbegin()->first + 1;
  for (std::uint32_t set = 0; set < count; ++set) {
    const std::vector<VkDescriptorSetLayoutBinding>& bindings = sets[set];  // an unused set is empty
    VkDescriptorSetLayoutCreateInfo info{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO};
    info.bindingCount = static_cast<std::uint32_t>(bindings.size());
    info.pBindings = bindings.data();
    VkDescriptorSetLayout layout = VK_NULL_HANDLE;
    check(vkCreateDescriptorSetLayout(device, &info, nullptr, &layout), "vkCreateDescriptorSetLayout");
    out.emplace_back(device, layout);
  }
  return out;
}

PipelineLayout pipelineLayout(VkDevice device, const std::vector<SetLayout>& sets, std::uint32_t push_bytes) {
  std::vector<VkDescriptorSetLayout> raw;
  for (const SetLayout& s : sets) raw.push_back(s.get());
  const VkPushConstantRange push{VK_SHADER_STAGE_ALL_GRAPHICS, 0, push_bytes};
  VkPipelineLayoutCreateInfo info{VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO};
  info.setLayoutCount = static_cast<std::uint32_t>(raw.size());
  info.pSetLayouts = raw.data();
  info.pushConstantRangeCount = push_bytes > 0 ? 1 : 0;
  info.pPushConstantRanges = &push;
  VkPipelineLayout layout = VK_NULL_HANDLE;
  check(vkCreatePipelineLayout(device, &info, nullptr, &layout), "vkCreatePipelineLayout");
  return {device, layout};
}

// The GL target's formats: RGBA8 colour (OffscreenTarget), depth (GL's 24 bits; D32_SFLOAT here,
// which RADV and ANV render to, and Vulkan guarantees it or X8_D24; nothing of the depth format
// reaches the shaders, and pipeline creation does not check the attachment's support).
RenderPass renderPass(VkDevice device) {
  std::array<VkAttachmentDescription, 2> attachments{};
  attachments[0] = {0, VK_FORMAT_R8G8B8A8_UNORM, VK_SAMPLE_COUNT_1_BIT, VK_ATTACHMENT_LOAD_OP_CLEAR,
                    VK_ATTACHMENT_STORE_OP_STORE, VK_ATTACHMENT_LOAD_OP_DONT_CARE, VK_ATTACHMENT_STORE_OP_DONT_CARE,
                    VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL};
  attachments[1] = {0, VK_FORMAT_D32_SFLOAT, VK_SAMPLE_COUNT_1_BIT, VK_ATTACHMENT_LOAD_OP_CLEAR,
                    VK_ATTACHMENT_STORE_OP_DONT_CARE, VK_ATTACHMENT_LOAD_OP_DONT_CARE, VK_ATTACHMENT_STORE_OP_DONT_CARE,
                    VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL};
  const VkAttachmentReference color{0, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL};
  const VkAttachmentReference depth{1, VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL};
  VkSubpassDescription subpass{};
  subpass.pipelineBindPoint = VK_PIPELINE_BIND_POINT_GRAPHICS;
  subpass.colorAttachmentCount = 1;
  subpass.pColorAttachments = &color;
  subpass.pDepthStencilAttachment = &depth;
  VkRenderPassCreateInfo info{VK_STRUCTURE_TYPE_RENDER_PASS_CREATE_INFO};
  info.attachmentCount = static_cast<std::uint32_t>(attachments.size());
  info.pAttachments = attachments.data();
  info.subpassCount = 1;
  info.pSubpasses = &subpass;
  VkRenderPass pass = VK_NULL_HANDLE;
  check(vkCreateRenderPass(device, &info, nullptr, &pass), "vkCreateRenderPass");
  return {device, pass};
}

VkPipelineColorBlendAttachmentState blendOf(Blend blend) {
  VkPipelineColorBlendAttachmentState b{};
  b.colorWriteMask = VK_COLOR_COMPONENT_R_BIT | VK_COLOR_COMPONENT_G_BIT | VK_COLOR_COMPONENT_B_BIT | VK_COLOR_COMPONENT_A_BIT;
  if (blend == Blend::none) return b;
  b.blendEnable = VK_TRUE;
  const bool add = blend == Blend::add;  // else modulate2x: src*dst + dst*src, as applyBlend sets GL
  b.srcColorBlendFactor = b.srcAlphaBlendFactor = add ? VK_BLEND_FACTOR_ONE : VK_BLEND_FACTOR_DST_COLOR;
  b.dstColorBlendFactor = b.dstAlphaBlendFactor = add ? VK_BLEND_FACTOR_ONE : VK_BLEND_FACTOR_SRC_COLOR;
  b.colorBlendOp = b.alphaBlendOp = VK_BLEND_OP_ADD;
  return b;
}

std::vector<ShaderStage> stagesOf(VkShaderStageFlags flags) {
  std::vector<ShaderStage> out;
  for (ShaderStage s : {ShaderStage::vertex, ShaderStage::tess_control, ShaderStage::tess_evaluation, ShaderStage::geometry,
                        ShaderStage::fragment})
    if (flags & stageBit(s)) out.push_back(s);
  return out;
}

ExecutableStat statOf(const VkPipelineExecutableStatisticKHR& s) {
  ExecutableStat out{s.name, 0, ""};
  switch (s.format) {
    case VK_PIPELINE_EXECUTABLE_STATISTIC_FORMAT_BOOL32_KHR:
      out.value = s.value.b32 ? 1 : 0;
      out.text = s.value.b32 ? "true" : "false";
      break;
    case VK_PIPELINE_EXECUTABLE_STATISTIC_FORMAT_INT64_KHR:
      out.value = static_cast<double>(s.value.i64);
      out.text = std::to_string(s.value.i64);
      break;
    case VK_PIPELINE_EXECUTABLE_STATISTIC_FORMAT_UINT64_KHR:
      out.value = static_cast<double>(s.value.u64);
      out.text = std::to_string(s.value.u64);
      break;
    default:
      out.value = s.value.f64;
      out.text = std::to_string(s.value.f64);
      break;
  }
  return out;
}

std::vector<Executable> executablesOf(const VulkanDevice& device, VkPipeline pipeline) {
  VkPipelineInfoKHR info{VK_STRUCTURE_TYPE_PIPELINE_INFO_KHR};
  info.pipeline = pipeline;
  std::uint32_t count = 0;
  check(device.executableProperties()(device.device(), &info, &count, nullptr), "vkGetPipelineExecutablePropertiesKHR");
  std::vector<VkPipelineExecutablePropertiesKHR> props(count, {VK_STRUCTURE_TYPE_PIPELINE_EXECUTABLE_PROPERTIES_KHR});
  check(device.executableProperties()(device.device(), &info, &count, props.data()), "vkGetPipelineExecutablePropertiesKHR");
  std::vector<Executable> out;
  for (std::uint32_t i = 0; i < count; ++i) {
    Executable e{props[i].name, props[i].description, stagesOf(props[i].stages), props[i].subgroupSize, {}};
    VkPipelineExecutableInfoKHR which{VK_STRUCTURE_TYPE_PIPELINE_EXECUTABLE_INFO_KHR};
    which.pipeline = pipeline;
    which.executableIndex = i;
    std::uint32_t n = 0;
    check(device.executableStatistics()(device.device(), &which, &n, nullptr), "vkGetPipelineExecutableStatisticsKHR");
    std::vector<VkPipelineExecutableStatisticKHR> stats(n, {VK_STRUCTURE_TYPE_PIPELINE_EXECUTABLE_STATISTIC_KHR});
    check(device.executableStatistics()(device.device(), &which, &n, stats.data()), "vkGetPipelineExecutableStatisticsKHR");
    for (std::uint32_t k = 0; k < n; ++k) e.stats.push_back(statOf(stats[k]));
    out.push_back(std::move(e));
  }
  return out;
}

}  // namespace

std::vector<Executable> compilePass(const VulkanDevice& device, const std::vector<SpirvStage>& stages,
                                    const PipelineInterface& interface, const PassState& state) {
  const VkDevice d = device.device();
  std::vector<ShaderModule> modules;
  std::vector<VkPipelineShaderStageCreateInfo> stage_infos;
  for (const SpirvStage& s : stages) {
    VkShaderModuleCreateInfo mi{VK_STRUCTURE_TYPE_SHADER_MODULE_CREATE_INFO};
    mi.codeSize = s.words.size() * sizeof(std::uint32_t);
    mi.pCode = s.words.data();
    VkShaderModule m = VK_NULL_HANDLE;
    check(vkCreateShaderModule(d, &mi, nullptr, &m), "vkCreateShaderModule");
    modules.emplace_back(d, m);
    VkPipelineShaderStageCreateInfo si{VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO};
    si.stage = stageBit(s.stage);
    si.module = m;
    si.pName = "main";
    stage_infos.push_back(si);
  }
  const std::vector<SetLayout> sets = setLayouts(d, interface);
  const PipelineLayout layout = pipelineLayout(d, sets, interface.push_constant_bytes);
  const RenderPass pass = renderPass(d);

  const VkVertexInputBindingDescription binding{0, sizeof(Vertex), VK_VERTEX_INPUT_RATE_VERTEX};
  const std::vector<VkVertexInputAttributeDescription> attributes = vertexAttributes(interface);
  VkPipelineVertexInputStateCreateInfo vertex{VK_STRUCTURE_TYPE_PIPELINE_VERTEX_INPUT_STATE_CREATE_INFO};
  vertex.vertexBindingDescriptionCount = attributes.empty() ? 0 : 1;
  vertex.pVertexBindingDescriptions = &binding;
  vertex.vertexAttributeDescriptionCount = static_cast<std::uint32_t>(attributes.size());
  vertex.pVertexAttributeDescriptions = attributes.data();
  VkPipelineInputAssemblyStateCreateInfo assembly{VK_STRUCTURE_TYPE_PIPELINE_INPUT_ASSEMBLY_STATE_CREATE_INFO};
  assembly.topology = state.patches ? VK_PRIMITIVE_TOPOLOGY_PATCH_LIST : VK_PRIMITIVE_TOPOLOGY_TRIANGLE_LIST;
  VkPipelineTessellationStateCreateInfo tess{VK_STRUCTURE_TYPE_PIPELINE_TESSELLATION_STATE_CREATE_INFO};
  tess.patchControlPoints = 3;
  const VkViewport viewport{0, 0, static_cast<float>(state.width), static_cast<float>(state.height), 0, 1};
  const VkRect2D scissor{{0, 0}, {static_cast<std::uint32_t>(state.width), static_cast<std::uint32_t>(state.height)}};
  VkPipelineViewportStateCreateInfo view{VK_STRUCTURE_TYPE_PIPELINE_VIEWPORT_STATE_CREATE_INFO};
  view.viewportCount = 1;
  view.pViewports = &viewport;
  view.scissorCount = 1;
  view.pScissors = &scissor;
  VkPipelineRasterizationStateCreateInfo raster{VK_STRUCTURE_TYPE_PIPELINE_RASTERIZATION_STATE_CREATE_INFO};
  raster.polygonMode = VK_POLYGON_MODE_FILL;
  raster.cullMode = VK_CULL_MODE_NONE;
  raster.frontFace = VK_FRONT_FACE_COUNTER_CLOCKWISE;
  raster.lineWidth = 1;
  VkPipelineMultisampleStateCreateInfo multisample{VK_STRUCTURE_TYPE_PIPELINE_MULTISAMPLE_STATE_CREATE_INFO};
  multisample.rasterizationSamples = VK_SAMPLE_COUNT_1_BIT;
  VkPipelineDepthStencilStateCreateInfo depth{VK_STRUCTURE_TYPE_PIPELINE_DEPTH_STENCIL_STATE_CREATE_INFO};
  depth.depthTestEnable = VK_TRUE;
  depth.depthWriteEnable = state.first ? VK_TRUE : VK_FALSE;
  depth.depthCompareOp = state.first ? VK_COMPARE_OP_LESS : VK_COMPARE_OP_LESS_OR_EQUAL;
  const VkPipelineColorBlendAttachmentState blend = blendOf(state.blend);
  VkPipelineColorBlendStateCreateInfo blending{VK_STRUCTURE_TYPE_PIPELINE_COLOR_BLEND_STATE_CREATE_INFO};
  blending.attachmentCount = 1;
  blending.pAttachments = &blend;

  VkGraphicsPipelineCreateInfo info{VK_STRUCTURE_TYPE_GRAPHICS_PIPELINE_CREATE_INFO};
  info.flags = VK_PIPELINE_CREATE_CAPTURE_STATISTICS_BIT_KHR;
  info.stageCount = static_cast<std::uint32_t>(stage_infos.size());
  info.pStages = stage_infos.data();
  info.pVertexInputState = &vertex;
  info.pInputAssemblyState = &assembly;
  info.pTessellationState = state.patches ? &tess : nullptr;
  info.pViewportState = &view;
  info.pRasterizationState = &raster;
  info.pMultisampleState = &multisample;
  info.pDepthStencilState = &depth;
  info.pColorBlendState = &blending;
  info.layout = layout.get();
  info.renderPass = pass.get();
  VkPipeline raw = VK_NULL_HANDLE;
  check(vkCreateGraphicsPipelines(d, VK_NULL_HANDLE, 1, &info, nullptr, &raw), "vkCreateGraphicsPipelines");
  const Pipeline pipeline(d, raw);
  return executablesOf(device, pipeline.get());
}

}  // namespace texbench
