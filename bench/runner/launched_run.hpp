#pragma once
// The multi-process runner behind `texbench run --isolate`, `--repetitions R` and `texbench ab`:
// every measurement unit (a paired group, or a lone config) is measured by a fresh
// `texbench run` child, once per repetition and side, round-robin (unit 1 repetitions 1..R, then
// unit 2, ...), so that launch-to-launch variation is sampled close in time and a crash or hang
// costs one unit. With two sides (ab: a base and a current executable), each repetition starts
// both at once and they take turns (core/turns.hpp: a block of frames each, ABBA, the side first
// alternating by repetition and unit), so that both see the machine as it is within a turn and a
// position favours neither; batched, one pair of launches a repetition measures every unit that
// still needs pairs (repetition 1 of every unit, then 2, ...). Children write ordinary run directories into a scratch folder; this side reads
// them back (report/run_reader), combines the repetitions (suite/summary) and hands finished
// results on.
#include <functional>
#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "gate/rule.hpp"
#include "runner/runner.hpp"

namespace texbench {

struct LaunchSide {
  std::string name;        // "" for a plain run; "base" / "current" for ab (progress, log names)
  std::string executable;  // the texbench to start
  // Its `texbench run` arguments: the suite and its selection, size, times, seed, context, timing
  // source. Each child adds --worker-configs, --worker-repetition and --out.
  std::vector<std::string> child_args;
  std::string log_dir;    // where the output of a launch that failed is kept
  std::string image_dir;  // with save_images: repetition 1's final frames end up here
  // Its launches keep their cone maps in one folder of the work directory (the first derives
  // them, the rest read them: --worker-input-cache); false for an executable that predates it.
  bool shares_inputs = true;
};

struct LaunchPlan {
  std::vector<LaunchSide> sides;
  int repetitions = 1;  // launches per unit and side; with two sides and a pair target, the least
  // With two sides: pairs are added to a unit, up to max_repetitions, until every config's paired
  // interval (gate/rule's pairedInterval at `level`, log scale) is no wider than
  // pair_half_width. 0: exactly `repetitions`. Stopping on the interval's width, which does not
  // depend on the ratio itself, keeps the interval's coverage.
  int max_repetitions = 0;
  double pair_half_width = 0;
  double level = 0.95;
  // With two sides and no pair_half_width: pairs spent where the verdict is open
  // (gate/sequential.hpp). A unit is judged at `looks` (pair counts, ascending; the first is
  // `repetitions`) and stops at the first where every config stands within 1 +- threshold or
  // wholly past it; the pairs to the next look are begun only where their estimate fits what
  // is left of budget_s (the seconds since runLaunched began; 0: no budget) and finished once
  // begun, so every unit ends on a look. Empty: the width rule above.
  std::vector<int> looks;
  double threshold = 0.02;
  double past_p = 0.05;  // the p-value a config past the threshold needs to stop (alpha / configs)
  double budget_s = 0;
  // How the pairs are judged (design.looks = looks.size() where looks are given).
  PairDesign design;
  // --duet: the two sides' launches draw at the same time (core/turns.hpp's together), side s of
  // repetition r pinned to duet_cpus[(s + r) % 2] (--cpus; llvmpipe in the calling thread, as the
  // sides' own arguments say), so that each CPU's own speed falls on both sides in turn, pair by
  // pair (rule.hpp's PairDesign::cpu_swapped takes it out). Empty: the sides take turns.
  std::vector<int> duet_cpus;
  double config_timeout_s = 120;  // per config of a unit, for each launch
  std::uint64_t seed = 1;
  std::string work_dir;  // scratch for the children's run directories (removed after)
  bool save_images = false;
  // With two sides: one pair of launches per repetition measures every unit still short of
  // pairs (the sides held together unit by unit, core/turns.hpp), so start-up, context and
  // inputs are paid once a repetition and not once a unit. Every unit still gets a fresh pair of
  // launches per repetition, the launch effect sampled as before. A launch that fails costs the
  // unit it was measuring; the units after it are measured again in a launch of their own.
  bool batched = false;
  // One side: every launch measures the whole selection (run --repetitions with the run-wide
  // interleave, so that each launch's configs share its rounds); false: a launch a unit.
  bool whole_selection = false;
};

struct SideOutcome {
  // Why the pairs ended where they did (the verdict rule): "settled", "budget" or "most pairs",
  // each with how many units, e.g. {"settled": 14, "budget": 2}; empty under the other rules.
  std::map<std::string, int> stops;
  RunTotals totals;  // the side's children summed, with launches and their start-up cost (launch_s)
  nlohmann::ordered_json child_meta;  // the first child's meta.json that could be read (or null)
};

using GroupSink = std::function<void(const std::vector<ConfigResult>&)>;

// Runs `configs` (the run's selection) as the plan says; each side's results reach its sink a
// unit at a time, as the in-process runner's reach hooks.group_done (which is not used here).
std::vector<SideOutcome> runLaunched(const std::vector<ConfigSpec>& configs, const LaunchPlan& plan,
                                     const RunHooks& hooks, const std::vector<GroupSink>& sinks);

}  // namespace texbench
