// Relative cost and the speed index from interleaved rounds (suite/relative_cost.hpp), the
// round-level interval of a median (nestedMedianCi), and the run-wide schedule
// (runner/schedule.hpp): chunks under a memory budget, every config once a round in a seeded
// order. Series are made by hand: a machine whose speed steps, configs of known cost.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <set>

#include "core/errors.hpp"
#include "core/memory_budget.hpp"
#include "runner/schedule.hpp"
#include "suite/relative_cost.hpp"
#include "suite/summary.hpp"
#include "timing/statistics.hpp"

namespace texbench {
namespace {

// A measured config drawn in rounds [first, last) with `frames` frames a block: cost * the
// machine's speed in that round * (1 +- frame_noise), and a block-wide factor (1 +- block_noise)
// shared by the block's frames.
ConfigResult drawn(const std::string& name, double cost, int first, int last, const std::vector<double>& speed,
                   std::uint64_t seed, double frame_noise = 0.01, double block_noise = 0.0, int frames = 4) {
  ConfigResult r;
  r.spec.name = name;
  r.timing_source = "cpu-wall";
  SplitMix64 rng(seed);
  const auto jitter = [&](double amount) {
    return 1 + amount * (2.0 * static_cast<double>(rng.below(100001)) / 100000.0 - 1);
  };
  for (int k = first; k < last; ++k) {
    const double block = jitter(block_noise);
    for (int f = 0; f < frames; ++f) {
      r.cpu_ms.push_back(cost * speed[static_cast<std::size_t>(k)] * block * jitter(frame_noise));
      r.round.push_back(k);
    }
  }
  summarise(r, 1);
  return r;
}

// 15% slower from round `step` on: the machine halfway through a run.
std::vector<double> steppedSpeed(int rounds, int step, double factor = 1.15) {
  std::vector<double> s(static_cast<std::size_t>(rounds), 1.0);
  for (int k = step; k < rounds; ++k) s[static_cast<std::size_t>(k)] = factor;
  return s;
}

double geomean(const std::vector<double>& v) {
  double l = 0;
  for (double x : v) l += std::log(x);
  return std::exp(l / static_cast<double>(v.size()));
}

}  // namespace

TEST(RelativeCost, AMachineThatSlowsHalfwayLeavesRelativeCostsWhereTheyWere) {
  const int rounds = 40;
  const std::vector<double> speed = steppedSpeed(rounds, 20);
  const std::vector<double> costs = {0.2, 1.0, 3.0, 7.5, 20.0, 55.0};
  std::vector<ConfigResult> rs;
  for (std::size_t i = 0; i < costs.size(); ++i)
    rs.push_back(drawn("c" + std::to_string(i), costs[i], 0, rounds, speed, 11 + i));
  const std::vector<RoundSpeed> index = relativeCosts(rs, -1, 1);
  const double g = geomean(costs);
  for (std::size_t i = 0; i < costs.size(); ++i) {
    SCOPED_TRACE(rs[i].spec.name);
    // True relative cost costs[i] / g, within the frames' 1% noise; the interval holds it.
    EXPECT_NEAR(rs[i].rel_cost / (costs[i] / g), 1.0, 0.01);
    EXPECT_LE(rs[i].rel_ci_low, costs[i] / g * 1.005);
    EXPECT_GE(rs[i].rel_ci_high, costs[i] / g * 0.995);
    EXPECT_LT(rs[i].rel_ci_high / rs[i].rel_ci_low, 1.02);
  }
  // The speed index shows the step: rounds 20..39 15% slower than 0..19, one value a round.
  ASSERT_EQ(index.size(), static_cast<std::size_t>(rounds));
  std::vector<double> early, late;
  for (const RoundSpeed& r : index) (r.round < 20 ? early : late).push_back(r.speed_index);
  EXPECT_NEAR(median(late) / median(early), 1.15, 0.01);
  EXPECT_EQ(index.front().configs, 6);
  const SpeedSummary sum = summariseSpeed(index);
  EXPECT_EQ(sum.rounds, rounds);
  EXPECT_NEAR(sum.spread, 0.15, 0.02);
  EXPECT_GT(sum.spread, kSpeedMovedWarning);
}

TEST(RelativeCost, TheSpeedIndexIsCentredOnTheBlocksNotOnManyShortRounds) {
  // Six configs share rounds 0..19; then one of them draws alone for 100 more rounds, 30%
  // faster (no neighbour to evict its caches). A plain median of rounds would centre the index
  // on those 100 short rounds and call the shared ones 1.3x slow; weighted by the configs in
  // each round, the shared rounds are the run's usual speed.
  const std::vector<double> speed(120, 1.0);
  std::vector<ConfigResult> rs;
  ConfigResult first = drawn("c0", 1.0, 0, 20, speed, 50);
  const ConfigResult alone = drawn("c0", 0.7, 20, 120, speed, 51);
  first.cpu_ms.insert(first.cpu_ms.end(), alone.cpu_ms.begin(), alone.cpu_ms.end());
  first.round.insert(first.round.end(), alone.round.begin(), alone.round.end());
  summarise(first, 1);
  rs.push_back(first);
  for (int i = 1; i < 6; ++i) rs.push_back(drawn("c" + std::to_string(i), 2.0, 0, 20, speed, 60 + i));
  const std::vector<RoundSpeed> index = relativeCosts(rs, -1, 1);
  ASSERT_EQ(index.size(), 120u);
  for (const RoundSpeed& r : index)
    if (r.round < 20) EXPECT_NEAR(r.speed_index, 1.0, 0.02) << r.round;
}

TEST(RelativeCost, AConfigThatStoppedEarlyIsLevelledByTheRoundsItDrewIn) {
  // c0 stopped sampling after round 10, while the machine was still fast; the others drew on
  // through the slow half. Medians alone put c0 15% too cheap against them; the fit does not.
  const int rounds = 40;
  const std::vector<double> speed = steppedSpeed(rounds, 20);
  std::vector<ConfigResult> rs;
  rs.push_back(drawn("early", 2.0, 0, 10, speed, 3));
  for (int i = 0; i < 4; ++i) rs.push_back(drawn("late" + std::to_string(i), 2.0, 0, rounds, speed, 20 + i));
  relativeCosts(rs, -1, 1);
  for (const ConfigResult& r : rs) EXPECT_NEAR(r.rel_cost, 1.0, 0.01) << r.spec.name;
  // What the absolute medians say instead: the early config looks cheaper than it is.
  EXPECT_LT(rs[0].median_ms / rs[1].median_ms, 0.95);
  // The fit's levels are each config's cost at the run's usual speed.
  const RoundFit fit = fitRounds(rs);
  EXPECT_NEAR(fit.level[0] / fit.level[1], 1.0, 0.01);
}

TEST(RelativeCost, AgainstAReferenceItIsTheBlockOverTheReferencesBlockOfTheSameRound) {
  const std::vector<double> speed = steppedSpeed(30, 15, 1.3);
  std::vector<ConfigResult> rs = {drawn("ref", 4.0, 0, 30, speed, 5), drawn("half", 2.0, 0, 30, speed, 6),
                                  drawn("triple", 12.0, 0, 30, speed, 7)};
  relativeCosts(rs, 0, 1);
  EXPECT_DOUBLE_EQ(rs[0].rel_cost, 1.0);
  EXPECT_DOUBLE_EQ(rs[0].rel_ci_low, 1.0);
  EXPECT_DOUBLE_EQ(rs[0].rel_ci_high, 1.0);
  EXPECT_NEAR(rs[1].rel_cost, 0.5, 0.005);
  EXPECT_NEAR(rs[2].rel_cost, 3.0, 0.03);
  // By hand for one round: the median block ratio is what rel_cost is made of.
  const std::vector<double> r = pairedBlockRatios(rs[0].cpu_ms, rs[0].round, rs[1].cpu_ms, rs[1].round);
  EXPECT_NEAR(median(r), rs[1].rel_cost, 1e-9);  // through log and exp
}

TEST(RelativeCost, RoundsNotSharedDivideByTheLevelsWithoutASpeedIndex) {
  // --interleave group: round numbers of different configs name different moments.
  const std::vector<double> fast(20, 1.0), slow(20, 1.15);
  std::vector<ConfigResult> rs = {drawn("a", 1.0, 0, 20, fast, 1), drawn("b", 4.0, 0, 20, slow, 2)};
  const std::vector<RoundSpeed> index = relativeCosts(rs, -1, 1, false);
  EXPECT_TRUE(index.empty());
  // b's level carries the slow machine it was measured on: 4 * 1.15 against 1.
  const double g = std::sqrt(1.0 * 4.6);
  EXPECT_NEAR(rs[0].rel_cost, 1.0 / g, 0.01);
  EXPECT_NEAR(rs[1].rel_cost, 4.6 / g, 0.05);
}

TEST(RelativeCost, ChunksMeasuredApartAreLevelledEachOnItsOwnRounds) {
  // Two chunks that share no config: each chunk's speed index is centred on its own rounds.
  const std::vector<double> speed = steppedSpeed(40, 20, 1.2);
  std::vector<ConfigResult> rs = {drawn("a", 1.0, 0, 20, speed, 1), drawn("b", 2.0, 0, 20, speed, 2),
                                  drawn("c", 1.0, 20, 40, speed, 3), drawn("d", 2.0, 20, 40, speed, 4)};
  const std::vector<RoundSpeed> index = relativeCosts(rs, -1, 1);
  for (const RoundSpeed& r : index) EXPECT_NEAR(r.speed_index, 1.0, 0.02) << r.round;
  EXPECT_NEAR(rs[1].rel_cost / rs[0].rel_cost, 2.0, 0.03);
  EXPECT_NEAR(rs[3].rel_cost / rs[2].rel_cost, 2.0, 0.03);
  // Across the chunks the drift between them stays in: c drew 20% slower than a.
  EXPECT_NEAR(rs[2].rel_cost / rs[0].rel_cost, 1.2, 0.03);
}

TEST(RelativeCost, ResultsWithoutRoundsAreLeftAlone) {
  ConfigResult r;
  r.spec.name = "alone";
  r.cpu_ms = {1, 2, 3};
  summarise(r, 1);
  std::vector<ConfigResult> rs = {r};
  EXPECT_TRUE(relativeCosts(rs, -1, 1).empty());
  EXPECT_EQ(rs[0].rel_cost, 0);
  EXPECT_EQ(summariseSpeed({}).rounds, 0);
}

TEST(NestedMedianCi, RoundsThatMoveTogetherWidenTheMediansInterval) {
  // Frames within 0.1% of their block, blocks 5% apart: the frames alone claim a precision
  // that a rerun (other rounds) would not show.
  const std::vector<double> speed(30, 1.0);
  const ConfigResult r = drawn("c", 10.0, 0, 30, speed, 9, 0.001, 0.05, 8);
  const RepetitionSplit split = splitByRepetition(r);
  const Interval frames = bootstrapMedianCi(split.values, 0.95, 2000, 1);
  const Interval rounds = nestedMedianCi(roundBlocks(split), 0.95, 2000, 1);
  EXPECT_GT((rounds.high - rounds.low) / (frames.high - frames.low), 2.0);
  EXPECT_LE(rounds.low, r.median_ms);
  EXPECT_GE(rounds.high, r.median_ms);
  // And it holds what the blocks scatter by: 30 blocks within +-5% put their median within a
  // few percent of 10, which the frames' interval (+-0.1% around the sample) need not hold.
  EXPECT_GT(rounds.high - rounds.low, 0.01 * 10.0);
  // summarise reports the round-level one.
  EXPECT_DOUBLE_EQ(r.ci_low_ms, rounds.low);
  EXPECT_DOUBLE_EQ(r.ci_high_ms, rounds.high);
  // Blocks are consecutive frames of one round: 30 of 8 frames.
  const auto blocks = roundBlocks(split);
  ASSERT_EQ(blocks.size(), 1u);
  EXPECT_EQ(blocks[0].size(), 30u);
  EXPECT_EQ(blocks[0][7].size(), 8u);
  EXPECT_THROW(nestedMedianCi({}, 0.95, 10, 1), std::invalid_argument);
}

TEST(Schedule, ChunksAreTheLargestRunsOfUnitsThatFitTheBudget) {
  using Chunks = std::vector<std::vector<std::size_t>>;
  EXPECT_EQ(planChunks({10, 20, 30}, 100), (Chunks{{0, 1, 2}}));
  EXPECT_EQ(planChunks({40, 40, 40, 10}, 100), (Chunks{{0, 1}, {2, 3}}));
  // A unit above the budget alone is a chunk of its own; exactly the budget fits.
  EXPECT_EQ(planChunks({10, 500, 10}, 100), (Chunks{{0}, {1}, {2}}));
  EXPECT_EQ(planChunks({50, 50}, 100), (Chunks{{0, 1}}));
  EXPECT_TRUE(planChunks({}, 100).empty());
}

TEST(Schedule, EveryRoundVisitsEveryConfigOnceInAFreshSeededOrder) {
  std::vector<int> order(27);
  std::iota(order.begin(), order.end(), 0);
  SplitMix64 a(42), b(42);
  std::vector<int> again = order;
  std::set<std::vector<int>> seen;
  for (int round = 0; round < 50; ++round) {
    shuffleRound(std::span<int>(order), a);
    shuffleRound(std::span<int>(again), b);
    EXPECT_EQ(order, again);  // the same seed, the same orders
    std::vector<int> sorted = order;
    std::sort(sorted.begin(), sorted.end());
    for (int i = 0; i < 27; ++i) ASSERT_EQ(sorted[static_cast<std::size_t>(i)], i);  // each once
    seen.insert(order);
  }
  EXPECT_EQ(seen.size(), 50u);  // a fresh order every round
  // Each config is first in some round and last in some other: no fixed position.
  std::set<int> firsts;
  SplitMix64 c(7);
  for (int round = 0; round < 400; ++round) {
    shuffleRound(std::span<int>(order), c);
    firsts.insert(order.front());
  }
  EXPECT_EQ(firsts.size(), 27u);
}

TEST(MemoryBudget, SizesAreReadInBinaryUnits) {
  EXPECT_EQ(parseBytes("--memory-budget", "2GiB"), std::uint64_t{2} << 30);
  EXPECT_EQ(parseBytes("--memory-budget", "512MiB"), std::uint64_t{512} << 20);
  EXPECT_EQ(parseBytes("--memory-budget", "1.5g"), std::uint64_t{3} << 29);
  EXPECT_EQ(parseBytes("--memory-budget", "1048576"), std::uint64_t{1} << 20);
  for (const char* bad : {"", "x", "2 GiB", "-1GiB", "10KiB", "2PiB", "1e9", "GiB", "1..2M"})
    EXPECT_THROW(parseBytes("--memory-budget", bad), UsageError) << bad;
}

}  // namespace texbench
