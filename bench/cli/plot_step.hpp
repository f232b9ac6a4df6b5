#pragma once
// `texbench run --plots`: scripts/plot on the finished run directory, when Debian's python3 has
// matplotlib (and a note saying why not when it has not).
#include <string>

namespace texbench {

struct PlotOutcome {
  bool drawn = false;
  bool failed = false;  // the plotter ran and failed (not: matplotlib absent)
  std::string message;  // one line for stderr
};

PlotOutcome drawPlots(const std::string& run_dir);

}  // namespace texbench
