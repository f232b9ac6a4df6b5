#include "timing/timer_trust.hpp"

#include <cstdio>

#include "core/errors.hpp"
#include "timing/statistics.hpp"

namespace texbench {

std::string_view timingSourceName(TimingSource source) {
  return source == TimingSource::gpu_query ? "gpu-query" : "cpu-wall";
}

TimingSource parseTimingSource(std::string_view name) {
  if (name == "gpu-query") return TimingSource::gpu_query;
  if (name == "cpu-wall") return TimingSource::cpu_wall;
  throw UsageError("timing source '" + std::string(name) + "': use cpu-wall or gpu-query");
}

namespace {
std::string formatMs(double ms) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3f ms", ms);
  return buf;
}
}  // namespace

TimerTrust judgeTimerTrust(const TimerSamples& samples, int counter_bits) {
  TimerTrust t;
  if (!samples.wall_ms.empty()) t.wall_median_ms = median(samples.wall_ms);
  if (counter_bits <= 0 || samples.gpu_ms.empty()) {
    t.reason = "the driver has no GL_TIME_ELAPSED counter; frame times are CPU wall time";
    return t;
  }
  if (samples.wall_ms.empty()) {
    t.reason = "no calibration frames were timed; frame times are CPU wall time";
    return t;
  }
  t.gpu_median_ms = median(samples.gpu_ms);
  t.ratio = t.wall_median_ms > 0 ? t.gpu_median_ms / t.wall_median_ms : 0;
  t.trusted = t.ratio >= kMinAgreement && t.ratio <= kMaxAgreement;
  t.source = t.trusted ? TimingSource::gpu_query : TimingSource::cpu_wall;
  char ratio[32];
  std::snprintf(ratio, sizeof ratio, "%.3f", t.ratio);
  const std::string measured = "GL_TIME_ELAPSED read " + formatMs(t.gpu_median_ms) +
                               " where wall time to glFinish read " + formatMs(t.wall_median_ms) +
                               " (ratio " + ratio + ")";
  t.reason = t.trusted ? measured + "; they agree, frame times are GPU time"
                       : measured + "; they disagree, frame times are CPU wall time around glFinish";
  return t;
}

}  // namespace texbench
