#pragma once
// The multi-process runner behind `texbench run --isolate` and `--repetitions R`: every
// measurement unit (a paired group, or a lone config) is measured by a fresh `texbench run`
// child, once per repetition, round-robin (unit 1 repetitions 1..R, then unit 2, ...), so that
// launch-to-launch variation is sampled close in time and a crash or hang costs one unit.
// Children write ordinary run directories into a scratch folder; this side reads them back
// (report/run_reader), combines the repetitions (suite/summary) and hands finished results on.
#include <string>
#include <vector>

#include "suite/runner.hpp"

namespace texbench {

struct LaunchPlan {
  // `texbench run` arguments every child shares: the suite and its selection, size, times, seed,
  // context, timing source. Each child adds --worker-configs, --worker-repetition and --out.
  std::vector<std::string> child_args;
  int repetitions = 1;
  double config_timeout_s = 120;  // per config of a unit, for each launch
  std::uint64_t seed = 1;
  std::string work_dir;   // scratch for the children's run directories (removed after)
  std::string log_dir;    // where the output of a launch that failed is kept
  std::string image_dir;  // with save_images: repetition 1's final frames end up here
  bool save_images = false;
};

// Runs `configs` (the run's selection) as the plan says; results reach hooks.group_done a unit
// at a time, as the in-process runner's do. Returns the children's summed RunTotals, with the
// number of launches and their start-up cost (process start, context creation) in `launch_s`.
RunTotals runLaunched(const std::vector<ConfigSpec>& configs, const LaunchPlan& plan, const RunHooks& hooks);

}  // namespace texbench
