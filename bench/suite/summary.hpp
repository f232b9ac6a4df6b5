#pragma once
// From samples to results, pure (no GL, no clock): a result's statistics, a paired group's
// ratios, and one result out of the separate launches (repetitions) of a config. The runner, the
// multi-process runner and `texbench merge` all finish results through here.
#include <cstdint>
#include <vector>

#include "suite/result.hpp"

namespace texbench {

// Fills a result's statistics from its samples (cpu_ms, gpu_ms, repetition). With more than one
// repetition the median's interval is the clustered bootstrap's (launches resampled, then frames).
void summarise(ConfigResult& r, std::uint64_t seed);

// Ratios of a paired group's members to its first member, with bootstrap CIs (clustered and
// paired by repetition when there are several). Leaves results outside a group, or a group whose
// first member did not run, without ratios.
void pairRatios(std::vector<ConfigResult>& group, std::uint64_t seed);

// One result from the repetitions of one config (in repetition order): samples concatenated and
// tagged with their repetition, compile time the median of the launches', status failed if any
// launch failed (the error names it), skipped if every launch skipped. Summarised.
ConfigResult combineRepetitions(std::vector<ConfigResult> launches, std::uint64_t seed);

// The samples of the reported clock, split by repetition (one span per launch, in order).
struct RepetitionSplit {
  std::vector<double> values;                  // the reported clock's frames
  std::vector<std::span<const double>> spans;  // into values, one per repetition
};
RepetitionSplit splitByRepetition(const ConfigResult& r);

}  // namespace texbench
