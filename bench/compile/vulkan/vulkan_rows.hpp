#pragma once
// What a Vulkan driver said of one pass's pipeline, as compile.csv's rows (pure: tested on the
// statistics RADV and ANV really gave). Each executable is a program: its stage is the last API
// stage it runs (RADV merges the vertex stage into the tessellation-control program on GFX9 and
// later), its width the subgroup size (a wave of 64 or 32 on AMD, SIMD8/16/32 on Intel). The
// driver's statistics are mapped onto the common columns by the names each driver uses, and kept
// verbatim in compiler_stats; a stage no executable stands for is an unreported row saying so.
#include <string>
#include <vector>

#include "compile/compile_result.hpp"
#include "compile/vulkan/vk_pipeline.hpp"

namespace texbench {

// The common figures of one executable, from the driver's own statistics. `vendor` picks the
// names ("amd": RADV/ACO's, "intel": ANV's, "qualcomm": turnip's, whose "Binning VS" executable
// is the stage binning); any other driver's are matched by what they say
// (an "instruction" count, "register"s, "spill"s, a "binary"/"code size"). Nothing when no
// statistic gives an instruction count.
std::optional<ShaderStats> executableStats(const Executable& e, const std::string& vendor);

// `dialect` names whose statistic names to read ("amd": RADV's, "intel": ANV's, anything else:
// by their words); "" reads the vendor's (a GPU's own driver is not RADV because its maker is AMD).
std::vector<CompileRow> vulkanPassRows(const CompiledConfig& config, const std::string& target, const std::string& vendor,
                                       int pass, const std::vector<Executable>& executables,
                                       const std::string& dialect = "");

}  // namespace texbench
