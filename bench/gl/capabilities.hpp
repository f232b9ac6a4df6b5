#pragma once
// What the current context's driver offers, read once after the context is made, and what a
// driver below texbench's 4.5 target rules out.
#include <string>
#include <vector>

#include "gl/context.hpp"

namespace texbench {

struct GlCapabilities {
  std::string vendor;
  std::string renderer;
  std::string version;       // GL_VERSION as the driver spells it
  std::string glsl_version;  // GL_SHADING_LANGUAGE_VERSION
  GlVersion context_version;
  bool gles = false;         // an OpenGL ES context: shaders are written as GLSL ES
  // GL ES only: GL_EXT_texture_norm16 (16-bit normalised textures, R16 and RG16); without it the
  // height and cone maps are uploaded as 16-bit floats (R16F, RG16F), which ES 3.0 filters.
  bool norm16_textures = true;
  int max_texture_size = 0;
  int max_renderbuffer_size = 0;
  int max_samples = 0;
  int max_vertex_texture_units = 0;
  int timer_query_bits = 0;  // GL_QUERY_COUNTER_BITS of GL_TIME_ELAPSED; 0 = no GPU timing
  bool tessellation_shaders = false;
  int max_tess_gen_level = 0;       // GL_MAX_TESS_GEN_LEVEL where there is tessellation
  long tess_vertices_per_draw = 0;  // the most one draw may tessellate into; 0: no limit known
  bool khr_debug = false;
  bool program_binary_length = false;
  // Shader invocation counters (GL 4.6 or the ARB extension); without them, work per frame is
  // the covered samples of an occlusion query.
  bool pipeline_statistics = false;
};

// Reads the capabilities of the current context (GL must be loaded).
GlCapabilities queryCapabilities(const Context& context);

// A feature the driver lacks and what texbench loses without it.
struct Limitation {
  std::string feature;
  std::string needs;    // the GL version or extension that brings it
  std::string affects;  // techniques or outputs that cannot run or stay empty
};

// Pure: the limitations implied by a set of capabilities; empty on a full 4.5 driver.
std::vector<Limitation> limitations(const GlCapabilities& caps);

}  // namespace texbench
