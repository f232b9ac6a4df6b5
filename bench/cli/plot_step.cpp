#include "cli/plot_step.hpp"

#include <filesystem>

#include "core/child_process.hpp"

#ifndef TEXBENCH_SOURCE_DIR
#define TEXBENCH_SOURCE_DIR "."
#endif

namespace texbench {
namespace {

// Debian's interpreter: the one python3-matplotlib installs into (the python3 on PATH may be
// another build without Debian's modules).
constexpr const char* kPython = "/usr/bin/python3";

}  // namespace

PlotOutcome drawPlots(const std::string& run_dir, const volatile std::sig_atomic_t* stop) {
  PlotOutcome o;
  const std::string script = std::string(TEXBENCH_SOURCE_DIR) + "/scripts/plot";
  std::error_code ec;
  if (!std::filesystem::exists(script, ec)) {
    o.message = "--plots: " + script + " is not there (texbench was built from elsewhere); plots not drawn";
    return o;
  }
  const std::string log = run_dir + "/plot.log";
  const auto stopped = [&] {
    o.stopped = true;
    o.message = "--plots: the plotter was stopped by a signal; plots/ is not whole (scripts/plot " + run_dir +
                " draws it again)";
    return o;
  };
  const ChildOutcome probe = runChild({kPython, "-c", "import matplotlib"}, log, 60, stop);
  if (probe.kind == ChildOutcome::Kind::stopped) return stopped();
  if (!probe.ok()) {
    o.message = std::string("--plots: ") + kPython +
                " has no matplotlib (scripts/setup installs python3-matplotlib); plots not drawn";
    std::filesystem::remove(log, ec);
    return o;
  }
  const ChildOutcome plot = runChild({kPython, script, run_dir}, log, 600, stop);
  if (plot.kind == ChildOutcome::Kind::stopped) return stopped();
  if (plot.ok()) {
    o.drawn = true;
    o.message = "plots: " + lastLine(log);
    std::filesystem::remove(log, ec);
  } else {
    o.failed = true;
    o.message = "--plots: scripts/plot " + plot.describe() + ": " + lastLine(log) + " (output in " + log + ")";
  }
  return o;
}

}  // namespace texbench
