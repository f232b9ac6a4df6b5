#include "compile/vulkan/spirv_reflect.hpp"

#include <algorithm>
#include <array>
#include <memory>

#include <spirv_cross/spirv_cross_c.h>

#include "core/errors.hpp"

namespace texbench {
namespace {

struct ContextDeleter {
  void operator()(spvc_context_s* c) const { spvc_context_destroy(c); }
};
using ContextPtr = std::unique_ptr<spvc_context_s, ContextDeleter>;

constexpr std::array<std::pair<spvc_resource_type, DescriptorKind>, 6> kDescriptorTypes{{
    {SPVC_RESOURCE_TYPE_UNIFORM_BUFFER, DescriptorKind::uniform_buffer},
    {SPVC_RESOURCE_TYPE_STORAGE_BUFFER, DescriptorKind::storage_buffer},
    {SPVC_RESOURCE_TYPE_SAMPLED_IMAGE, DescriptorKind::combined_image_sampler},
    {SPVC_RESOURCE_TYPE_SEPARATE_IMAGE, DescriptorKind::sampled_image},
    {SPVC_RESOURCE_TYPE_SEPARATE_SAMPLERS, DescriptorKind::sampler},
    {SPVC_RESOURCE_TYPE_STORAGE_IMAGE, DescriptorKind::storage_image},
}};

// SPIRV-Cross's handles, checked as they come: its errors say what is wrong with the SPIR-V.
struct Reader {
  spvc_context context;
  void check(spvc_result r, const char* what) const {
    if (r != SPVC_SUCCESS)
      throw ShaderError(std::string("SPIR-V reflection (") + what + "): " + spvc_context_get_last_error_string(context));
  }
  std::pair<const spvc_reflected_resource*, std::size_t> list(spvc_resources res, spvc_resource_type type) const {
    const spvc_reflected_resource* items = nullptr;
    std::size_t count = 0;
    check(spvc_resources_get_resource_list_for_type(res, type, &items, &count), "resources");
    return {items, count};
  }
};

void addBinding(PipelineInterface& out, const DescriptorBinding& b) {
  for (DescriptorBinding& have : out.bindings) {
    if (have.set != b.set || have.binding != b.binding) continue;
    if (have.kind != b.kind)
      throw ShaderError("SPIR-V reflection: set " + std::to_string(b.set) + " binding " + std::to_string(b.binding) +
                        " is '" + have.name + "' in one stage and '" + b.name + "' of another kind in " +
                        std::string(stageName(b.stages.front())));
    have.count = std::max(have.count, b.count);
    have.stages.push_back(b.stages.front());
    return;
  }
  out.bindings.push_back(b);
}

void reflectStage(const SpirvStage& stage, PipelineInterface& out) {
  spvc_context raw = nullptr;
  if (spvc_context_create(&raw) != SPVC_SUCCESS) throw ShaderError("SPIR-V reflection: SPIRV-Cross could not start");
  const ContextPtr context(raw);
  const Reader r{raw};
  spvc_parsed_ir ir = nullptr;
  r.check(spvc_context_parse_spirv(raw, stage.words.data(), stage.words.size(), &ir), "parse");
  spvc_compiler compiler = nullptr;
  r.check(spvc_context_create_compiler(raw, SPVC_BACKEND_NONE, ir, SPVC_CAPTURE_MODE_TAKE_OWNERSHIP, &compiler), "compiler");
  spvc_resources res = nullptr;
  r.check(spvc_compiler_create_shader_resources(compiler, &res), "resources");
  for (const auto& [type, kind] : kDescriptorTypes) {
    const auto [items, count] = r.list(res, type);
    for (std::size_t i = 0; i < count; ++i) {
      DescriptorBinding b;
      b.set = spvc_compiler_get_decoration(compiler, items[i].id, SpvDecorationDescriptorSet);
      b.binding = spvc_compiler_get_decoration(compiler, items[i].id, SpvDecorationBinding);
      b.kind = kind;
      const spvc_type t = spvc_compiler_get_type_handle(compiler, items[i].type_id);
      b.count = spvc_type_get_num_array_dimensions(t) > 0 ? std::max(1u, spvc_type_get_array_dimension(t, 0)) : 1;
      b.stages = {stage.stage};
      b.name = items[i].name ? items[i].name : "";
      addBinding(out, b);
    }
  }
  const auto [pushes, push_count] = r.list(res, SPVC_RESOURCE_TYPE_PUSH_CONSTANT);
  for (std::size_t i = 0; i < push_count; ++i) {
    std::size_t size = 0;
    r.check(spvc_compiler_get_declared_struct_size(compiler, spvc_compiler_get_type_handle(compiler, pushes[i].base_type_id), &size),
            "push constants");
    out.push_constant_bytes = std::max(out.push_constant_bytes, static_cast<std::uint32_t>(size));
  }
  if (stage.stage != ShaderStage::vertex) return;
  const auto [inputs, input_count] = r.list(res, SPVC_RESOURCE_TYPE_STAGE_INPUT);
  for (std::size_t i = 0; i < input_count; ++i) {
    const spvc_type t = spvc_compiler_get_type_handle(compiler, inputs[i].type_id);
    if (spvc_type_get_basetype(t) != SPVC_BASETYPE_FP32 || spvc_type_get_columns(t) != 1)
      throw ShaderError(std::string("SPIR-V reflection: vertex input '") + (inputs[i].name ? inputs[i].name : "") +
                        "' is not a float vector, which texbench's meshes do not feed");
    out.vertex_inputs.push_back({spvc_compiler_get_decoration(compiler, inputs[i].id, SpvDecorationLocation),
                                 spvc_type_get_vector_size(t)});
  }
}

}  // namespace

PipelineInterface reflectProgram(const std::vector<SpirvStage>& stages) {
  PipelineInterface out;
  for (const SpirvStage& s : stages) reflectStage(s, out);
  std::sort(out.vertex_inputs.begin(), out.vertex_inputs.end(),
            [](const VertexInput& a, const VertexInput& b) { return a.location < b.location; });
  std::sort(out.bindings.begin(), out.bindings.end(), [](const DescriptorBinding& a, const DescriptorBinding& b) {
    return std::pair(a.set, a.binding) < std::pair(b.set, b.binding);
  });
  return out;
}

}  // namespace texbench
