#pragma once
// `texbench run --plots`: scripts/plot on the finished run directory, when Debian's python3 has
// matplotlib (and a note saying why not when it has not).
#include <csignal>
#include <string>

namespace texbench {

struct PlotOutcome {
  bool drawn = false;
  bool failed = false;   // the plotter ran and failed (not: matplotlib absent)
  bool stopped = false;  // a signal to texbench stopped the plotter part-way
  std::string message;   // one line for stderr
};

// `stop`: the command's StopOnSignal flag, passed on to the plotter (a child that could draw for
// minutes), so that a signal ends it in the command's deadline rather than leaving it behind.
PlotOutcome drawPlots(const std::string& run_dir, const volatile std::sig_atomic_t* stop = nullptr);

}  // namespace texbench
