#pragma once
// Two runs compared config by config: what `texbench compare` reports and exits on. Pure over
// the runs' data (report/run_reader); the image differences arrive already measured.
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "core/machine_load.hpp"
#include "gate/rule.hpp"
#include "report/run_reader.hpp"
#include "suite/summary.hpp"

namespace texbench {

struct ComparisonOptions {
  GateSettings gate;
  bool allow_mismatch = false;
  std::string normalize_to;            // a config name measured in both runs, or ""
  double image_tolerance_db = 40;      // a frame below this PSNR against the base drew something else
  double drift_cv = kDriftCv;          // the drift allowance's between-run CV (0: none; rule.hpp)
  // The timing verdicts that fail the gate besides regressed (compare --fail-on): slower, or
  // inconclusive too for a gate that wants every config proven. image-changed and failed always fail.
  std::vector<Verdict> fail_on;
};

// --fail-on's list ("slower", "regressed,slower,inconclusive"), parsed once: regressed always
// fails; a verdict other than regressed, slower or inconclusive is a UsageError naming those.
std::vector<Verdict> parseFailOn(const std::string& list);

struct ConfigComparison {
  std::string name;
  Verdict verdict = Verdict::inconclusive;
  double base_ms = 0, current_ms = 0;  // medians (0 where absent)
  std::optional<RatioEstimate> estimate;
  std::optional<double> image_psnr_db;  // when both runs saved the frame
  std::string note;                     // why a config is failed, missing, changed
  std::string why;                      // why the rule gave its verdict (verdictReason), when estimated
};

struct Comparison {
  std::vector<ConfigComparison> configs;  // sorted by ratio (configs without one last)
  std::map<Verdict, int> counts;
  double geomean_ratio = 1;  // over the configs with a ratio
  std::optional<SamplingUnit> unit;  // the configs' common unit (or mixed); none when nothing was estimated
  std::string normalized_to;
  std::optional<PairDesign> pair_design;  // the two sides of one texbench ab: how it measured the pairs
  double between_run_spread = 0;        // tau: added to every config's uncertainty (see rule.hpp)
  // Where the evidence holds no between-launch variation: the drift allowance (log scale)
  // added to the uncertainty of the configs timed by frames of single launches, and how many.
  double drift_allowance = 0;
  int drift_widened = 0;
  std::vector<std::string> mismatches;  // allowed differences of the two runs ("size 512x512 against 256x256")
  // Techniques measured in two versions (their folder's content hash differs): "pom-layers
  // (examples/pom-layers 9902b402 -> 1c2d3e4f)".
  std::vector<std::string> changed_techniques;
  // How busy the machine was: configs whose load on their own CPUs (other_cpu_own, else
  // other_cpu; the larger of the two runs') reached kBusyOtherCpu, out of `measured`; a verdict
  // from a crowded machine says so.
  BusyTally busy;
  int measured = 0;
  std::vector<Verdict> fail_on;  // as asked (ComparisonOptions::fail_on)
  // Something regressed (or had a verdict of fail_on), drew something else, or no longer runs
  // (failed or skipped where the base ran it): the gate's exit 1.
  bool failed() const;
};

// How one `texbench ab`'s pairs were measured (rule.hpp's PairDesign), from a side's meta.json:
// --duet's swapped CPUs, the verdict rule's looks; the default for runs before them.
PairDesign pairDesign(const RunData& run);

// The threshold a `texbench ab` spent its pairs on (its --threshold, meta.json's
// ab.stopping.threshold) where base and current are its two sides: compare's default for them.
std::optional<double> pairThreshold(const RunData& base, const RunData& current);

// A result's launches (repetitions) with their rounds, as the paired rule takes them; points
// into `split`.
Launches launchesOf(const RepetitionSplit& split);

// The keys of meta.json that must agree (renderer, driver version, backend, size) unless
// allow_mismatch; throws UsageError naming the first difference otherwise, or an unknown
// schema, or a --normalize-to config not measured (ok) in both. `image_psnr` holds the measured
// PSNR of each config whose frame both runs saved and whose hashes differ.
Comparison compareRuns(const RunData& base, const RunData& current, const ComparisonOptions& options,
                       const std::map<std::string, double>& image_psnr);

}  // namespace texbench
