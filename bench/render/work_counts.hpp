#pragma once
// Work per frame: one untimed frame drawn under GL queries, for the shader invocations the
// driver counts (GL_ARB_pipeline_statistics_query) and the samples that passed the depth test
// (an occlusion query, which every driver has). Frame time over fragments is the cost unit that
// carries across frame sizes, views and coverage.
#include <cstdint>
#include <string>

#include "gl/capabilities.hpp"

namespace texbench {

struct BuiltTechnique;  // render/technique_program.hpp
struct Scene;           // render/scene.hpp: declared only, so plain results can use nsPerFragment

struct WorkCounts {
  // "pipeline-statistics" (fragments = fragment shader invocations) or "occlusion" (fragments =
  // samples passed; vertices and tessellation evaluations unknown, -1), or "none" on GL ES, which
  // counts neither (every count 0, vertices and evaluations -1).
  std::string source;
  std::int64_t fragments = 0;
  std::int64_t vertices_shaded = -1;
  std::int64_t tess_evaluations = -1;  // -1 also where the program has no tessellation stage
  std::int64_t samples_passed = 0;
};

// Draws one frame of `built` (the bound framebuffer, as drawFrame does) under the queries.
WorkCounts countWork(const GlCapabilities& caps, const BuiltTechnique& built, const Scene& scene);

// A median frame time per fragment shaded, in ns: the unit that carries across frame sizes, views
// and coverage; 0 without a count.
inline double nsPerFragment(double median_ms, std::int64_t fragments) {
  return fragments > 0 ? median_ms * 1e6 / static_cast<double>(fragments) : 0;
}

}  // namespace texbench
