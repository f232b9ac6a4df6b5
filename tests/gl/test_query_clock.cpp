// The query clock on a renderer whose GL_TIME_ELAPSED measures the rendering: Mesa's softpipe
// through OSMesa, the one such renderer on a machine without a GPU. What a GPU run relies on is
// checked here: the trust check's verdict, and the lagged ring giving each frame its own time.
#include <gtest/gtest.h>

#include <vector>

#include "gl/gl.hpp"
#include "gl/handles.hpp"
#include "gl/offscreen_target.hpp"
#include "gl/program.hpp"
#include "timing/frame_timer.hpp"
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

TEST_F(SoftpipeTest, TheQueryRingGivesEachFrameItsOwnTimeSeveralFramesLate) {
  // Frames alternate between a heavy and a light workload (the ALU loop at 600 and 6
  // iterations), so a reading handed to the wrong frame shows at once: a heavy frame would get
  // a light frame's time. Each reading must also come late (the point of the ring: reading a
  // query right after its frame would wait for the GPU) and never exceed the frame's wall time.
  OffscreenTarget target({48, 48, 0}, caps_);
  const CalibrationWorkload workload = bindCalibrationWorkload();
  const GLint iterations = workload.iterations_location;

  constexpr std::size_t kFrames = 14;
  std::vector<double> wall(kFrames, -1), gpu(kFrames, -1);
  std::vector<std::size_t> delivered_at(kFrames, 0);
  std::size_t drawn = 0;
  FrameTimer timer(true);
  const auto late = [&](std::size_t frame, double ms) {
    ASSERT_LT(frame, kFrames);
    EXPECT_LT(gpu[frame], 0) << "frame " << frame << " read twice";
    gpu[frame] = ms;
    delivered_at[frame] = drawn;
  };
  for (std::size_t i = 0; i < kFrames; ++i) {
    wall[i] = timer.frame([&] {
      glUniform1i(iterations, i % 2 == 0 ? 600 : 6);
      glDrawArrays(GL_TRIANGLES, 0, 3);
    }, late);
    ++drawn;
  }
  timer.drain(late);

  for (std::size_t i = 0; i < kFrames; ++i) {
    ASSERT_GE(gpu[i], 0) << "frame " << i << " never got its query read";
    EXPECT_LE(gpu[i], wall[i]) << "frame " << i << ": the query read more than the wall clock around it";
    if (i + 4 <= kFrames) EXPECT_GE(delivered_at[i], i + 3) << "frame " << i << " was read too early";
  }
  for (std::size_t i = 0; i + 1 < kFrames; i += 2) {
    // 100x the loop: the heavy frame's query must read several times the light one's.
    EXPECT_GT(gpu[i], 5 * gpu[i + 1]) << "frames " << i << " and " << i + 1 << ": readings swapped or lost";
  }
  context_->check("query ring");
}

}  // namespace texbench::testing
