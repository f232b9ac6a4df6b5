#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <vector>

#include "timing/statistics.hpp"

namespace texbench {
namespace {
const std::vector<double> kTen = {2, 4, 4, 4, 5, 5, 7, 9, 10, 50};
}

TEST(Median, OddEvenAndUnsorted) {
  EXPECT_DOUBLE_EQ(median(std::vector<double>{3, 1, 2}), 2.0);
  EXPECT_DOUBLE_EQ(median(std::vector<double>{4, 1, 3, 2}), 2.5);
  EXPECT_DOUBLE_EQ(median(std::vector<double>{5}), 5.0);
  EXPECT_DOUBLE_EQ(median(std::vector<double>{1, 1000, 2, 3, 4}), 3.0);  // robust to an outlier
}

TEST(Median, EmptyThrows) { EXPECT_THROW(median(std::vector<double>{}), std::invalid_argument); }

TEST(Statistics, KnownValues) {
  EXPECT_DOUBLE_EQ(mean(kTen), 10.0);
  EXPECT_DOUBLE_EQ(minimum(kTen), 2.0);
  EXPECT_DOUBLE_EQ(median(kTen), 5.0);
  // Python statistics.stdev of the ten: 14.2672897...
  EXPECT_NEAR(stddev(kTen), 14.2672897, 1e-6);
  EXPECT_NEAR(cv(kTen), 1.42672897, 1e-7);
  // numpy.percentile (linear): p5 2.9, p95 32.0, p99 46.4, p25 4, p75 8.5
  EXPECT_NEAR(percentile(kTen, 5), 2.9, 1e-12);
  EXPECT_NEAR(percentile(kTen, 95), 32.0, 1e-12);
  EXPECT_NEAR(percentile(kTen, 99), 46.4, 1e-12);
  EXPECT_NEAR(percentile(kTen, 0), 2.0, 1e-12);
  EXPECT_NEAR(percentile(kTen, 100), 50.0, 1e-12);
  // |x - 5| = 3 1 1 1 0 0 2 4 5 45: median 1.5
  EXPECT_DOUBLE_EQ(mad(kTen), 1.5);
  EXPECT_THROW(stddev(std::vector<double>{1}), std::invalid_argument);
}

TEST(Statistics, TukeyFences) {
  // q1 4, q3 8.5, IQR 4.5: mild above 15.25, extreme above 22: the 50 is extreme.
  const Outliers o = tukeyOutliers(kTen);
  EXPECT_EQ(o.high_extreme, 1);
  EXPECT_EQ(o.high_mild, 0);
  EXPECT_EQ(o.total(), 1);
  EXPECT_EQ(tukeyOutliers(std::vector<double>{1, 2, 3, 4, 5}).total(), 0);
}

TEST(Bootstrap, IsSeededAndCoversTheMedian) {
  std::vector<double> s;
  SplitMix64 rng(7);
  for (int i = 0; i < 400; ++i) s.push_back(10.0 + static_cast<double>(rng.below(1000)) / 1000.0);
  const Interval a = bootstrapMedianCi(s, 0.95, 2000, 42), b = bootstrapMedianCi(s, 0.95, 2000, 42);
  EXPECT_EQ(a.low, b.low);
  EXPECT_EQ(a.high, b.high);
  EXPECT_LE(a.low, median(s));
  EXPECT_GE(a.high, median(s));
  // Uniform on [10, 11): the median's standard error is about 0.025; a 95% interval ~0.1 wide.
  EXPECT_GT(a.high - a.low, 0.02);
  EXPECT_LT(a.high - a.low, 0.2);
}

TEST(Bootstrap, CoverageOfTheTrueMedianIsNearTheLevel) {
  // Exponential samples (median ln 2): over 200 seeded experiments the 95% interval should hold
  // the true median about 95% of the time; percentile bootstraps run a little low at n = 60.
  SplitMix64 rng(123);
  int covered = 0;
  for (int e = 0; e < 200; ++e) {
    std::vector<double> s;
    for (int i = 0; i < 60; ++i) s.push_back(-std::log(1.0 - static_cast<double>(rng.next() >> 11) * 0x1.0p-53));
    const Interval ci = bootstrapMedianCi(s, 0.95, 1000, static_cast<std::uint64_t>(e));
    covered += (ci.low <= std::log(2.0) && std::log(2.0) <= ci.high) ? 1 : 0;
  }
  EXPECT_GE(covered, 176);  // >= 88%
  EXPECT_LE(covered, 200);
}

TEST(Bootstrap, RatioOfMedians) {
  std::vector<double> a, b;
  SplitMix64 rng(9);
  for (int i = 0; i < 300; ++i) {
    const double noise = static_cast<double>(rng.below(1000)) / 10000.0;
    a.push_back(2.0 + noise);
    b.push_back(2.4 + noise * 1.2);
  }
  const Interval r = bootstrapRatioCi(a, b, 0.95, 2000, 1);
  EXPECT_LT(r.low, 1.2);
  EXPECT_GT(r.high, 1.2);
  EXPECT_LT(r.high - r.low, 0.02);
}

TEST(ClusteredBootstrap, WidensWithBetweenLaunchSpreadAndPairsRatios) {
  // Five launches whose medians differ by up to 8% (a launch-level effect), each with tight
  // frames: the frame-level interval misses the spread, the clustered one holds it.
  SplitMix64 rng(5);
  const double offsets[] = {1.00, 1.08, 0.97, 1.03, 1.01};
  std::vector<std::vector<double>> a(5), b(5);
  std::vector<double> pooled;
  for (int k = 0; k < 5; ++k) {
    for (int i = 0; i < 200; ++i) {
      const double noise = 1 + static_cast<double>(rng.below(1000)) / 100000.0;  // 1% frame noise
      a[static_cast<std::size_t>(k)].push_back(10 * offsets[k] * noise);
      b[static_cast<std::size_t>(k)].push_back(15 * offsets[k] * noise);  // the same launch effect
      pooled.push_back(10 * offsets[k] * noise);
    }
  }
  const std::vector<std::span<const double>> ca(a.begin(), a.end()), cb(b.begin(), b.end());
  const Interval flat = bootstrapMedianCi(pooled, 0.95, 1000, 3);
  const Interval clustered = clusteredMedianCi(ca, 0.95, 1000, 3);
  EXPECT_GT(clustered.high - clustered.low, 3 * (flat.high - flat.low));
  EXPECT_LE(clustered.low, median(pooled));
  EXPECT_GE(clustered.high, median(pooled));
  EXPECT_EQ(clusteredMedianCi(ca, 0.95, 1000, 3).low, clustered.low) << "seeded";
  // Paired by launch, the launch effect cancels: the ratio's interval is tight around 1.5.
  const Interval ratio = clusteredRatioCi(ca, cb, 0.95, 1000, 3);
  EXPECT_LT(ratio.low, 1.5 + 1e-9);
  EXPECT_GT(ratio.high, 1.5 - 1e-9);
  EXPECT_LT(ratio.high - ratio.low, 0.03);
  // One cluster: the frame-level bootstrap's width.
  const std::vector<std::span<const double>> one{std::span<const double>(pooled)};
  const Interval single = clusteredMedianCi(one, 0.95, 1000, 3);
  EXPECT_NEAR(single.high - single.low, flat.high - flat.low, 0.5 * (flat.high - flat.low));
  EXPECT_THROW(clusteredMedianCi({}, 0.95, 10, 1), std::invalid_argument);
  EXPECT_THROW(clusteredRatioCi(ca, {cb.begin(), cb.begin() + 2}, 0.95, 10, 1), std::invalid_argument);
}

TEST(SplitHalf, StableOnlyWhenBothHalvesAgree) {
  std::vector<double> warming = {9, 8, 7, 6, 5, 5, 5, 5};
  EXPECT_FALSE(splitHalfStable(warming, 8, 0.02));
  std::vector<double> settled = {9, 8, 5, 5.01, 4.99, 5, 5.02, 5, 4.98, 5};
  EXPECT_TRUE(splitHalfStable(settled, 8, 0.02));
  EXPECT_FALSE(splitHalfStable(settled, 20, 0.02));  // not enough samples yet
  // A window of 2 compares the last two samples: 5.02 against 5 is stable at 2%, 9 against 8
  // is not; below 2 there are no halves to compare.
  EXPECT_TRUE(splitHalfStable(std::vector<double>{9, 5.02, 5}, 2, 0.02));
  EXPECT_FALSE(splitHalfStable(std::vector<double>{9, 8}, 2, 0.02));
  EXPECT_FALSE(splitHalfStable(settled, 1, 0.5));
}

}  // namespace texbench

namespace texbench {

TEST(KendallTauB, KnownValues) {
  // x = 1..5, y = 3 4 1 2 5: of the 10 pairs, 6 concordant and 4 discordant: (6 - 4) / 10.
  EXPECT_DOUBLE_EQ(kendallTauB(std::vector<double>{1, 2, 3, 4, 5}, std::vector<double>{3, 4, 1, 2, 5}), 0.2);
  // Reversed order: every pair discordant.
  EXPECT_DOUBLE_EQ(kendallTauB(std::vector<double>{1, 2, 3, 4}, std::vector<double>{4, 3, 2, 1}), -1.0);
  // Same order under any monotone map: +1.
  EXPECT_DOUBLE_EQ(kendallTauB(std::vector<double>{0.1, 5, 30}, std::vector<double>{2, 3, 1000}), 1.0);
}

TEST(KendallTauB, TiesAreLeftOutOfBothCountAndScale) {
  // x = 1 2 2 3, y = 1 3 2 2: 3 concordant, 1 discordant, one tie in x, one in y, n0 = 6:
  // (3 - 1) / sqrt(5 * 5) = 0.4 (scipy.stats.kendalltau gives the same).
  EXPECT_DOUBLE_EQ(kendallTauB(std::vector<double>{1, 2, 2, 3}, std::vector<double>{1, 3, 2, 2}), 0.4);
  EXPECT_TRUE(std::isnan(kendallTauB(std::vector<double>{1, 1, 1}, std::vector<double>{1, 2, 3})));
}

TEST(KendallTauB, TooFewOrUnequalThrows) {
  EXPECT_THROW(kendallTauB(std::vector<double>{1}, std::vector<double>{1}), std::invalid_argument);
  EXPECT_THROW(kendallTauB(std::vector<double>{1, 2}, std::vector<double>{1}), std::invalid_argument);
}

TEST(FitLine, KnownValues) {
  // Exactly on y = 1 + 2x: that line, R^2 = 1.
  const LineFit exact = fitLine(std::vector<double>{1, 2, 3, 4}, std::vector<double>{3, 5, 7, 9});
  EXPECT_DOUBLE_EQ(exact.slope, 2.0);
  EXPECT_DOUBLE_EQ(exact.intercept, 1.0);
  EXPECT_DOUBLE_EQ(exact.r2, 1.0);
  // x = 0 1 2, y = 1 2 4: Sxx = 2, Sxy = 3, Syy = 42/9; slope 1.5, intercept 7/3 - 1.5,
  // residual 42/9 - 4.5 = 1/6, R^2 = 1 - (1/6)/(42/9) = 27/28 (numpy.polyfit agrees).
  const LineFit f = fitLine(std::vector<double>{0, 1, 2}, std::vector<double>{1, 2, 4});
  EXPECT_DOUBLE_EQ(f.slope, 1.5);
  EXPECT_NEAR(f.intercept, 7.0 / 3.0 - 1.5, 1e-12);
  EXPECT_NEAR(f.r2, 27.0 / 28.0, 1e-12);
  // A flat line is fitted exactly.
  EXPECT_DOUBLE_EQ(fitLine(std::vector<double>{1, 2, 3}, std::vector<double>{5, 5, 5}).r2, 1.0);
}

TEST(FitLine, TooFewUnequalOrConstantXThrows) {
  EXPECT_THROW(fitLine(std::vector<double>{1}, std::vector<double>{1}), std::invalid_argument);
  EXPECT_THROW(fitLine(std::vector<double>{1, 2}, std::vector<double>{1}), std::invalid_argument);
  EXPECT_THROW(fitLine(std::vector<double>{2, 2, 2}, std::vector<double>{1, 2, 3}), std::invalid_argument);
}

}  // namespace texbench
