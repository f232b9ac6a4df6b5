#pragma once
// One graphics pipeline for one pass, built with the state texbench's GL draw uses (drawFrame in
// render/technique_program.cpp): the mesh's interleaved vertex format, triangles or 3-vertex
// patches, no culling, depth test LESS writing on the first pass and LEQUAL read-only after it,
// the pass's blend, an RGBA8 colour target with depth. Created with
// VK_PIPELINE_CREATE_CAPTURE_STATISTICS_BIT_KHR, then every executable the driver made of it and
// every statistic it gives, as the driver names them.
#include <cstdint>
#include <string>
#include <vector>

#include "compile/vulkan/spirv_reflect.hpp"
#include "compile/vulkan/vk_device.hpp"
#include "techniques/technique.hpp"

namespace texbench {

struct PassState {
  Blend blend = Blend::none;
  bool first = true;     // the first pass writes depth; later ones test against it
  bool patches = false;  // tessellation: VK_PRIMITIVE_TOPOLOGY_PATCH_LIST, 3 control points
  int width = 512, height = 512;
};

struct ExecutableStat {
  std::string name;   // "VGPRs", "Instruction Count", ...
  double value = 0;   // booleans as 0 or 1
  std::string text;   // the value as the driver gave it (an integer stays an integer)
};

struct Executable {
  std::string name, description;  // "Fragment Shader" / "SIMD8 fragment shader" ...
  std::vector<ShaderStage> stages;  // the API stages it runs (merged stages list several)
  std::uint32_t subgroup_size = 0;  // the dispatch width: a wave of 64 or 32, SIMD8/16/32
  std::vector<ExecutableStat> stats;
};

// Throws ShaderError with the driver's result when the pipeline cannot be created.
std::vector<Executable> compilePass(const VulkanDevice& device, const std::vector<SpirvStage>& stages,
                                    const PipelineInterface& interface, const PassState& state);

}  // namespace texbench
