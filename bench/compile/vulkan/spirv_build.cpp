#include "compile/vulkan/spirv_build.hpp"

#include <memory>

#include <glslang/Public/ResourceLimits.h>
#include <glslang/Public/ShaderLang.h>
#include <glslang/SPIRV/GlslangToSpv.h>

#include "compile/stage_of_gl.hpp"
#include "compile/vulkan/spirv_bindings.hpp"
#include "core/errors.hpp"

namespace texbench {
namespace {

EShLanguage languageOf(ShaderStage s) {
  switch (s) {
    case ShaderStage::tess_control:
      return EShLangTessControl;
    case ShaderStage::tess_evaluation:
      return EShLangTessEvaluation;
    case ShaderStage::geometry:
      return EShLangGeometry;
    case ShaderStage::fragment:
      return EShLangFragment;
    default:
      return EShLangVertex;
  }
}

// glslang's log holds every message; a row keeps the first error (the rule for failed rows).
std::string firstError(const char* log) {
  std::string text = log ? log : "";
  const std::size_t at = text.find("ERROR:");
  if (at != std::string::npos) text.erase(0, at);
  text = text.substr(0, text.find('\n'));
  return text.empty() ? "glslang gave no reason" : text;
}

std::string filesOf(const ShaderSource& s) {
  std::string out;
  for (const std::string& f : s.files) out.append(out.empty() ? "" : ", ").append(f);
  return out;
}

// The messages glslangValidator uses for -V -R: SPIR-V for Vulkan, with the relaxed rules.
constexpr auto kMessages = static_cast<EShMessages>(EShMsgSpvRules | EShMsgVulkanRules);

}  // namespace

GlslangProcess::GlslangProcess() { glslang::InitializeProcess(); }
GlslangProcess::~GlslangProcess() { glslang::FinalizeProcess(); }

std::vector<SpirvStage> glslToSpirv(const GlslangProcess& /*glslang*/, const std::vector<ShaderSource>& stages) {
  // The shaders must outlive the program that links them (glslang's rule).
  std::vector<std::unique_ptr<glslang::TShader>> shaders;
  glslang::TProgram program;
  for (const ShaderSource& source : stages) {
    const EShLanguage lang = languageOf(stageOfGl(source.stage));
    auto shader = std::make_unique<glslang::TShader>(lang);
    const char* text = source.text.c_str();
    shader->setStrings(&text, 1);
    shader->setEnvInput(glslang::EShSourceGlsl, lang, glslang::EShClientVulkan, 100);
    shader->setEnvClient(glslang::EShClientVulkan, glslang::EShTargetVulkan_1_1);
    shader->setEnvTarget(glslang::EShTargetSpv, glslang::EShTargetSpv_1_3);
    shader->setEnvInputVulkanRulesRelaxed();
    shader->setAutoMapBindings(true);
    shader->setAutoMapLocations(true);
    // GL's default uniforms, gathered into one block: set 0, binding 0, as -R does.
    shader->setGlobalUniformSet(0);
    shader->setGlobalUniformBinding(0);
    if (!shader->parse(GetDefaultResources(), 100, false, kMessages))
      throw ShaderError("SPIR-V translation: " + firstError(shader->getInfoLog()) + " (" + filesOf(source) + ")");
    program.addShader(shader.get());
    shaders.push_back(std::move(shader));
  }
  if (!program.link(kMessages)) throw ShaderError("SPIR-V translation: " + firstError(program.getInfoLog()));
  if (!program.mapIO()) throw ShaderError("SPIR-V translation: " + firstError(program.getInfoLog()));
  std::vector<SpirvStage> out;
  for (const ShaderSource& source : stages) {
    const ShaderStage stage = stageOfGl(source.stage);
    SpirvStage s{stage, {}};
    spv::SpvBuildLogger logger;
    glslang::SpvOptions options;
    options.validate = false;
    glslang::GlslangToSpv(*program.getIntermediate(languageOf(stage)), s.words, &logger, &options);
    if (s.words.empty()) throw ShaderError("SPIR-V translation gave no code for " + filesOf(source) + ": " + logger.getAllMessages());
    out.push_back(std::move(s));
  }
  // glslang numbered each stage's resources on its own: one number per name across the stages.
  unifyBindings(out);
  return out;
}

}  // namespace texbench
