// ab's verdict rule (gate/sequential.hpp) on simulated series of pairs: the looks, where a
// config stands, and the whole procedure, stopping included, run as texbench ab runs it on
// `texbench ab --duet` pairs (rule.hpp's pairedEstimate with the CPU orders and the looks) and
// judged as compare judges them (judgeAll over every config, Benjamini-Hochberg). Under no
// change the share of gates that flag anything must stay within the false discovery rate
// (with nothing changed, the family-wise rate) although every config was allowed to stop at the
// look that suited it; a planted 2% step of one technique must be found.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "gate/rule.hpp"
#include "gate/sequential.hpp"
#include "timing/statistics.hpp"

namespace texbench {
namespace {

TEST(Looks, GrowByHalfFromTheLeastAndEndOnTheMost) {
  EXPECT_EQ(lookSchedule(4, 32), (std::vector<int>{4, 6, 9, 14, 21, 32}));
  EXPECT_EQ(lookSchedule(4, 24), (std::vector<int>{4, 6, 9, 14, 21, 24}));
  EXPECT_EQ(lookSchedule(4, 4), (std::vector<int>{4}));
  EXPECT_EQ(lookSchedule(2, 3), (std::vector<int>{2, 3}));
  EXPECT_EQ(lookSchedule(3, 12), (std::vector<int>{3, 5, 8, 12}));
  EXPECT_THROW(lookSchedule(1, 8), std::invalid_argument);
  EXPECT_THROW(lookSchedule(8, 4), std::invalid_argument);
  const std::vector<int> looks{4, 6, 9, 14, 21, 32};
  EXPECT_EQ(nextLook(looks, 4), 6);
  EXPECT_EQ(nextLook(looks, 7), 9);
  EXPECT_EQ(nextLook(looks, 32), 0);
  EXPECT_TRUE(isLook(looks, 14));
  EXPECT_FALSE(isLook(looks, 12));
}

TEST(Looks, AConfigStandsWithinByThePlainIntervalPastByTheCorrectedOne) {
  const auto interval = [](double low, double high) {
    RatioEstimate e;
    e.low = low, e.high = high;
    e.p_slower = e.p_faster = 1e-6;
    return e;
  };
  EXPECT_EQ(standing(interval(0.99, 1.012), interval(0.995, 1.008), 0.01, 0.002), Standing::within);
  EXPECT_EQ(standing(interval(0.99, 1.012), interval(0.985, 1.008), 0.01, 0.002), Standing::open);
  EXPECT_EQ(standing(interval(1.012, 1.03), interval(1.015, 1.027), 0.01, 0.002), Standing::past);
  EXPECT_EQ(standing(interval(1.008, 1.03), interval(1.015, 1.027), 0.01, 0.002), Standing::open)
      << "past only where the corrected interval says so";
  EXPECT_EQ(standing(interval(0.97, 0.985), interval(0.972, 0.983), 0.01, 0.002), Standing::past);
  EXPECT_EQ(standing(interval(1.0, 1.025), interval(1.005, 1.02), 0.01, 0.002), Standing::open);  // slower, by how much?
  // Past the band but a p-value that the correction over the configs may not let through (a
  // few pairs, few degrees of freedom): open, more pairs.
  RatioEstimate weak = interval(1.0101, 1.0305);
  weak.p_slower = 0.0063;
  weak.p_faster = 1;
  EXPECT_EQ(standing(weak, interval(1.013, 1.027), 0.01, 0.05 / 27), Standing::open);
}

TEST(PairedInterval, TheCpuOrdersOfADuetCancelTheCpusOwnSpeed) {
  // d_r = 1% +- 3% by CPU order (--duet swaps the CPUs pair by pair) plus a little noise. Left
  // in, the CPUs' 3% is scatter; taken out, only the noise is.
  const std::vector<double> noise{0.001, -0.002, 0.0005, 0.0015, -0.001, 0.002, -0.0005};
  std::vector<double> d;
  for (std::size_t r = 0; r < noise.size(); ++r) d.push_back(0.01 + (r % 2 == 0 ? 0.03 : -0.03) + noise[r]);
  const PairedInterval blocked = pairedInterval(d, 0.95, true), plain = pairedInterval(d, 0.95);
  // Even positions 0.041, 0.0405, 0.039, 0.0395 (median 0.04), odd -0.022, -0.0185, -0.018
  // (median -0.0185): c = 0.02925. What is left: 0.01175, 0.01125, 0.00975, 0.01025 and 0.00725,
  // 0.01075, 0.01125, whose mean (7 pairs, nothing trimmed) is 0.0103214.
  EXPECT_NEAR(blocked.centre, 0.0103214, 1e-6);
  EXPECT_EQ(blocked.df, 5);  // 7 pairs, less one for the mean and one for c
  EXPECT_LT(blocked.half, 0.01);
  EXPECT_GT(plain.half, 0.02) << "unblocked, the CPUs' 3% is scatter";
  // Fewer than two pairs an order: the plain interval.
  EXPECT_DOUBLE_EQ(pairedInterval(std::span(d).first(3), 0.95, true).half, pairedInterval(std::span(d).first(3), 0.95).half);
}

TEST(PairedInterval, LooksWidenTheIntervalAndMultiplyThePValues) {
  const std::vector<double> d{0.012, 0.018, 0.009, 0.021, 0.015, 0.011, 0.02, 0.014};
  const RatioEstimate one = pairedEstimate(d, {.cpu_swapped = false, .looks = 1}, 0.95);
  const RatioEstimate four = pairedEstimate(d, {.cpu_swapped = false, .looks = 4}, 0.95);
  EXPECT_DOUBLE_EQ(one.ratio, four.ratio);
  EXPECT_LT(four.low, one.low);
  EXPECT_GT(four.high, one.high);
  EXPECT_NEAR(four.p_slower, 4 * one.p_slower, 1e-12);
  // The interval at 1 - 0.05 / 4 is the plain one at 98.75%.
  const PairedInterval p = pairedInterval(d, 0.9875);
  EXPECT_NEAR(four.low, std::exp(p.centre - p.half), 1e-12);
}

// A model of the pairs of `texbench ab --duet` on this project's machines (docs/gate.md, "A gate
// that sees 2%"): a config's pair log ratio d_r = shift + (+-) cpu + noise, the sign by the
// pair's CPU order, `cpu` the CPUs' own difference for that config (up to 2%, as measured), the
// noise with the scatter `sd` of that config (0.2 to 1.2%), one pair in ten caught unevenly by
// the machine (5 times the scatter: a neighbour on one side's CPU).
struct ModelConfig {
  double shift = 0, cpu = 0, sd = 0.005;
};

double normal(SplitMix64& rng) {
  const double u1 = (static_cast<double>(rng.next() >> 11) + 0.5) * 0x1.0p-53;
  const double u2 = static_cast<double>(rng.next() >> 11) * 0x1.0p-53;
  return std::sqrt(-2 * std::log(u1)) * std::cos(2 * M_PI * u2);
}

double pairDraw(const ModelConfig& c, int r, SplitMix64& rng) {
  const double uneven = rng.below(10) == 0 ? 5.0 : 1.0;
  return c.shift + (r % 2 == 0 ? c.cpu : -c.cpu) + c.sd * uneven * normal(rng);
}

// The quick suite's 27 configs as the model draws them, the first `changed` slower by `shift`.
std::vector<ModelConfig> suiteModel(int changed, double shift, SplitMix64& rng) {
  std::vector<ModelConfig> out(27);
  for (std::size_t k = 0; k < out.size(); ++k) {
    out[k].sd = 0.002 + 0.010 * static_cast<double>(k % 9) / 8.0;
    out[k].cpu = 0.02 * (static_cast<double>(rng.below(2001)) / 1000.0 - 1.0);
    if (static_cast<int>(k) < changed) out[k].shift = std::log1p(shift);
  }
  return out;
}

struct GateOutcome {
  int flagged = 0, regressed = 0;   // configs flagged (any direction), and regressed
  int changed_regressed = 0;        // of the changed ones
  int changed_flagged = 0;          // of the changed ones, in any direction
  int pairs = 0;                    // spent over all configs
};

// One gate: each config a unit of its own, pairs to the first look, then on from look to look
// while its verdict is open (as runBatched does, without the budget), then every config judged
// at once. `looks_corrected` false: the same stopping, judged as if the pairs had been fixed
// (what the correction is there against).
GateOutcome runGate(const std::vector<ModelConfig>& configs, int changed, double threshold, bool looks_corrected,
                    SplitMix64& rng) {
  const std::vector<int> looks = lookSchedule(4, 32);
  const PairDesign design{.cpu_swapped = true, .looks = looks_corrected ? static_cast<int>(looks.size()) : 1};
  const PairDesign plain{.cpu_swapped = true, .looks = 1};
  std::vector<RatioEstimate> est;
  GateOutcome g;
  for (const ModelConfig& c : configs) {
    std::vector<double> d;
    for (int look : looks) {
      while (static_cast<int>(d.size()) < look) d.push_back(pairDraw(c, static_cast<int>(d.size()), rng));
      if (standing(pairedEstimate(d, design, 0.95), pairedEstimate(d, plain, 0.95), threshold, 0.05 / 27) != Standing::open)
        break;
    }
    g.pairs += static_cast<int>(d.size());
    est.push_back(pairedEstimate(d, design, 0.95));
  }
  const std::vector<Judged> judged = judgeAll(est, 0.05, threshold);
  for (std::size_t k = 0; k < judged.size(); ++k) {
    const Verdict v = judged[k].verdict;
    const bool flag = v == Verdict::regressed || v == Verdict::slower || v == Verdict::improved || v == Verdict::faster;
    g.flagged += flag ? 1 : 0;
    g.regressed += v == Verdict::regressed ? 1 : 0;
    if (static_cast<int>(k) < changed) {
      g.changed_regressed += v == Verdict::regressed ? 1 : 0;
      g.changed_flagged += flag ? 1 : 0;
    }
  }
  return g;
}

TEST(SequentialGate, AAgainstAFlagsWithinTheFalseDiscoveryRateWhateverLookEachConfigStoppedAt) {
  // 2000 simulated gates of 27 unchanged configs: a gate that flags anything is a false
  // discovery (with nothing changed the false discovery rate is the family-wise rate), at most
  // alpha = 5%, here with three binomial standard errors of 2000 gates (1.5%) to spare.
  SplitMix64 rng(49);
  const int gates = 2000;
  int dirty = 0, dirty_uncorrected = 0, regressed = 0;
  long pairs = 0;
  for (int i = 0; i < gates; ++i) {
    const std::vector<ModelConfig> model = suiteModel(0, 0, rng);
    SplitMix64 draw = rng;  // the same series judged both ways
    const GateOutcome g = runGate(model, 0, 0.01, true, rng);
    const GateOutcome u = runGate(model, 0, 0.01, false, draw);
    dirty += g.flagged > 0 ? 1 : 0;
    dirty_uncorrected += u.flagged > 0 ? 1 : 0;
    regressed += g.regressed;
    pairs += g.pairs;
  }
  const double rate = static_cast<double>(dirty) / gates;
  EXPECT_LE(rate, 0.05 + 3 * std::sqrt(0.05 * 0.95 / gates)) << dirty << " of " << gates << " gates flagged something";
  // Judged as if the pairs had been fixed, the same stopping flags more often: what the
  // correction over the looks is for.
  EXPECT_GT(dirty_uncorrected, dirty);
  std::printf("A/A: %d of %d gates flagged something (%d uncorrected for the looks), %d configs regressed; %.1f pairs a "
              "config\n", dirty, gates, dirty_uncorrected, regressed, static_cast<double>(pairs) / (gates * 27.0));
}

TEST(SequentialGate, APlantedTwoPercentStepOfOneTechniqueIsFound) {
  // One technique's three configs 2% slower among 27; the gate fails when one of them is
  // regressed. Beside the real changes, the share of the flagged configs that did not change
  // (the false discovery proportion), averaged over the gates, is the false discovery rate,
  // held at alpha.
  SplitMix64 rng(4949);
  const int gates = 500;
  int found = 0, all_three = 0;
  double proportions = 0;
  for (int i = 0; i < gates; ++i) {
    const GateOutcome g = runGate(suiteModel(3, 0.02, rng), 3, 0.01, true, rng);
    found += g.changed_regressed > 0 ? 1 : 0;
    all_three += g.changed_regressed == 3 ? 1 : 0;
    if (g.flagged > 0) proportions += static_cast<double>(g.flagged - g.changed_flagged) / g.flagged;
  }
  EXPECT_GE(found, gates * 95 / 100) << found << " of " << gates;
  const double fdr = proportions / gates;
  EXPECT_LE(fdr, 0.05) << "false discoveries beside the real ones stay within the rate";
  std::printf("2%% step: found in %d of %d gates, all three configs in %d; false discovery rate %.3f\n", found, gates,
              all_three, fdr);
}

}  // namespace
}  // namespace texbench
