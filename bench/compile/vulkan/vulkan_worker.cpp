#include "compile/vulkan/vulkan_worker.hpp"

#include "compile/vulkan/spirv_build.hpp"
#include "compile/vulkan/spirv_reflect.hpp"
#include "compile/vulkan/vk_pipeline.hpp"
#include "compile/vulkan/vulkan_rows.hpp"
#include "core/errors.hpp"
#include "render/technique_program.hpp"

namespace texbench {
namespace {

// One config's passes, each through glslang, reflection and the driver, in drawing order.
std::vector<CompileRow> compileOne(const VulkanTarget& target, const GlslangProcess& glslang, const TechniqueInfo& t,
                                   const TechniqueConfig& c, const CompiledConfig& described, const CompileSettings& s) {
  const std::vector<PassPlan> plans = planPasses(t, c);
  const std::vector<std::vector<ShaderSource>> sources = assembleTechnique(t, c);
  std::vector<CompileRow> rows;
  const std::string name(target.target->name);
  for (std::size_t pass = 0; pass < sources.size(); ++pass) {
    const PassPlan& plan = plans.at(pass);
    const std::vector<SpirvStage> spirv = glslToSpirv(glslang, sources[pass]);
    const PipelineInterface interface = reflectProgram(spirv);
    const PassState state{plan.blend, pass == 0, plan.patches, s.width, s.height};
    const std::vector<Executable> executables = compilePass(*target.device, spirv, interface, state);
    for (CompileRow& r : vulkanPassRows(described, name, target.vendor, static_cast<int>(pass), executables, target.dialect))
      rows.push_back(std::move(r));
  }
  return rows;
}

}  // namespace

std::vector<CompileRow> compileConfigsVulkan(const VulkanTarget& target, const TechniqueCatalog& catalog,
                                             const std::vector<ConfigSpec>& configs, const CompileSettings& settings,
                                             const volatile std::sig_atomic_t* stop) {
  const GlslangProcess glslang;
  const std::string name(target.target->name);
  std::vector<CompileRow> rows;
  for (const ConfigSpec& spec : configs) {
    if (stop && *stop) break;
    CompiledConfig described{spec.name, spec.technique, "", 0, 0, {}};
    try {
      const TechniqueInfo& t = catalog.find(spec.technique);
      const TechniqueConfig c = resolveTechnique(t, spec.request);
      described = describeConfig(spec, t, c);
      if (t.needs_tessellation && !target.device->info().tessellation)
        throw EnvironmentError(spec.technique + " needs tessellation shaders, which " + target.device->info().name + " lacks");
      if (described.pass_stages.empty()) throw EnvironmentError(spec.technique + " draws nothing: it has no program to compile");
      for (CompileRow& r : compileOne(target, glslang, t, c, described, settings)) rows.push_back(std::move(r));
    } catch (const EnvironmentError& e) {
      rows.push_back(configFailureRow(described, name, CompileStatus::skipped, oneLine(e.what()), target.vendor));
    } catch (const std::exception& e) {
      rows.push_back(configFailureRow(described, name, CompileStatus::failed, firstLineOf(e.what()), target.vendor));
    }
  }
  return rows;
}

}  // namespace texbench
