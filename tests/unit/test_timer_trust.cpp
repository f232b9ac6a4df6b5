#include <gtest/gtest.h>

#include "timing/timer_trust.hpp"

namespace texbench {
namespace {
TimerSamples samples(std::vector<double> wall, std::vector<double> gpu) {
  TimerSamples s;
  s.wall_ms = std::move(wall);
  s.gpu_ms = std::move(gpu);
  return s;
}
}  // namespace

TEST(TimerTrust, AgreeingClocksAreTrusted) {
  // A GPU: the query reads the frame less the submission latency.
  const TimerTrust t = judgeTimerTrust(samples({6.1, 6.0, 6.2}, {5.9, 5.8, 6.0}), 64);
  EXPECT_TRUE(t.trusted);
  EXPECT_EQ(t.source, TimingSource::gpu_query);
  EXPECT_NEAR(t.ratio, 5.9 / 6.1, 1e-9);
  EXPECT_NE(t.reason.find("agree"), std::string::npos);
}

TEST(TimerTrust, LlvmpipeLikeShortfallIsNotTrusted) {
  // The platform notes' figures: 30.5 ms of wall time, 1.4 to 1.9 ms from the query.
  const TimerTrust t = judgeTimerTrust(samples({30.5, 30.4, 30.9}, {1.4, 1.9, 1.6}), 64);
  EXPECT_FALSE(t.trusted);
  EXPECT_EQ(t.source, TimingSource::cpu_wall);
  EXPECT_NEAR(t.gpu_median_ms, 1.6, 1e-9);
  EXPECT_NEAR(t.wall_median_ms, 30.5, 1e-9);
  EXPECT_NE(t.reason.find("disagree"), std::string::npos);
}

TEST(TimerTrust, QueryLongerThanWallIsNotTrusted) {
  // The first-query garbage the platform notes saw (358230 ms) must never pass.
  EXPECT_FALSE(judgeTimerTrust(samples({6.0, 6.0, 6.0}, {358230, 358230, 358230}), 64).trusted);
  EXPECT_FALSE(judgeTimerTrust(samples({6.0}, {6.0 * (kMaxAgreement + 0.01)}), 64).trusted);
}

TEST(TimerTrust, BandEdgesAreInclusive) {
  EXPECT_TRUE(judgeTimerTrust(samples({10.0}, {10.0 * kMinAgreement}), 64).trusted);
  EXPECT_FALSE(judgeTimerTrust(samples({10.0}, {10.0 * kMinAgreement - 0.01}), 64).trusted);
}

TEST(TimerTrust, NoCounterMeansWallTime) {
  const TimerTrust t = judgeTimerTrust(samples({5.0, 5.0}, {}), 0);
  EXPECT_FALSE(t.trusted);
  EXPECT_EQ(t.source, TimingSource::cpu_wall);
  EXPECT_DOUBLE_EQ(t.wall_median_ms, 5.0);
  EXPECT_EQ(timingSourceName(t.source), "cpu-wall");
  EXPECT_EQ(timingSourceName(TimingSource::gpu_query), "gpu-query");
}

}  // namespace texbench
