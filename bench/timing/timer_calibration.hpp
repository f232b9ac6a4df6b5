#pragma once
// The fixed fragment-heavy workload `texbench info` times two ways: a full-screen triangle
// whose fragments run a uniform-bound ALU loop, grown until a frame takes several
// milliseconds, so that submission latency is small beside it on any device.
#include "gl/capabilities.hpp"
#include "gl/context.hpp"
#include "gl/handles.hpp"
#include "gl/shader_assembly.hpp"
#include "gl/program.hpp"
#include "timing/timer_trust.hpp"

namespace texbench {

struct CalibrationSpec {
  int width = 256;
  int height = 256;
  double target_ms = 6.0;  // wall time per frame to grow the workload to
  int timed_frames = 9;
  int max_iterations = 1 << 22;  // bounds the search on devices fast beyond measure
  double time_budget_ms = 4000;  // bounds it on devices slow beyond expectation
};

// The workload's program and vertex array, bound and ready to draw (a full-screen triangle into
// whatever framebuffer is bound, depth test off), and its loop count's uniform: what the trust
// check draws, and what tests draw to give frames a known cost.
struct CalibrationWorkload {
  Program program;
  VertexArray vao;
  int iterations_location = -1;
};
CalibrationWorkload bindCalibrationWorkload(GlslDialect dialect = GlslDialect::desktop);  // GLSL ES on GL ES

TimerSamples runTimerCalibration(Context& context, const GlCapabilities& caps,
                                 const CalibrationSpec& spec = {});

}  // namespace texbench
