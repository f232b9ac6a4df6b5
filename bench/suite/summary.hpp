#pragma once
// From samples to results, pure (no GL, no clock): a result's statistics, a paired group's
// ratios, and one result out of the separate launches (repetitions) of a config. The runner, the
// multi-process runner and `texbench merge` all finish results through here.
#include <cstdint>
#include <span>
#include <vector>

#include "suite/result.hpp"

namespace texbench {

// Fills a result's statistics from its samples (cpu_ms, gpu_ms, repetition). With more than one
// repetition the median's interval is the clustered bootstrap's (launches resampled, then frames).
void summarise(ConfigResult& r, std::uint64_t seed);

// Ratios of a paired group's members to its first member. Where the frames carry their rounds
// (the interleaving: both members drew a block in every round), the ratio is paired: for each
// round, the median of the member's frames in it over the first member's, and the reported
// ratio is the median of those, its 95% interval a bootstrap over rounds (clustered by
// repetition when there are several). Drift slower than a round cancels. Without rounds, the
// ratio of medians with an independent bootstrap. The first member gets 1. Results outside a
// group, or in a group whose first member did not run, get no ratio.
void pairRatios(std::vector<ConfigResult>& group, std::uint64_t seed);

// The per-round ratios of r to base, one vector per repetition both have (empty without rounds).
std::vector<std::vector<double>> roundRatios(const ConfigResult& base, const ConfigResult& r);

// One result from the repetitions of one config (in repetition order): samples concatenated and
// tagged with their repetition, compile time the median of the launches', status failed if any
// launch failed (the error names it), skipped if every launch skipped. Summarised.
ConfigResult combineRepetitions(std::vector<ConfigResult> launches, std::uint64_t seed);

// The samples of the reported clock, split by repetition (one span per launch, in order), with
// each frame's interleaving round where the result has them (else empty spans).
// Move-only: the spans point into `values`, which a copy would not carry along.
struct RepetitionSplit {
  std::vector<double> values;                  // the reported clock's frames
  std::vector<std::span<const double>> spans;  // into values, one per repetition
  std::vector<int> round_values;               // the frames' rounds, or empty
  std::vector<std::span<const int>> rounds;    // into round_values, one per repetition
  RepetitionSplit() = default;
  RepetitionSplit(RepetitionSplit&&) = default;
  RepetitionSplit& operator=(RepetitionSplit&&) = default;
  RepetitionSplit(const RepetitionSplit&) = delete;
  RepetitionSplit& operator=(const RepetitionSplit&) = delete;
};
// Whether the result's statistics are of GL_TIME_ELAPSED (timing_source gpu-query) rather than
// the wall clock.
bool reportsGpu(const ConfigResult& r);

RepetitionSplit splitByRepetition(const ConfigResult& r);

// The split's frames as blocks: per launch, one span a round (consecutive frames of the same
// round). Needs the split's rounds (round_values not empty).
std::vector<std::vector<std::span<const double>>> roundBlocks(const RepetitionSplit& split);

}  // namespace texbench
