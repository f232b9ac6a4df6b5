#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "history/change_points.hpp"
#include "timing/distributions.hpp"
#include "timing/statistics.hpp"

namespace texbench {
namespace {

// Seeded normal noise (Box-Muller over SplitMix64): series that are the same in every run.
class Noise {
 public:
  explicit Noise(std::uint64_t seed) : rng_(seed) {}
  double normal() {
    const double u1 = (static_cast<double>(rng_.next() >> 11) + 0.5) / 9007199254740992.0;
    const double u2 = (static_cast<double>(rng_.next() >> 11) + 0.5) / 9007199254740992.0;
    return std::sqrt(-2 * std::log(u1)) * std::cos(6.283185307179586 * u2);
  }

 private:
  SplitMix64 rng_;
};

// Levels of ratio `level` with run-to-run noise `sd` (log units) and each point's own interval
// claiming `se`: what a history of real runs looks like (the runs' intervals are of their frames,
// narrower than how far the next run lands).
void append(std::vector<LevelPoint>& out, int n, double level, double sd, double se, Noise& noise) {
  for (int i = 0; i < n; ++i) out.push_back({std::log(level) + sd * noise.normal(), se});
}

}  // namespace

TEST(ChangePoints, TheTestOfOneSplitGivesScipysP) {
  // y = {0, .1, -.1 | 1, 1.1, .9}, no intervals: scatter about the sides' means 0.04 over 4
  // degrees of freedom, so every point weighs 1/0.01; each side's error sqrt(1/300); the
  // difference 1 over sqrt(2/300): t = 12.247, and scipy.stats.t.cdf(-12.247, 4) * 2 =
  // 2.5521674944e-4; the ratio's interval exp(1 -+ 2.7764451 * 0.0816497).
  const std::vector<LevelPoint> p = {{0, 0}, {0.1, 0}, {-0.1, 0}, {1, 0}, {1.1, 0}, {0.9, 0}};
  const ChangePoint c = testSplit(p, 0, 3, 6);
  EXPECT_NEAR(c.p_value, 2.5521674944e-4, 1e-9);
  // Found by the search, the same split's p is that times the 4 splits it chose among (2|4, 3|3,
  // 4|2, and 5|1, the newest alone).
  const std::vector<ChangePoint> found = findChangePoints(p, {.p_value = 0.01, .min_change = 0.02});
  ASSERT_EQ(found.size(), 1u);
  EXPECT_EQ(found[0].index, 3u);
  EXPECT_NEAR(found[0].p_value, 4 * 2.5521674944e-4, 1e-8);
  EXPECT_NEAR(found[0].p_test, 2.5521674944e-4, 1e-9);
  EXPECT_NEAR(c.before.mean, 0, 1e-12);
  EXPECT_NEAR(c.after.mean, 1, 1e-12);
  EXPECT_NEAR(c.before.se, std::sqrt(1.0 / 300), 1e-9);
  EXPECT_EQ(c.df, 4);
  EXPECT_NEAR(c.ratio, std::exp(1.0), 1e-9);
  EXPECT_NEAR(c.ratio_low, std::exp(1 - 2.7764451052 * std::sqrt(2.0 / 300)), 1e-7);
  EXPECT_NEAR(c.ratio_high, std::exp(1 + 2.7764451052 * std::sqrt(2.0 / 300)), 1e-7);
}

TEST(ChangePoints, AWideIntervalWeighsAPointLess) {
  // The same split with the right side's third point off by 0.5: claimed tight it drags that
  // side's mean; claimed wide (se 1) it barely moves it.
  std::vector<LevelPoint> p = {{0, 0.01}, {0.01, 0.01}, {-0.01, 0.01}, {1, 0.01}, {1.01, 0.01}, {1.5, 0.01}};
  const double tight = testSplit(p, 0, 3, 6).after.mean;
  p[5].se = 1;
  const double wide = testSplit(p, 0, 3, 6).after.mean;
  EXPECT_GT(tight, 1.1);
  EXPECT_LT(wide, tight);
  EXPECT_LT(std::abs(wide - 1.005), std::abs(tight - 1.005));
}

TEST(ChangePoints, AStepIsFoundWhereItIsWithItsRatio) {
  Noise noise(7);
  std::vector<LevelPoint> p;
  append(p, 12, 1.0, 0.02, 0.005, noise);
  append(p, 12, 1.3, 0.02, 0.005, noise);
  const std::vector<ChangePoint> c = findChangePoints(p, {});
  ASSERT_EQ(c.size(), 1u);
  EXPECT_EQ(c[0].index, 12u);
  EXPECT_TRUE(c[0].reported);
  EXPECT_LT(c[0].p_value, 1e-6);
  EXPECT_LT(c[0].ratio_low, 1.3);
  EXPECT_GT(c[0].ratio_high, 1.3);
  EXPECT_EQ(c[0].before.n, 12);
  EXPECT_EQ(c[0].after.n, 12);
}

TEST(ChangePoints, TwoStepsAreTwoChangesEachJudgedBetweenItsNeighbours) {
  Noise noise(11);
  std::vector<LevelPoint> p;
  append(p, 10, 1.0, 0.01, 0.005, noise);
  append(p, 10, 1.25, 0.01, 0.005, noise);
  append(p, 10, 0.9, 0.01, 0.005, noise);
  const std::vector<ChangePoint> c = findChangePoints(p, {});
  ASSERT_EQ(c.size(), 2u);
  EXPECT_EQ(c[0].index, 10u);
  EXPECT_EQ(c[1].index, 20u);
  EXPECT_NEAR(c[0].ratio, 1.25, 0.02);
  EXPECT_NEAR(c[1].ratio, 0.9 / 1.25, 0.02);
  EXPECT_EQ(c[1].before.n, 10);  // the middle segment only, not everything before
}

TEST(ChangePoints, TheNewestPointAloneCanBeTheChange) {
  // What a CI job asks after every merge: is the commit just measured slower?
  Noise noise(3);
  std::vector<LevelPoint> p;
  append(p, 19, 1.0, 0.01, 0.004, noise);
  append(p, 1, 1.15, 0.0, 0.004, noise);
  const std::vector<ChangePoint> c = findChangePoints(p, {});
  ASSERT_EQ(c.size(), 1u);
  EXPECT_EQ(c[0].index, 19u);
  EXPECT_EQ(c[0].after.n, 1);
  EXPECT_NEAR(c[0].ratio, 1.15, 0.02);
}

TEST(ChangePoints, OneRunFarOffIsNoChangeExceptAtTheNewestCommit) {
  // One run 35% off (a burst of load while it ran), at the first commit, in the middle, at the
  // newest: only the newest can be a change, since a commit just measured is what CI asks about.
  for (const std::size_t at : {std::size_t{0}, std::size_t{9}}) {
    Noise noise(13);
    std::vector<LevelPoint> p;
    append(p, 20, 1.0, 0.01, 0.004, noise);
    p[at].y += std::log(1.35);
    EXPECT_TRUE(findChangePoints(p, {}).empty()) << "one run off at " << at;
  }
  Noise noise(13);
  std::vector<LevelPoint> p;
  append(p, 20, 1.0, 0.01, 0.004, noise);
  p[19].y += std::log(1.35);
  const std::vector<ChangePoint> c = findChangePoints(p, {});
  ASSERT_EQ(c.size(), 1u);
  EXPECT_EQ(c[0].index, 19u);
}

TEST(ChangePoints, ASignificantStepBelowMinChangeBoundsButIsNotReported) {
  Noise noise(5);
  std::vector<LevelPoint> p;
  append(p, 15, 1.0, 0.001, 0.0005, noise);
  append(p, 15, 1.01, 0.001, 0.0005, noise);
  const std::vector<ChangePoint> c = findChangePoints(p, {.p_value = 0.001, .min_change = 0.02});
  ASSERT_EQ(c.size(), 1u);
  EXPECT_FALSE(c[0].reported);
  const std::vector<ChangePoint> c1 = findChangePoints(p, {.p_value = 0.001, .min_change = 0.005});
  ASSERT_EQ(c1.size(), 1u);
  EXPECT_TRUE(c1[0].reported);
}

TEST(ChangePoints, ANoisyOutlierClaimedNoisyIsNoChange) {
  Noise noise(9);
  std::vector<LevelPoint> p;
  append(p, 20, 1.0, 0.01, 0.005, noise);
  p[10] = {std::log(1.4), 0.5};  // one run far off, and it says its interval is wide
  EXPECT_TRUE(findChangePoints(p, {}).empty());
}

TEST(ChangePoints, AAHistoriesFlagAlmostNothing) {
  // 400 histories of 20 points with nothing changed, run-to-run noise 2% and intervals that
  // claim 0.5%. The t-test alone at the best split flags 1.6% of such series at p < 0.001 (the
  // best of 19 splits tested as if it were the only one); with the search's Bonferroni bound,
  // none of these 400 (1 in 1000 series of 12 points; docs/history.md).
  int reported = 0;
  for (std::uint64_t seed = 1; seed <= 400; ++seed) {
    Noise noise(seed);
    std::vector<LevelPoint> p;
    append(p, 20, 1.0, 0.02, 0.005, noise);
    for (const ChangePoint& c : findChangePoints(p, {})) reported += c.reported;
  }
  EXPECT_EQ(reported, 0) << "of 400 A/A histories";
}

TEST(ChangePoints, FewerThanThreePointsHaveNoChange) {
  EXPECT_TRUE(findChangePoints(std::vector<LevelPoint>{}, {}).empty());
  EXPECT_TRUE(findChangePoints(std::vector<LevelPoint>{{0, 0}, {1, 0}}, {}).empty());
  EXPECT_EQ(testSplit(std::vector<LevelPoint>{{0, 0}, {1, 0}}, 0, 1, 2).p_value, 1);
}

TEST(ChangePoints, IdenticalPointsWithoutIntervalsHaveNoChange) {
  const std::vector<LevelPoint> p(10, LevelPoint{0.5, 0});
  EXPECT_TRUE(findChangePoints(p, {}).empty());
}

}  // namespace texbench
