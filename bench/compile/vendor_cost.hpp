#pragma once
// The one figure each vendor's compiler gives that ranks programs by cost, which the gate judges,
// the step fit extrapolates and the estimate per pixel evaluates: Intel's static cycle estimate
// (Mesa's brw model), AMD's inverse throughput (ACO's model: cycles a wave takes when many run),
// Arm's bound-pipe cycles (Mesa's Bifrost and Valhall model, the Mali Offline Compiler's figure),
// Broadcom's instructions plus stalls (V3D issues one a cycle), and for NVIDIA, Qualcomm and
// Vivante, whose compilers here estimate nothing, the instruction count. Each is a
// model of one compiler, never comparable across vendors; docs/compile.md says what each is not.
#include <string>
#include <string_view>

#include "compile/compiler_notes.hpp"

namespace texbench {

struct CostFigure {
  Stat stat = Stat::cycles;
  std::string_view unit;  // "cycles", "throughput", "instructions": as compile.csv's columns
};

// The vendor's figure; instructions for a vendor texbench does not know (a GPU's own driver).
CostFigure costFigure(std::string_view vendor);
// Whether `stats` holds the vendor's figure (a schema-1 row without it holds cycles: Intel's).
bool hasCost(const ShaderStats& stats, std::string_view vendor);

}  // namespace texbench
