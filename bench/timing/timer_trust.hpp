#pragma once
// Whether GL_TIME_ELAPSED measures rendering on this driver. On a GPU it does; on llvmpipe the
// rasteriser threads run after the query closes, so it reads a few percent of the frame (see
// docs/timing.md). Decided by timing one workload both ways.
#include <string>
#include <string_view>
#include <vector>

namespace texbench {

enum class TimingSource { cpu_wall, gpu_query };
std::string_view timingSourceName(TimingSource source);  // "cpu-wall" or "gpu-query"
TimingSource parseTimingSource(std::string_view name);   // the inverse; UsageError otherwise

// Frames of one fixed workload, each timed by GL_TIME_ELAPSED and by wall time around a frame
// ending in glFinish. Warm-up frames are already dropped.
struct TimerSamples {
  std::vector<double> wall_ms;
  std::vector<double> gpu_ms;  // empty when the driver has no timer queries
  int iterations = 0;          // fragment loop length the workload settled on
  int width = 0;
  int height = 0;
};

struct TimerTrust {
  bool trusted = false;
  TimingSource source = TimingSource::cpu_wall;
  double wall_median_ms = 0;
  double gpu_median_ms = 0;
  double ratio = 0;  // gpu / wall
  std::string reason;
};

// GPU time may fall short of wall time by submission and readback latency, never exceed it:
// the queries are trusted when gpu/wall lies in [kMinAgreement, kMaxAgreement].
inline constexpr double kMinAgreement = 0.80;
inline constexpr double kMaxAgreement = 1.05;

TimerTrust judgeTimerTrust(const TimerSamples& samples, int counter_bits);

}  // namespace texbench
