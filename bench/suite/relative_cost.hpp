#pragma once
// What each config costs relative to the others, and how fast the machine was, from the rounds
// of an interleaved run (pure: no GL, no clock). Every config drew one block of frames per round
// it took part in, so a round is a moment of the machine that several configs share: dividing a
// block by its round's level cancels what the machine did at that moment, which no config's
// absolute time can (docs/timing.md, "Relative cost").
#include <cstdint>
#include <vector>

#include "suite/result.hpp"

namespace texbench {

// One interleaving round of one launch: how many configs drew a block in it and the speed index,
// the round's level against the run's usual (1: the median block's round; 1.10: blocks 10% slower).
struct RoundSpeed {
  int repetition = 0;
  int round = 0;
  int configs = 0;
  double speed_index = 1;
};

// The two-way fit behind both figures, on log block times: log t(c, k) = a(c) + b(k) + e, each
// a(c) the median over c's rounds of log t - b, each b(k) the mean over round k's configs of
// log t - a (the round's geometric mean of its blocks over their configs' levels), a few passes
// until they settle. Rounds that share no config (chunks of a run measured apart) are levelled
// each on its own median round, so their configs' levels carry the drift between chunks.
struct RoundFit {
  std::vector<RoundSpeed> rounds;  // ordered by repetition, then round
  std::vector<double> level;       // per result: exp(a), -1 where the result has no rounds
};
RoundFit fitRounds(const std::vector<ConfigResult>& results);

// Fills rel_cost, rel_ci_low and rel_ci_high of every measured result with rounds: per round,
// its block over the round's geometric mean of all configs (fitRounds: exactly that where every
// config drew in every round, up to one constant for the run that makes the geometric mean of
// all relative costs 1), or with `reference` (an index into results, -1 for none) over the
// reference's block of the same round; the median over the rounds, and its 95% rerun interval:
// where a rerun's value falls, from a seeded bootstrap of rounds (launches first, then their
// rounds, with repetitions), the difference of two independent resamples, since a rerun carries
// its own error beside this run's. Returns the fit's
// rounds (the speed index); leaves results without rounds alone (rel_cost 0).
// `shared_rounds` false: the configs were measured apart (--interleave group or none, separate
// launches), so a round number names no moment they share: each config's blocks are divided by
// the geometric mean of all configs' levels (their block medians' medians), the machine's
// moments left in, and no speed index is returned.
std::vector<RoundSpeed> relativeCosts(std::vector<ConfigResult>& results, int reference, std::uint64_t seed,
                                      bool shared_rounds = true);

// How far the speed moved over a run: its 5th and 95th percentiles over the run's blocks (each
// round weighted by the configs that drew in it: a run's last rounds are many short ones of the
// few configs still sampling, each as noisy as its config; percentiles keep one round from being
// the figure), the extremes, and spread = p95 / p5 - 1. rounds 0 without any.
struct SpeedSummary {
  int rounds = 0;
  double min = 1, max = 1, p5 = 1, p95 = 1, spread = 0;
};
SpeedSummary summariseSpeed(const std::vector<RoundSpeed>& rounds);

// The warning threshold on SpeedSummary::spread (the 5%).
inline constexpr double kSpeedMovedWarning = 0.05;

}  // namespace texbench
