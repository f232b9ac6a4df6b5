#include <gtest/gtest.h>

#include "gl_fixture.hpp"
#include "timing/timer_calibration.hpp"

namespace texbench::testing {

using TimerCalibrationTest = GlTest;

TEST_P(TimerCalibrationTest, GrowsTheWorkloadAndTimesEveryFrameBothWays) {
  // A target no frame reaches: the workload grows until the iteration cap, whatever the
  // machine's speed or load (no assertion on the clock).
  CalibrationSpec spec;
  spec.width = 64;
  spec.height = 64;
  spec.target_ms = 1e9;
  spec.max_iterations = 512;
  spec.timed_frames = 5;
  const TimerSamples s = runTimerCalibration(*context_, caps_, spec);
  ASSERT_EQ(s.wall_ms.size(), 5u);
  ASSERT_EQ(s.gpu_ms.size(), 5u);  // llvmpipe has a 64-bit counter
  EXPECT_EQ(s.iterations, 512);
  EXPECT_EQ(s.width, 64);
  for (double w : s.wall_ms) EXPECT_GT(w, 0.0);
}

TEST_P(TimerCalibrationTest, LlvmpipeQueriesAreJudgedUntrusted) {
  // The platform fact texbench exists to handle: llvmpipe's GL_TIME_ELAPSED misses the
  // rasteriser threads. The default workload (several ms a frame) shows it every time.
  ASSERT_NE(caps_.renderer.find("llvmpipe"), std::string::npos);
  const TimerTrust t = judgeTimerTrust(runTimerCalibration(*context_, caps_), caps_.timer_query_bits);
  EXPECT_FALSE(t.trusted) << t.reason;
  EXPECT_EQ(t.source, TimingSource::cpu_wall);
  EXPECT_LT(t.ratio, kMinAgreement) << t.reason;
}

TEXBENCH_GL_TEST_SUITE(TimerCalibrationTest);

}  // namespace texbench::testing
