#pragma once
// Inside one Vulkan target's process: every config's passes, as texbench assembles their GLSL,
// translated to SPIR-V, reflected, and built as one pipeline each with statistics captured; what
// the driver said of each executable turned into compile.csv's rows. A pass that glslang or the
// driver refuses is a failed row with the first line of why, and the next config goes on.
#include <csignal>
#include <string>
#include <vector>

#include "compile/compile_result.hpp"
#include "compile/compile_worker.hpp"
#include "compile/vulkan/vulkan_target.hpp"
#include "suite/config_spec.hpp"
#include "techniques/registry.hpp"

namespace texbench {

std::vector<CompileRow> compileConfigsVulkan(const VulkanTarget& target, const TechniqueCatalog& catalog,
                                             const std::vector<ConfigSpec>& configs, const CompileSettings& settings,
                                             const volatile std::sig_atomic_t* stop = nullptr);

}  // namespace texbench
