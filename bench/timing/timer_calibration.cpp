#include "timing/timer_calibration.hpp"

#include <algorithm>

#include "gl/gl.hpp"
#include "gl/handles.hpp"
#include "gl/offscreen_target.hpp"
#include "gl/program.hpp"
#include "core/clock.hpp"
#include "timing/frame_clock.hpp"

namespace texbench {
namespace {

// One frame of the workload at `iterations`, timed by the clock every measurement uses.
FrameTime timedFrame(const FrameClock& clock, GLint iterations_location, int iterations) {
  glUniform1i(iterations_location, iterations);
  return clock.time([] { glDrawArrays(GL_TRIANGLES, 0, 3); });
}

}  // namespace

CalibrationWorkload bindCalibrationWorkload(GlslDialect dialect) {
  ShaderSource stages[] = {embeddedShaderSource("common/fullscreen_triangle.vert"),
                           embeddedShaderSource("calibration/alu_loop.frag")};
  for (ShaderSource& s : stages) s.text = inDialect(std::move(s.text), dialect, false);
  CalibrationWorkload w{buildProgram(stages), createVertexArray(), -1};
  glUseProgram(w.program.id());
  glBindVertexArray(w.vao.id());
  glDisable(GL_DEPTH_TEST);
  w.iterations_location = glGetUniformLocation(w.program.id(), "u_iterations");
  return w;
}

TimerSamples runTimerCalibration(Context& context, const GlCapabilities& caps, const CalibrationSpec& spec) {
  const Clock::time_point start = Clock::now();
  OffscreenTarget target({spec.width, spec.height, 0}, caps);
  const CalibrationWorkload workload = bindCalibrationWorkload(glslDialectOf(caps));
  const GLint location = workload.iterations_location;
  const FrameClock clock(caps.timer_query_bits > 0);

  int iterations = 32;
  // Warm-up: the first draw compiles the shader variant, and llvmpipe's first query result
  // is garbage (platform notes: 358230 ms once).
  timedFrame(clock, location, iterations);
  for (int round = 0; round < 24 && msSince(start) < spec.time_budget_ms; ++round) {
    const double wall = timedFrame(clock, location, iterations).cpu_ms;
    if (wall >= spec.target_ms || iterations >= spec.max_iterations) break;
    const double factor = std::clamp(spec.target_ms * 1.2 / std::max(wall, 0.01), 1.5, 16.0);
    iterations = static_cast<int>(std::min<double>(spec.max_iterations, iterations * factor));
  }

  TimerSamples samples;
  samples.iterations = iterations;
  samples.width = spec.width;
  samples.height = spec.height;
  for (int i = 0; i < spec.timed_frames; ++i) {
    // At least three frames for a median, however slow the device.
    if (i >= 3 && msSince(start) > spec.time_budget_ms) break;
    const FrameTime t = timedFrame(clock, location, iterations);
    samples.wall_ms.push_back(t.cpu_ms);
    if (clock.timesGpu()) samples.gpu_ms.push_back(t.gpu_ms);
  }
  glBindVertexArray(0);
  glUseProgram(0);
  context.check("timer calibration");
  return samples;
}

}  // namespace texbench
