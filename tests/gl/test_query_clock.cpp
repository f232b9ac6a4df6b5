// The query clock on a renderer whose GL_TIME_ELAPSED measures the rendering: Mesa's softpipe
// through OSMesa, the one such renderer on a machine without a GPU. What a GPU run relies on is
// checked here: the trust check's verdict, and the frame clock giving each frame its own time.
#include <gtest/gtest.h>

#include <vector>

#include "gl/gl.hpp"
#include "gl/handles.hpp"
#include "gl/offscreen_target.hpp"
#include "gl/program.hpp"
#include "timing/frame_clock.hpp"
#include "timing/timer_calibration.hpp"

namespace texbench::testing {
namespace {

class SoftpipeTest : public ::testing::Test {
 protected:
  void SetUp() override {
    ContextRequest request;
    request.backend = Backend::osmesa;
    request.driver = GalliumDriver::softpipe;
    request.debug = true;
    context_ = createContext(request);
    caps_ = queryCapabilities(*context_);
  }
  void TearDown() override {
    if (context_ && !HasFailure()) context_->check("test teardown");
  }
  std::unique_ptr<Context> context_;
  GlCapabilities caps_;
};

}  // namespace

TEST_F(SoftpipeTest, IsSoftpipeAndItsQueriesAreTrusted) {
  EXPECT_EQ(caps_.renderer, "softpipe");
  EXPECT_EQ(caps_.context_version, (GlVersion{3, 3}));
  ASSERT_GT(caps_.timer_query_bits, 0);
  const TimerTrust t = judgeTimerTrust(runTimerCalibration(*context_, caps_), caps_.timer_query_bits);
  EXPECT_TRUE(t.trusted) << t.reason;
  EXPECT_EQ(t.source, TimingSource::gpu_query);
  EXPECT_GE(t.ratio, kMinAgreement) << t.reason;
  EXPECT_LE(t.ratio, kMaxAgreement) << t.reason;
}

TEST_F(SoftpipeTest, TheFrameClockGivesEachFrameItsOwnGpuTime) {
  // Frames alternate between a heavy and a light workload (the ALU loop at 600 and 6
  // iterations), so a reading handed to the wrong frame shows at once: a heavy frame would get
  // a light frame's time. No reading may exceed the wall time around it.
  OffscreenTarget target({48, 48, 0}, caps_);
  const CalibrationWorkload workload = bindCalibrationWorkload();
  const GLint iterations = workload.iterations_location;

  constexpr std::size_t kFrames = 14;
  std::vector<FrameTime> t(kFrames);
  const FrameClock clock(true);
  ASSERT_TRUE(clock.timesGpu());
  for (std::size_t i = 0; i < kFrames; ++i) {
    t[i] = clock.time([&] {
      glUniform1i(iterations, i % 2 == 0 ? 600 : 6);
      glDrawArrays(GL_TRIANGLES, 0, 3);
    });
  }
  for (std::size_t i = 0; i < kFrames; ++i) {
    ASSERT_GE(t[i].gpu_ms, 0) << "frame " << i << " got no query reading";
    EXPECT_LE(t[i].gpu_ms, t[i].cpu_ms) << "frame " << i << ": the query read more than the wall clock around it";
  }
  for (std::size_t i = 0; i + 1 < kFrames; i += 2) {
    // 100x the loop: the heavy frame's query must read several times the light one's.
    EXPECT_GT(t[i].gpu_ms, 5 * t[i + 1].gpu_ms) << "frames " << i << " and " << i + 1 << ": readings swapped or lost";
  }
  context_->check("frame clock");
}

TEST_F(SoftpipeTest, AFrameClockWithoutQueriesReportsNoGpuTime) {
  OffscreenTarget target({16, 16, 0}, caps_);
  const CalibrationWorkload workload = bindCalibrationWorkload();
  glUniform1i(workload.iterations_location, 4);
  const FrameClock clock(false);
  EXPECT_FALSE(clock.timesGpu());
  const FrameTime t = clock.time([] { glDrawArrays(GL_TRIANGLES, 0, 3); });
  EXPECT_EQ(t.gpu_ms, -1);
  EXPECT_GT(t.cpu_ms, 0);
}

}  // namespace texbench::testing
