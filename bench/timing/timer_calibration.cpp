#include "timing/timer_calibration.hpp"

#include <algorithm>

#include "gl/gl.hpp"
#include "gl/handles.hpp"
#include "gl/offscreen_target.hpp"
#include "gl/program.hpp"
#include "timing/clock.hpp"

namespace texbench {
namespace {

struct FrameTime {
  double wall_ms = 0;
  double gpu_ms = 0;
};

// One frame timed both ways. The glFinish before the clock starts drains earlier work, so the
// wall time holds this frame only.
FrameTime timedFrame(GLint iterations_location, int iterations, const Query* query) {
  glUniform1i(iterations_location, iterations);
  glFinish();
  const Clock::time_point start = Clock::now();
  if (query) glBeginQuery(GL_TIME_ELAPSED, query->id());
  glDrawArrays(GL_TRIANGLES, 0, 3);
  if (query) glEndQuery(GL_TIME_ELAPSED);
  glFinish();
  FrameTime t{msSince(start), 0};
  if (query) {
    GLuint64 ns = 0;
    glGetQueryObjectui64v(query->id(), GL_QUERY_RESULT, &ns);
    t.gpu_ms = static_cast<double>(ns) / 1e6;
  }
  return t;
}

}  // namespace

CalibrationWorkload bindCalibrationWorkload() {
  const ShaderSource stages[] = {embeddedShaderSource("common/fullscreen_triangle.vert"),
                                 embeddedShaderSource("calibration/alu_loop.frag")};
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
  const CalibrationWorkload workload = bindCalibrationWorkload();
  const GLint location = workload.iterations_location;
  const Query query = caps.timer_query_bits > 0 ? createQuery() : Query{};
  const Query* q = query ? &query : nullptr;

  int iterations = 32;
  // Warm-up: the first draw compiles the shader variant, and llvmpipe's first query result
  // is garbage (platform notes: 358230 ms once).
  timedFrame(location, iterations, q);
  for (int round = 0; round < 24 && msSince(start) < spec.time_budget_ms; ++round) {
    const double wall = timedFrame(location, iterations, q).wall_ms;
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
    const FrameTime t = timedFrame(location, iterations, q);
    samples.wall_ms.push_back(t.wall_ms);
    if (q) samples.gpu_ms.push_back(t.gpu_ms);
  }
  glBindVertexArray(0);
  glUseProgram(0);
  context.check("timer calibration");
  return samples;
}

}  // namespace texbench
