#pragma once
// One frame of one configuration, start to finish: maps derived, scene uploaded, programs
// built, uniforms set, the frame drawn and read back. `texbench render` and the rendering tests
// go through here; the frame loop of the runner reuses its parts.
#include <string>
#include <vector>

#include "geometry/mesh.hpp"
#include "gl/capabilities.hpp"
#include "gl/context.hpp"
#include "gl/offscreen_target.hpp"
#include "render/step_count.hpp"
#include "render/work_counts.hpp"
#include "techniques/technique.hpp"
#include "textures/procedural.hpp"

namespace texbench {

struct RenderResult {
  Image image;
  double build_ms = 0;
  long program_bytes = 0;
  std::string source_hash;
  std::vector<double> frame_ms;  // each timed frame's wall time to glFinish, after two warm-up frames
  WorkCounts work;               // of one more frame, under queries
  StepCountFrame step_frame;     // with count_steps: the counting frame (empty otherwise)
};

// Throws EnvironmentError when the driver cannot run the technique (the reason named),
// ShaderError for a program that does not build, GlError for a GL error.
RenderResult renderOnce(Context& context, const GlCapabilities& caps, const TechniqueInfo& technique,
                        const TechniqueConfig& config, const MeshData& mesh, const HeightTexture& texture,
                        double view_degrees, const TargetSpec& target, int timed_frames = 1,
                        bool count_steps = false);

}  // namespace texbench
