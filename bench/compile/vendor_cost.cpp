#include "compile/vendor_cost.hpp"

namespace texbench {

CostFigure costFigure(std::string_view vendor) {
  if (vendor == "intel") return {Stat::cycles, "cycles"};
  if (vendor == "amd") return {Stat::throughput, "throughput"};
  return {Stat::instructions, "instructions"};
}

bool hasCost(const ShaderStats& stats, std::string_view vendor) { return stats.has(costFigure(vendor).stat); }

}  // namespace texbench
