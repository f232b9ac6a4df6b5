#pragma once
// The compile gate: two compile runs compared program by program (config, target, pass, stage,
// SIMD width), with no noise to allow for: the compiler's figures are exact, so any change is real,
// and the question is only whether it matters. Totals and helped/hurt counts are stated the way
// Mesa's shader-db report states them (over programs both runs compiled). A config is hurt on a
// target when one of its programs' cost figure (vendor_cost.hpp: Intel's cycle estimate, AMD's
// inverse throughput, NVIDIA's instructions) rises past the threshold, a program starts to spill
// or spills more, loses occupancy (AMD's waves per SIMD), a SIMD width it had is dropped, its
// programs no longer build, or it is missing from the current run altogether. Pure.
#include <string>
#include <vector>

#include "compile/compile_result.hpp"

namespace texbench {

struct CompileGateOptions {
  double threshold = 0.01;  // a cost figure rising by more than this fraction hurts
};

struct ProgramDelta {
  std::string name, target, stage, simd;
  int pass = 0;
  CompileRow base, current;
  bool in_base = false, in_current = false;
};

// One config on one target.
struct CompileVerdict {
  std::string name, target;
  std::string verdict;               // "hurt", "helped", "unchanged", "new", "gone"
  std::vector<std::string> reasons;  // for hurt and helped: what changed, with the numbers
  double cycles_ratio = 1;           // the primary fragment program's current/base cost figure (1 without one)
};

// shader-db's lines for one statistic: totals over the programs both runs compiled, over the
// programs whose value changed, and how many changed each way.
struct StatTotals {
  std::string stat;
  double shared_base = 0, shared_current = 0;  // figures may be fractions (Arm's cycles)
  double affected_base = 0, affected_current = 0;
  int helped = 0, hurt = 0;
};

struct CompileComparison {
  std::vector<ProgramDelta> programs;
  std::vector<CompileVerdict> configs;
  std::vector<StatTotals> totals;    // instructions, cycles, loops, spills, fills, sends, and the others reported
  std::vector<std::string> notes;    // configs or targets only one run has
  int hurt = 0, helped = 0, unchanged = 0;
  bool failed() const { return hurt > 0; }
};

CompileComparison compareCompileRuns(const std::vector<CompileRow>& base, const std::vector<CompileRow>& current,
                                     const CompileGateOptions& options);

}  // namespace texbench
