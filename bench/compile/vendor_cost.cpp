#include "compile/vendor_cost.hpp"

namespace texbench {

CostFigure costFigure(std::string_view vendor) {
  if (vendor == "intel") return {Stat::cycles, "cycles"};
  if (vendor == "amd") return {Stat::throughput, "throughput"};
  // Mesa's estimate of the bound pipe's cycles a thread, the Mali Offline Compiler's figure.
  if (vendor == "arm") return {Stat::cycles, "cycles"};
  // V3D's instructions plus those that stall on the SFU or TMU: one QPU instruction a cycle.
  if (vendor == "broadcom") return {Stat::cycles, "cycles"};
  // Adreno (ir3 and turnip) estimates no cycles: its instructions, nops included (each an issue
  // slot), as nouveau's and Vivante's.
  return {Stat::instructions, "instructions"};
}

bool hasCost(const ShaderStats& stats, std::string_view vendor) { return stats.has(costFigure(vendor).stat); }

}  // namespace texbench
