// The Vulkan back end's pure half on real glslang output: GL-style GLSL (loose uniforms, samplers
// without bindings) to SPIR-V under the relaxed rules, one binding per name across the stages (a
// fragment stage of samplers alone would otherwise take the default block's binding 0), what
// reflection then reads, and glslang's first error line for a stage it refuses.
#include <gtest/gtest.h>

#include "compile/vulkan/spirv_bindings.hpp"
#include "compile/vulkan/spirv_build.hpp"
#include "compile/vulkan/spirv_reflect.hpp"
#include "core/errors.hpp"

namespace texbench {
namespace {

constexpr const char* kVert = R"(#version 330 core
layout(location = 0) in vec3 a_position;
layout(location = 3) in vec2 a_uv;
uniform mat4 u_view_proj;
uniform sampler2D u_height;
out vec2 v_uv;
void main() {
  v_uv = a_uv;
  gl_Position = u_view_proj * vec4(a_position + vec3(0, 0, texture(u_height, a_uv).r), 1.0);
}
)";
// Samplers alone: glslang alone would number u_albedo 0 here.
constexpr const char* kFrag = R"(#version 330 core
in vec2 v_uv;
uniform sampler2D u_albedo;
uniform sampler2D u_height;
out vec4 color;
void main() { color = texture(u_albedo, v_uv) * texture(u_height, v_uv).r; }
)";

std::vector<ShaderSource> program(const char* frag = kFrag) {
  return {{GL_VERTEX_SHADER, kVert, {"t.vert"}}, {GL_FRAGMENT_SHADER, frag, {"t.frag"}}};
}

TEST(Spirv, OneBindingPerNameAcrossStages) {
  const GlslangProcess glslang;
  const std::vector<SpirvStage> spirv = glslToSpirv(glslang, program());
  ASSERT_EQ(spirv.size(), 2u);
  EXPECT_EQ(spirv[1].stage, ShaderStage::fragment);
  const PipelineInterface p = reflectProgram(spirv);
  ASSERT_EQ(p.bindings.size(), 3u);
  EXPECT_EQ(p.bindings[0].name, "gl_DefaultUniformBlock");
  EXPECT_EQ(p.bindings[0].binding, 0u);
  EXPECT_EQ(p.bindings[0].kind, DescriptorKind::uniform_buffer);
  // u_height is named by the vertex stage first: 1 in both stages; u_albedo 2.
  EXPECT_EQ(p.bindings[1].name, "u_height");
  EXPECT_EQ(p.bindings[1].stages.size(), 2u);
  EXPECT_EQ(p.bindings[2].name, "u_albedo");
  EXPECT_EQ(p.bindings[2].binding, 2u);
  EXPECT_EQ(p.bindings[2].kind, DescriptorKind::combined_image_sampler);
  ASSERT_EQ(p.vertex_inputs.size(), 2u);
  EXPECT_EQ(p.vertex_inputs[1].location, 3u);
  EXPECT_EQ(p.vertex_inputs[1].components, 2u);
}

TEST(Spirv, GlslangsFirstErrorLineNamesTheStage) {
  const GlslangProcess glslang;
  try {
    glslToSpirv(glslang, program("#version 330 core\nout vec4 c;\nvoid main() { c = undefined_thing; }\n"));
    ADD_FAILURE() << "translated a broken stage";
  } catch (const ShaderError& e) {
    const std::string what = e.what();
    EXPECT_EQ(what.find('\n'), std::string::npos) << what;
    EXPECT_NE(what.find("ERROR:"), std::string::npos) << what;
    EXPECT_NE(what.find("undefined_thing"), std::string::npos) << what;
    EXPECT_NE(what.find("(t.frag)"), std::string::npos) << what;
  }
}

TEST(Spirv, DamagedWordsAreRefusedNotWalkedPast) {
  std::vector<SpirvStage> stages{{ShaderStage::fragment, {0x07230203u, 0x10300u, 0, 10, 0, (9u << 16) | 71u, 1}}};
  EXPECT_THROW(unifyBindings(stages), ShaderError);  // a 9-word instruction in 2 words
  std::vector<SpirvStage> header{{ShaderStage::fragment, {0x07230203u}}};
  EXPECT_THROW(unifyBindings(header), ShaderError);
  std::vector<SpirvStage> zero{{ShaderStage::fragment, {0x07230203u, 0x10300u, 0, 10, 0, 0}}};
  EXPECT_THROW(unifyBindings(zero), ShaderError);
}

}  // namespace
}  // namespace texbench
