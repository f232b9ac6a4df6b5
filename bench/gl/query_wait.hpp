#pragma once
// Reading a GL query's result without waiting for ever. GL_QUERY_RESULT blocks until the GPU
// writes the result, and a device that executes nothing never does: Mesa's drm-shim (a compile-only
// stack) or a hung GPU. Callers finish the frame first (glFinish), after which a result is due at
// once on every working driver; this polls its availability up to a deadline.
#include <cstdint>
#include <string_view>

#include "gl/gl.hpp"

namespace texbench {

// Seconds a query's result may lag the glFinish before it: far beyond any driver's bookkeeping,
// short enough that a device that runs nothing is named within seconds.
inline constexpr double kQueryDeadlineS = 5.0;

// The result of `query` (a finished frame's); throws GlError naming `what` (the query, e.g.
// "GL_SAMPLES_PASSED") and the renderer when it is not available within `timeout_s`.
std::uint64_t waitQueryResult(GLuint query, std::string_view what, double timeout_s = kQueryDeadlineS);

}  // namespace texbench
