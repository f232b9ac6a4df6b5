#pragma once
// What a pipeline must declare for a program's SPIR-V, read from the SPIR-V itself (SPIRV-Cross's
// C API): the vertex stage's inputs (location and components), and every descriptor binding of
// every stage, merged over the stages that use it. Nothing is assumed from texbench's GLSL: a
// technique folder's own uniforms and samplers are found the same way.
#include <cstdint>
#include <string>
#include <vector>

#include "compile/vulkan/spirv_build.hpp"

namespace texbench {

struct VertexInput {
  std::uint32_t location = 0;
  std::uint32_t components = 4;  // of 32-bit floats
};

enum class DescriptorKind { uniform_buffer, storage_buffer, combined_image_sampler, sampled_image, sampler, storage_image };

struct DescriptorBinding {
  std::uint32_t set = 0, binding = 0;
  DescriptorKind kind = DescriptorKind::uniform_buffer;
  std::uint32_t count = 1;
  std::vector<ShaderStage> stages;  // the stages that use it
  std::string name;                 // the first stage's name for it, for messages
};

struct PipelineInterface {
  std::vector<VertexInput> vertex_inputs;  // by location
  std::vector<DescriptorBinding> bindings;  // by set, then binding
  std::uint32_t push_constant_bytes = 0;
};

// Throws ShaderError when two stages give one binding different kinds, or the SPIR-V cannot be
// read (SPIRV-Cross's own words).
PipelineInterface reflectProgram(const std::vector<SpirvStage>& stages);

}  // namespace texbench
