// The gate's decision rule on seeded synthetic samples with known shifts: false alarms and power
// measured by simulation; the false-discovery correction; the comparison of two runs' data.
#include <gtest/gtest.h>

#include <cmath>

#include "core/errors.hpp"
#include "gate/comparison.hpp"
#include "gate/rule.hpp"
#include "suite/summary.hpp"
#include "timing/statistics.hpp"
#include "support/usage_error.hpp"

namespace texbench {
namespace {

// Frame times with log-normal noise of coefficient `cv` around `median` (seeded).
std::vector<double> frames(double median, double cv, int n, SplitMix64& rng) {
  std::vector<double> out;
  const double sigma = std::sqrt(std::log(1 + cv * cv));
  for (int i = 0; i < n; ++i) {
    const double u1 = (static_cast<double>(rng.next() >> 11) + 0.5) * 0x1.0p-53;
    const double u2 = static_cast<double>(rng.next() >> 11) * 0x1.0p-53;
    out.push_back(median * std::exp(sigma * std::sqrt(-2 * std::log(u1)) * std::cos(2 * M_PI * u2)));
  }
  return out;
}

struct Simulated {
  int regressed = 0, slower = 0, improved = 0, faster = 0, unchanged = 0, inconclusive = 0;
  void add(Verdict v) {
    switch (v) {
      case Verdict::regressed: ++regressed; break;
      case Verdict::slower: ++slower; break;
      case Verdict::improved: ++improved; break;
      case Verdict::faster: ++faster; break;
      case Verdict::unchanged: ++unchanged; break;
      default: ++inconclusive; break;
    }
  }
  int flagged() const { return regressed + slower + improved + faster; }
};

// `configs` configs compared at once (one gate decision, the correction over all), each with `n` frames a
// run, CV 10% (what llvmpipe frames show here), the current run slower by `shift`.
Simulated simulate(int configs, int n, double shift, std::uint64_t seed, int resamples = 300,
                   double threshold = 0.05) {
  SplitMix64 rng(seed);
  GateSettings s;
  s.resamples = resamples;
  s.threshold = threshold;
  std::vector<std::vector<double>> base, current;
  std::vector<RatioEstimate> est;
  for (int c = 0; c < configs; ++c) {
    const double ms = 2.0 + c % 7;
    base.push_back(frames(ms, 0.10, n, rng));
    current.push_back(frames(ms * (1 + shift), 0.10, n, rng));
    const Clusters b{std::span<const double>(base.back())}, cur{std::span<const double>(current.back())};
    est.push_back(estimateRatio(b, cur, nullptr, nullptr, s, seed + static_cast<std::uint64_t>(c)));
  }
  Simulated out;
  for (const Judged& j : judgeAll(est, s.alpha, s.threshold)) out.add(j.verdict);
  return out;
}

}  // namespace

TEST(FalseDiscoveries, StepUpFromTheLargestRankThatMeetsItsBound) {
  // m = 4, q = 0.05: the bounds k q / m are 0.0125, 0.025, 0.0375, 0.05, and the sorted p-values
  // 0.005, 0.01, 0.03, 0.04 meet every one: all four rejected (Holm's 0.0125, 0.0167, 0.025,
  // 0.05 would stop at 0.03 and keep two).
  const std::vector<double> p{0.01, 0.04, 0.03, 0.005};
  EXPECT_EQ(falseDiscoveryRejections(p, 0.05), (std::vector<bool>{true, true, true, true}));
  // Step-up: 0.02 misses its own bound (0.0167 of m = 3) but 0.03 meets 0.0333, so both go.
  EXPECT_EQ(falseDiscoveryRejections(std::vector<double>{0.5, 0.03, 0.02}, 0.05),
            (std::vector<bool>{false, true, true}));
  EXPECT_EQ(falseDiscoveryRejections(std::vector<double>{0.03, 0.5}, 0.05), (std::vector<bool>{false, false}));
  EXPECT_TRUE(falseDiscoveryRejections(std::vector<double>{}, 0.05).empty());
  // The two-sided p of a config: twice the smaller one-sided one.
  RatioEstimate e;
  e.p_slower = 0.004;
  e.p_faster = 0.996;
  EXPECT_DOUBLE_EQ(twoSidedP(e), 0.008);
  e.p_slower = e.p_faster = 0.6;
  EXPECT_EQ(twoSidedP(e), 1.0);
}

// Each verdict's sentence, and the three kinds of "inconclusive" told apart (threshold 5%: the
// band is 0.95 to 1.05, half of it 0.975 to 1.025).
TEST(GateRule, TheReasonSaysWhichKindOfInconclusive) {
  const auto reason = [](double low, double high, bool slower, bool faster) {
    RatioEstimate e;
    e.low = low;
    e.high = high;
    e.ratio = std::sqrt(low * high);
    return verdictReason(e, judge(e, slower, faster, 0.05), slower, faster, 0.05);
  };
  EXPECT_EQ(reason(1.08, 1.12, true, false),
            "the interval [1.080, 1.120] lies above 1.050 and \"slower\" survives the correction");
  EXPECT_EQ(reason(0.80, 0.90, false, true),
            "the interval [0.800, 0.900] lies below 0.950 and \"faster\" survives the correction");
  EXPECT_EQ(reason(0.99, 1.02, false, false), "the interval [0.990, 1.020] lies within 0.975 to 1.025");
  EXPECT_EQ(reason(0.97, 1.04, false, false), "too noisy to tell: the interval [0.970, 1.040] holds 1 and reaches past "
                                              "0.975 and 1.025");
  EXPECT_EQ(reason(0.99, 1.04, false, false),
            "too noisy to tell: the interval [0.990, 1.040] holds 1 and reaches past 1.025");
  EXPECT_EQ(reason(1.01, 1.04, true, false),
            "a real slowdown of uncertain size: the interval [1.010, 1.040] lies above 1 (\"slower\" survives the "
            "correction) but reaches below 1.050");
  EXPECT_EQ(reason(0.96, 0.99, false, true),
            "a real speed-up of uncertain size: the interval [0.960, 0.990] lies below 1 (\"faster\" survives the "
            "correction) but reaches above 0.950");
  EXPECT_EQ(reason(1.01, 1.04, false, false),
            "the interval [1.010, 1.040] lies above 1, but \"slower\" does not survive the correction over the "
            "configs compared");
  EXPECT_EQ(reason(1.06, 1.09, false, false),
            "the interval [1.060, 1.090] lies above 1.050, but \"slower\" does not survive the correction over "
            "the configs compared");
}

// The five cases of docs/gate.md's picture, threshold 5% (band 0.95 to 1.05, half of it 0.975 to
// 1.025), each at its edges: where the interval lies decides, the correction permitting.
TEST(GateRule, FiveCasesOfTheInterval) {
  const auto verdict = [](double low, double high, bool slower = true, bool faster = true) {
    RatioEstimate e;
    e.low = low;
    e.high = high;
    e.ratio = std::sqrt(low * high);
    return judge(e, slower && low > 1, faster && high < 1, 0.05);
  };
  // 1. beyond the threshold: regressed / improved.
  EXPECT_EQ(verdict(1.051, 1.09), Verdict::regressed);
  EXPECT_EQ(verdict(0.90, 0.949), Verdict::improved);
  // 2. clear of 1 but reaching inside the threshold: slower / faster (issue 29's relief,
  //    [1.045, 1.070], and a change that clears 1 by a hair).
  EXPECT_EQ(verdict(1.045, 1.070), Verdict::slower);
  EXPECT_EQ(verdict(1.001, 1.09), Verdict::slower);
  EXPECT_EQ(verdict(1.05, 1.09), Verdict::slower) << "the edge 1.05 itself is not beyond it";
  EXPECT_EQ(verdict(0.93, 0.999), Verdict::faster);
  // 3. inside half the band: unchanged, even where it excludes 1 (a real change too small to matter).
  EXPECT_EQ(verdict(0.975, 1.025), Verdict::unchanged);
  EXPECT_EQ(verdict(1.005, 1.02), Verdict::unchanged);
  // 4. holding 1 and reaching past half the band: inconclusive ([0.95, 1.14] of issue 29's null).
  EXPECT_EQ(verdict(0.95, 1.14), Verdict::inconclusive);
  EXPECT_EQ(verdict(0.99, 1.026), Verdict::inconclusive);
  EXPECT_EQ(verdict(1.0, 1.03), Verdict::inconclusive) << "a bound on 1 does not exclude it";
  // 5. clear of 1 but not through the correction: inconclusive, beyond the threshold or not.
  EXPECT_EQ(verdict(1.045, 1.070, false), Verdict::inconclusive);
  EXPECT_EQ(verdict(1.06, 1.09, false), Verdict::inconclusive);
  EXPECT_EQ(verdict(0.90, 0.94, true, false), Verdict::inconclusive);
  // The names round-trip, and --fail-on takes only the timing verdicts that can fail a gate.
  for (Verdict v : {Verdict::regressed, Verdict::slower, Verdict::improved, Verdict::faster, Verdict::unchanged,
                    Verdict::inconclusive, Verdict::missing, Verdict::added, Verdict::image_changed, Verdict::failed,
                    Verdict::skipped})
    EXPECT_EQ(verdictNamed(verdictName(v)), v) << verdictName(v);
  EXPECT_FALSE(verdictNamed("slow").has_value());
  EXPECT_EQ(parseFailOn("slower"), std::vector<Verdict>{Verdict::slower});
  EXPECT_EQ(parseFailOn("slower,inconclusive,slower"), (std::vector<Verdict>{Verdict::slower, Verdict::inconclusive}));
  EXPECT_EQ(testing::usageError([] { parseFailOn("slower,faster"); }),
            "--fail-on 'faster' is not a verdict it takes; use regressed, slower or inconclusive (a comma list)");
  EXPECT_THROW(parseFailOn(""), UsageError);
  EXPECT_THROW(parseFailOn("slower,"), UsageError);
}

TEST(GateRule, NoFalseAlarmsWithoutAChange) {
  // Forty gate decisions over 40 unchanged configs each: with nothing changed the correction
  // holds the chance that a decision flags anything (slower or faster included) at 5%, so about
  // 2 of 40 (at most 4 here: twice the rate, for the bootstrap's approximate p-values and the
  // draw); regressed and improved, which need the interval past the threshold too, about never.
  int decisions_flagged = 0, beyond = 0;
  for (int d = 0; d < 40; ++d) {
    const Simulated s = simulate(40, 100, 0.0, 1000 + static_cast<std::uint64_t>(d), 200);
    decisions_flagged += s.flagged() > 0 ? 1 : 0;
    beyond += s.regressed + s.improved;
  }
  EXPECT_LE(decisions_flagged, 4);
  EXPECT_LE(beyond, 1);
  // With frames enough for intervals tighter than half the band, no change reads as unchanged.
  const Simulated tight = simulate(40, 2000, 0.0, 77, 200);
  EXPECT_GE(tight.unchanged, 38);
  EXPECT_EQ(tight.regressed + tight.improved, 0);
}

TEST(GateRule, PowerAgainstTenAndFivePercent) {
  const Simulated ten = simulate(100, 400, 0.10, 7);
  EXPECT_GE(ten.regressed, 95) << "95% or more of a real 10% slowdown flagged";
  EXPECT_EQ(ten.unchanged + ten.improved, 0);
  // A 5% slowdown sits on the default threshold: flagged only when its interval clears 1.05,
  // inconclusive otherwise, never unchanged or improved.
  const Simulated five = simulate(100, 200, 0.05, 8);
  EXPECT_EQ(five.unchanged + five.improved, 0);
  EXPECT_EQ(five.regressed + five.slower + five.inconclusive, 100);
  const Simulated five_long = simulate(100, 2000, 0.05, 9, 200);
  EXPECT_EQ(five_long.unchanged + five_long.improved, 0);
  // Where the noise allows it (enough frames) and the threshold is set below the change, 5% is
  // caught nearly always.
  const Simulated five_caught = simulate(100, 2000, 0.05, 10, 200, 0.025);
  EXPECT_GE(five_caught.regressed, 95);
}

TEST(GateRule, RepetitionsBecomeTheUnitAndNormalisingCancelsDrift) {
  SplitMix64 rng(11);
  GateSettings s;
  // Three launches a run, each shifted by a launch effect of a few percent.
  std::vector<std::vector<double>> b, c, rb, rc;
  const double launch[] = {1.0, 1.04, 0.97};
  for (int k = 0; k < 3; ++k) {
    b.push_back(frames(5.0 * launch[k], 0.05, 100, rng));
    c.push_back(frames(5.0 * 1.2 * launch[2 - k], 0.05, 100, rng));  // the whole machine 20% slower
    rb.push_back(frames(2.0 * launch[k], 0.05, 100, rng));
    rc.push_back(frames(2.0 * 1.2 * launch[2 - k], 0.05, 100, rng));
  }
  const Clusters cb(b.begin(), b.end()), cc(c.begin(), c.end()), crb(rb.begin(), rb.end()), crc(rc.begin(), rc.end());
  const RatioEstimate raw = estimateRatio(cb, cc, nullptr, nullptr, s, 1);
  EXPECT_EQ(raw.unit, SamplingUnit::repetitions);
  EXPECT_NEAR(raw.ratio, 1.2, 0.05);
  const RatioEstimate frames_only = estimateRatio({cb.begin(), cb.begin() + 1}, cc, nullptr, nullptr, s, 1);
  EXPECT_EQ(frames_only.unit, SamplingUnit::frames) << "one launch in the base: frames are the unit";
  const RatioEstimate normalised = estimateRatio(cb, cc, &crb, &crc, s, 1);
  EXPECT_NEAR(normalised.ratio, 1.0, 0.03);
  EXPECT_LT(normalised.low, 1.0);
  EXPECT_GT(normalised.high, 1.0);
}

TEST(GateRule, BetweenRunSpreadStopsFalseAlarmsButNotAUniformChange) {
  // 40 configs whose medians each move by a run effect of about 6% between the runs (what
  // separate runs show here), with tight frames: frame-level intervals call many of them changed.
  SplitMix64 rng(21);
  GateSettings s;
  s.resamples = 300;
  const auto run_effect = [&] { return std::exp(0.06 * (frames(1.0, 1.0, 1, rng)[0] > 1 ? 1 : -1) *
                                                static_cast<double>(rng.below(1000)) / 1000.0); };
  const auto decide = [&](double shift, bool floor) {
    std::vector<std::vector<double>> b, c;
    std::vector<RatioEstimate> est;
    for (int i = 0; i < 40; ++i) {
      b.push_back(frames(3.0, 0.05, 400, rng));
      c.push_back(frames(3.0 * shift * run_effect(), 0.05, 400, rng));
      est.push_back(estimateRatio({std::span<const double>(b.back())}, {std::span<const double>(c.back())},
                                  nullptr, nullptr, s, static_cast<std::uint64_t>(i)));
    }
    const double tau = floor ? betweenRunSpread(est) : 0;
    for (auto& e : est) e = withSpread(e, tau, s.level);
    int regressed = 0, improved = 0;
    for (const Judged& j : judgeAll(est, s.alpha, s.threshold)) {
      regressed += j.verdict == Verdict::regressed, improved += j.verdict == Verdict::improved;
    }
    return std::pair{regressed, improved};
  };
  const auto [r0, i0] = decide(1.0, false);
  EXPECT_GT(r0 + i0, 0) << "without the floor, run effects read as changes";
  const auto [r1, i1] = decide(1.0, true);
  EXPECT_EQ(r1 + i1, 0) << "with it, nothing";
  const auto [r2, i2] = decide(1.25, true);
  EXPECT_GE(r2, 36) << "a change of every config alike is not absorbed by the spread";
  EXPECT_EQ(i2, 0);
  std::vector<RatioEstimate> few(5);
  EXPECT_EQ(betweenRunSpread(few), 0) << "too few configs to estimate it";
}

namespace {

// Launches as `texbench ab` records them: frames with their rounds, owned here.
struct SimLaunches {
  std::vector<std::vector<double>> ms;
  std::vector<std::vector<int>> rounds;
  Launches view() const {
    Launches out;
    for (std::size_t r = 0; r < ms.size(); ++r) out.push_back({ms[r], rounds[r]});
    return out;
  }
};

// One gate decision over runs measured by `texbench ab`: `configs` configs, each measured in
// pairs of launches that took turns, 20 rounds of 4 frames a launch. The machine changes speed
// as this one does: each round it runs at 1x or, a third of the time, 1.4x slower, the same for
// both sides' turns of that round. Each launch has its own launch effect of `launch_sd`; frames
// have CV 10%. The current side is slower by `shift`. With a target, pairs are added from `pairs`
// up to `max_pairs` until the paired interval is that narrow (texbench ab --target-ratio-ci).
Simulated simulatePaired(int configs, int pairs, double shift, double launch_sd, std::uint64_t seed,
                         double target = 0, int max_pairs = 0) {
  SplitMix64 rng(seed);
  const auto normal = [&] { return std::log(frames(1.0, 1.0, 1, rng)[0]) / std::sqrt(std::log(2.0)); };
  std::vector<RatioEstimate> est;
  for (int c = 0; c < configs; ++c) {
    const double ms = 2.0 + c % 7;
    SimLaunches b, cur;
    for (int r = 0; r < std::max(pairs, max_pairs); ++r) {
      const double lb = std::exp(launch_sd * normal()), lc = std::exp(launch_sd * normal());
      b.ms.emplace_back(), b.rounds.emplace_back(), cur.ms.emplace_back(), cur.rounds.emplace_back();
      for (int k = 0; k < 20; ++k) {
        const double speed = rng.below(3) == 0 ? 1.4 : 1.0;
        for (double x : frames(ms * speed * lb, 0.10, 4, rng)) b.ms.back().push_back(x), b.rounds.back().push_back(k);
        for (double x : frames(ms * (1 + shift) * speed * lc, 0.10, 4, rng))
          cur.ms.back().push_back(x), cur.rounds.back().push_back(k);
      }
      if (static_cast<int>(b.ms.size()) < pairs) continue;
      std::vector<double> d;
      for (std::size_t i = 0; i < b.ms.size(); ++i) d.push_back(pairLogRatio(b.view()[i], cur.view()[i]));
      if (target <= 0 || pairedInterval(d, 0.95).half <= target) break;
    }
    est.push_back(estimatePairedRatio(b.view(), cur.view(), nullptr, nullptr, 0.95));
  }
  Simulated out;
  for (const Judged& j : judgeAll(est, 0.05, 0.05)) out.add(j.verdict);
  return out;
}

// Launches without rounds (one value each), for the rule's arithmetic.
Launches plain(const std::vector<std::vector<double>>& v) {
  Launches out;
  for (const auto& x : v) out.push_back({x, {}});
  return out;
}

}  // namespace

TEST(GateRule, PairedRatioCancelsDriftAndFollowsTheT) {
  // Drift of 30% between pairs, the same on both sides of each: the ratio sees none of it.
  std::vector<std::vector<double>> b{{10, 10, 10}, {13, 13, 13}, {8, 8, 8}, {11, 11, 11}};
  std::vector<std::vector<double>> c{{11, 11, 11}, {14.3, 14.3, 14.3}, {8.8, 8.8, 8.8}, {12.1, 12.1, 12.1}};
  const Launches cb = plain(b), cc = plain(c);
  const RatioEstimate e = estimatePairedRatio(cb, cc, nullptr, nullptr, 0.95);
  EXPECT_EQ(e.unit, SamplingUnit::pairs);
  EXPECT_EQ(e.pairs, 4);
  EXPECT_NEAR(e.ratio, 1.1, 1e-12);
  EXPECT_NEAR(e.low, 1.1, 1e-9);
  EXPECT_NEAR(e.high, 1.1, 1e-9);
  EXPECT_LT(e.p_slower, 1e-12);
  // Log ratios +-1% about 5%: the interval is the t interval with 3 degrees of freedom.
  const std::vector<double> d{std::log(1.05) + 0.01, std::log(1.05) - 0.01, std::log(1.05) + 0.01,
                              std::log(1.05) - 0.01};
  std::vector<std::vector<double>> b2, c2;
  for (double x : d) b2.push_back({1.0}), c2.push_back({std::exp(x)});
  const RatioEstimate t = estimatePairedRatio(plain(b2), plain(c2), nullptr, nullptr, 0.95);
  const double half = 3.182446 * 0.0115470 / 2;  // t(0.975, 3) * sd / sqrt(4)
  EXPECT_NEAR(std::log(t.high) - std::log(1.05), half, 1e-5);
  EXPECT_NEAR(pairedInterval(d, 0.95).half, half, 1e-5);
  // From kMinPairsToTrim (8) pairs on, the outer 20% are trimmed: one launch caught by a 25%
  // slowdown of the machine moves neither the centre nor, much, the interval.
  const std::vector<double> clean{0.010, -0.010, 0.005, -0.005, 0.0, 0.002, -0.002, 0.008, -0.008, 0.001};
  std::vector<double> spoilt = clean;
  spoilt[3] = std::log(1.25);
  const PairedInterval pc = pairedInterval(clean, 0.95), ps = pairedInterval(spoilt, 0.95);
  EXPECT_EQ(ps.df, 5) << "10 pairs, 2 trimmed at each end";
  EXPECT_LT(std::abs(ps.centre), 0.005);
  EXPECT_LT(ps.half, 2 * pc.half);
  EXPECT_LT(ps.half, 0.02);
  // Below it, Student's paired t over all of them: five pairs keep 4 degrees of freedom, where
  // trimming one each side left Yuen's t 2 (t(0.975, 2) = 4.303 against t(0.975, 4) = 2.776).
  const std::vector<double> five{0.040, 0.050, 0.045, 0.035, 0.055};
  const PairedInterval p5 = pairedInterval(five, 0.95);
  EXPECT_EQ(p5.df, 4);
  EXPECT_NEAR(p5.centre, 0.045, 1e-12);
  EXPECT_NEAR(p5.half, 2.776445 * 0.0079057 / std::sqrt(5.0), 1e-5);  // sd 0.0079057
  EXPECT_EQ(pairedInterval(std::vector<double>(clean.begin(), clean.begin() + 8), 0.95).df, 5) << "8 pairs: 1 trimmed each end";
  // The reference's pairs are divided out pair by pair.
  const RatioEstimate n = estimatePairedRatio(cc, cc, &cb, &cc, 0.95);
  EXPECT_NEAR(n.ratio, 1 / 1.1, 1e-12);
  EXPECT_THROW(estimatePairedRatio({cb.begin(), cb.begin() + 3}, cc, nullptr, nullptr, 0.95), std::invalid_argument)
      << "pairs are matched by position: both sides need as many";
}

TEST(GateRule, RoundsPairTheTurnsOfTwoLaunches) {
  // The machine is 40% slower in rounds 1 and 2, for both sides' turns; current is 10% slower
  // throughout but drew more of its frames in the slow rounds. Round by round, the 10% shows;
  // the launches' medians would say 1.54.
  const std::vector<double> b{10, 10, 14, 14, 10, 10}, c{11, 15.4, 15.4, 15.4, 15.4, 11};
  const std::vector<int> rb{0, 0, 1, 2, 3, 3}, rc{0, 1, 1, 2, 2, 3};
  EXPECT_NEAR(std::exp(pairLogRatio({b, rb}, {c, rc})), 1.1, 1e-12);
  EXPECT_NEAR(std::exp(pairLogRatio({b, {}}, {c, {}})), 1.54, 1e-12) << "without rounds: the medians";
}

TEST(GateRule, PairsHoldFalseAlarmsAndCatchTenPercentThroughDrift) {
  // Twenty decisions over 26 configs (the quick suite), ten pairs each, the machine switching
  // between two speeds 40% apart, launch effects of 1.5%.
  int flagged = 0, decisions_flagged = 0;
  for (int d = 0; d < 20; ++d) {
    const Simulated s = simulatePaired(26, 10, 0.0, 0.015, 500 + static_cast<std::uint64_t>(d));
    flagged += s.flagged();
    decisions_flagged += s.flagged() > 0 ? 1 : 0;
  }
  EXPECT_LE(decisions_flagged, 1);
  EXPECT_LE(flagged, 1);
  const Simulated ten = simulatePaired(100, 10, 0.10, 0.015, 31);
  EXPECT_GE(ten.regressed, 95) << "95% or more of a real 10% slowdown flagged";
  EXPECT_EQ(ten.unchanged + ten.improved, 0);
  const Simulated five = simulatePaired(100, 10, 0.05, 0.015, 32);
  EXPECT_EQ(five.unchanged + five.improved + five.faster, 0) << "5%: flagged or inconclusive, never unchanged";
  // A change on the threshold clears it about half the time; "slower" says the rest is real too.
  EXPECT_GE(five.regressed + five.slower, 95) << "regressed " << five.regressed << ", slower " << five.slower;
  EXPECT_GE(five.slower, 20);
}

TEST(GateRule, AddingPairsToATargetKeepsItsCoverage) {
  // Launch effects of 2%: four pairs are too few for 10%; pairs are added until the interval is
  // +-2.5% (at most 16). Stopping on the interval's width, not on the ratio, keeps false alarms
  // away.
  const Simulated fixed = simulatePaired(100, 4, 0.10, 0.02, 41);
  const Simulated adaptive = simulatePaired(100, 4, 0.10, 0.02, 41, std::log1p(0.025), 16);
  EXPECT_LT(fixed.regressed, 90);
  EXPECT_GE(adaptive.regressed, 95);
  int flagged = 0;
  for (int d = 0; d < 20; ++d) {
    const Simulated s = simulatePaired(26, 4, 0.0, 0.02, 600 + static_cast<std::uint64_t>(d), std::log1p(0.025), 16);
    flagged += s.flagged();
  }
  EXPECT_LE(flagged, 1);
}

namespace {

ConfigResult result(const std::string& name, double ms, int n, std::uint64_t seed, const std::string& hash = "aa") {
  SplitMix64 rng(seed);
  ConfigResult r;
  r.spec.name = name;
  r.timing_source = "cpu-wall";
  r.cpu_ms = frames(ms, 0.05, n, rng);
  r.gpu_ms.assign(r.cpu_ms.size(), -1);
  r.image_hash = hash;
  summarise(r, 1);
  return r;
}

RunData run(const std::string& dir, std::vector<ConfigResult> results) {
  RunData d;
  d.dir = dir;
  d.meta = {{"renderer", "llvmpipe"}, {"version", "4.5 Mesa 22.3.6"}, {"backend", "egl"},
            {"width", 512}, {"height", 512}, {"schema", 1}};
  d.results = std::move(results);
  return d;
}

Verdict verdictOf(const Comparison& c, const std::string& name) {
  for (const auto& row : c.configs)
    if (row.name == name) return row.verdict;
  ADD_FAILURE() << name;
  return Verdict::failed;
}

}  // namespace

TEST(CompareRuns, VerdictsForEveryCase) {
  const RunData base = run("base", {result("a", 2, 300, 1), result("b", 3, 300, 2), result("gone", 1, 100, 3),
                                    result("broken", 1, 100, 4), result("drawn", 1, 300, 5, "aa")});
  ConfigResult broken;
  broken.spec.name = "broken";
  broken.status = Status::failed;
  broken.error = "link error";
  const RunData current = run("current", {result("a", 2, 300, 11), result("b", 3.6, 300, 12), result("fresh", 1, 100, 13),
                                          broken, result("drawn", 0.8, 300, 15, "bb")});
  ComparisonOptions frames_only;  // the rule on the frames alone (the drift allowance: below)
  frames_only.drift_cv = 0;
  const Comparison c = compareRuns(base, current, frames_only, {{"drawn", 21.5}});
  EXPECT_EQ(verdictOf(c, "a"), Verdict::unchanged);
  EXPECT_EQ(verdictOf(c, "b"), Verdict::regressed);
  EXPECT_EQ(verdictOf(c, "gone"), Verdict::missing);
  EXPECT_EQ(verdictOf(c, "fresh"), Verdict::added);
  EXPECT_EQ(verdictOf(c, "broken"), Verdict::failed);
  EXPECT_EQ(verdictOf(c, "drawn"), Verdict::image_changed) << "faster, but it draws something else";
  EXPECT_TRUE(c.failed());
  EXPECT_EQ(c.configs.front().name, "b") << "sorted by ratio, the slowest first";
  EXPECT_EQ(c.unit, SamplingUnit::frames);
  // The same runs without the slow, broken and changed configs pass.
  const RunData fine = run("fine", {result("a", 2, 300, 11)});
  EXPECT_FALSE(compareRuns(run("b", {result("a", 2, 300, 1)}), fine, frames_only, {}).failed());
}

TEST(GateRule, TheDriftAllowanceIsTheLogRatioOfTwoRunsMovingByTheCv) {
  // sqrt(2) ln(1.068) = 1.414214 x 0.065787 = 0.093037: one standard deviation of the log ratio
  // of two runs whose medians each move 6.8% (the between-run CV docs/gate.md measured).
  EXPECT_NEAR(driftAllowance(kDriftCv), 0.093037, 1e-6);
  EXPECT_NEAR(driftAllowance(0.10), std::sqrt(2.0) * std::log(1.1), 1e-12);
  EXPECT_EQ(driftAllowance(0), 0);
}

TEST(CompareRuns, SingleLaunchesOfFewConfigsCannotBackAVerdictBeyondTheDrift) {
  // Three configs, one launch each, 300 frames of 5% noise: the frames alone give intervals of
  // about +-0.6%, so a run made later and 7 to 10% apart by drift alone would be "regressed" and
  // "improved" (issue 18's three back-to-back runs). With the allowance (+-1.96 x 0.093 on the
  // log scale, +-20%) nothing is flagged; a change far beyond it (4x the pixels) still is.
  const RunData base = run("base", {result("p", 2, 300, 1), result("r", 3, 300, 2), result("n", 4, 300, 3)});
  const RunData later = run("later", {result("p", 2 * 1.08, 300, 11), result("r", 3 * 0.93, 300, 12),
                                      result("n", 4 * 1.10, 300, 13)});
  const Comparison c = compareRuns(base, later, {}, {});
  EXPECT_EQ(c.drift_widened, 3);
  EXPECT_NEAR(c.drift_allowance, 0.093037, 1e-6);
  for (const char* name : {"p", "r", "n"}) EXPECT_EQ(verdictOf(c, name), Verdict::inconclusive) << name;
  EXPECT_FALSE(c.failed());
  ComparisonOptions none;
  none.drift_cv = 0;
  const Comparison bare = compareRuns(base, later, none, {});
  EXPECT_EQ(bare.drift_widened, 0);
  EXPECT_EQ(verdictOf(bare, "n"), Verdict::regressed) << "the frames alone flag drift as a regression";
  EXPECT_EQ(verdictOf(bare, "r"), Verdict::improved);

  const RunData quadrupled = run("4x", {result("p", 2 * 3.2, 300, 21), result("r", 3 * 3.6, 300, 22),
                                        result("n", 4 * 3.9, 300, 23)});
  const Comparison big = compareRuns(base, quadrupled, {}, {});
  for (const char* name : {"p", "r", "n"}) EXPECT_EQ(verdictOf(big, name), Verdict::regressed) << name;
  EXPECT_TRUE(big.failed());
}

TEST(CompareRuns, WhereTheEvidenceShowsTheVariationItJudgesAsBefore) {
  const auto few = [](double factor, std::uint64_t seed) {
    return std::vector<ConfigResult>{result("p", 2 * factor, 300, seed), result("r", 3, 300, seed + 1),
                                     result("n", 4, 300, seed + 2)};
  };
  // A reference config: drift of the machine cancels in it, so no allowance.
  ComparisonOptions norm;
  norm.normalize_to = "r";
  const Comparison normalised = compareRuns(run("b", few(1, 1)), run("c", few(1.3, 11)), norm, {});
  EXPECT_EQ(normalised.drift_widened, 0);
  EXPECT_EQ(verdictOf(normalised, "p"), Verdict::regressed);
  // Enough configs to estimate the between-run spread: it, not the allowance, is added.
  std::vector<ConfigResult> eight_base, eight_current;
  for (int i = 0; i < 8; ++i) {
    const std::string name = "c" + std::to_string(i);
    eight_base.push_back(result(name, 2 + i, 300, 100 + static_cast<std::uint64_t>(i)));
    eight_current.push_back(result(name, (2 + i) * (i == 0 ? 1.3 : 1.0), 300, 200 + static_cast<std::uint64_t>(i)));
  }
  const Comparison many = compareRuns(run("b", eight_base), run("c", eight_current), {}, {});
  EXPECT_EQ(many.drift_widened, 0);
  EXPECT_EQ(verdictOf(many, "c0"), Verdict::regressed);
  // Repetitions on both sides: the intervals resample launches, which show the variation.
  const auto launches = [](const std::string& name, double ms, std::uint64_t seed) {
    std::vector<ConfigResult> reps;
    for (int r = 0; r < 3; ++r) reps.push_back(result(name, ms, 200, seed + static_cast<std::uint64_t>(r)));
    return combineRepetitions(reps, 1);
  };
  const Comparison reps = compareRuns(run("b", {launches("p", 2, 1)}), run("c", {launches("p", 2.02, 11)}), {}, {});
  EXPECT_EQ(reps.unit, SamplingUnit::repetitions);
  EXPECT_EQ(reps.drift_widened, 0);
}

TEST(CompareRuns, RefusesWhatCannotBeCompared) {
  const RunData base = run("base", {result("a", 2, 100, 1)});
  RunData other = run("other", {result("a", 2, 100, 2)});
  other.meta["width"] = 256;
  EXPECT_THROW(compareRuns(base, other, {}, {}), UsageError);
  ComparisonOptions allow;
  allow.allow_mismatch = true;
  const Comparison c = compareRuns(base, other, allow, {});
  ASSERT_EQ(c.mismatches.size(), 1u);
  EXPECT_NE(c.mismatches[0].find("width"), std::string::npos);
  RunData future = run("future", {result("a", 2, 100, 2)});
  future.meta["schema"] = 2;
  EXPECT_THROW(compareRuns(base, future, {}, {}), UsageError);
  ComparisonOptions norm;
  norm.normalize_to = "nope";
  EXPECT_THROW(compareRuns(base, run("c", {result("a", 2, 100, 3)}), norm, {}), UsageError);
}

TEST(CompareRuns, RunsOfOneAbArePairedAndNeedNoSpread) {
  // Three pairs of launches; the machine drifts by 20% between pairs, alike on both sides.
  const auto launches = [](double ms, std::uint64_t seed) {
    std::vector<ConfigResult> reps;
    const double drift[] = {1.0, 1.2, 0.9};
    for (int r = 0; r < 3; ++r) reps.push_back(result("x", ms * drift[r], 200, seed + static_cast<std::uint64_t>(r)));
    for (ConfigResult& r : reps) r.spec.name = "a";
    return combineRepetitions(reps, 1);
  };
  RunData base = run("base", {launches(2, 1)}), current = run("current", {launches(2.4, 11)});
  EXPECT_EQ(compareRuns(base, current, {}, {}).unit, SamplingUnit::repetitions) << "not from one ab: runs apart";
  base.meta["ab"] = {{"pair_id", "p1"}, {"side", "base"}};
  current.meta["ab"] = {{"pair_id", "p1"}, {"side", "current"}};
  const Comparison c = compareRuns(base, current, {}, {});
  EXPECT_EQ(c.unit, SamplingUnit::pairs);
  ASSERT_TRUE(c.configs.front().estimate);
  EXPECT_EQ(c.configs.front().estimate->unit, SamplingUnit::pairs);
  EXPECT_EQ(c.configs.front().estimate->pairs, 3);
  EXPECT_NEAR(c.configs.front().estimate->ratio, 1.2, 0.03);
  EXPECT_EQ(c.between_run_spread, 0);
  current.meta["ab"]["pair_id"] = "p2";
  EXPECT_EQ(compareRuns(base, current, {}, {}).unit, SamplingUnit::repetitions) << "two different ab runs are not pairs";
}

}  // namespace texbench
