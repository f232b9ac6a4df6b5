#pragma once
// Inside one target's process (compile/targets.hpp: the drm-shim preloaded, the driver a real
// Intel compiler on a device that executes nothing): every config's programs built and one frame
// drawn, pass by pass, so that the variant the driver really uses is compiled, and what the
// compiler said of each program turned into compile.csv's rows.
#include <csignal>
#include <functional>
#include <string>
#include <vector>

#include "compile/compile_result.hpp"
#include "gl/capabilities.hpp"
#include "gl/context.hpp"
#include "suite/config_spec.hpp"
#include "techniques/registry.hpp"

namespace texbench {

struct CompileSettings {
  int width = 512;
  int height = 512;
  std::string input_cache_dir;  // cone maps shared by the targets' processes (RunSettings::input_cache_dir)
};

using CompileProgress = std::function<void(std::size_t done, std::size_t total, const std::string& current)>;

// CompiledConfig of one config: its identity and the stages of each pass, as assembled.
CompiledConfig describeConfig(const ConfigSpec& spec, const TechniqueInfo& t, const TechniqueConfig& c);

// The rows of every config, in the configs' order; a config that cannot be built for this
// target is a failed (or skipped) row with the reason, and the rest go on. `context` must have
// been made with KHR_debug (its debugLog): the compiler's reports arrive there.
std::vector<CompileRow> compileConfigs(Context& context, const GlCapabilities& caps, const TechniqueCatalog& catalog,
                                       const std::vector<ConfigSpec>& configs, const std::string& target,
                                       const std::string& vendor, const CompileSettings& settings,
                                       const CompileProgress& progress = {},
                                       const volatile std::sig_atomic_t* stop = nullptr);

}  // namespace texbench
