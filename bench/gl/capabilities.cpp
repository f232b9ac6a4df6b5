#include "gl/capabilities.hpp"

#include "gl/gl.hpp"
#include "gl/draw_limits.hpp"

namespace texbench {
namespace {

std::string glString(GLenum name) {
  const GLubyte* s = glGetString(name);
  return s ? reinterpret_cast<const char*>(s) : "";
}

int glInt(GLenum name) {
  GLint v = 0;
  glGetIntegerv(name, &v);
  return v;
}

// Whether the context lists an extension (glGetStringi, as core contexts of both APIs have it).
bool hasGlExtension(std::string_view name) {
  const int n = glInt(GL_NUM_EXTENSIONS);
  for (int i = 0; i < n; ++i) {
    const GLubyte* e = glGetStringi(GL_EXTENSIONS, static_cast<GLuint>(i));
    if (e && name == reinterpret_cast<const char*>(e)) return true;
  }
  return false;
}

}  // namespace

GlCapabilities queryCapabilities(const Context& context) {
  GlCapabilities caps;
  caps.vendor = glString(GL_VENDOR);
  caps.renderer = glString(GL_RENDERER);
  caps.version = glString(GL_VERSION);
  caps.glsl_version = glString(GL_SHADING_LANGUAGE_VERSION);
  caps.context_version = context.info().version;
  caps.max_texture_size = glInt(GL_MAX_TEXTURE_SIZE);
  caps.max_renderbuffer_size = glInt(GL_MAX_RENDERBUFFER_SIZE);
  caps.max_samples = glInt(GL_MAX_SAMPLES);
  caps.max_vertex_texture_units = glInt(GL_MAX_VERTEX_TEXTURE_IMAGE_UNITS);
  caps.gles = context.info().api == GlApi::gles;
  if (caps.gles) {
    // GL ES has no GL_TIME_ELAPSED but through GL_EXT_disjoint_timer_query, whose results a
    // disjoint event voids, and no pipeline statistics: frames are timed by the wall clock.
    const GlVersion v = caps.context_version;
    caps.tessellation_shaders = v >= GlVersion{3, 2};
    if (caps.tessellation_shaders) caps.max_tess_gen_level = glInt(GL_MAX_TESS_GEN_LEVEL);
    caps.tess_vertices_per_draw = tessVerticesPerDraw(caps.renderer);
    caps.khr_debug = v >= GlVersion{3, 2} || GLAD_GL_KHR_debug;
    caps.program_binary_length = true;  // GL ES 3.0 has glGetProgramBinary
    caps.norm16_textures = hasGlExtension("GL_EXT_texture_norm16");
    return caps;
  }
  GLint bits = 0;
  glGetQueryiv(GL_TIME_ELAPSED, GL_QUERY_COUNTER_BITS, &bits);
  caps.timer_query_bits = bits;
  caps.tessellation_shaders = GLAD_GL_VERSION_4_0 || GLAD_GL_ARB_tessellation_shader;
  if (caps.tessellation_shaders) caps.max_tess_gen_level = glInt(GL_MAX_TESS_GEN_LEVEL);
  caps.tess_vertices_per_draw = tessVerticesPerDraw(caps.renderer);
  caps.khr_debug = GLAD_GL_VERSION_4_3 || GLAD_GL_KHR_debug;
  caps.program_binary_length = GLAD_GL_VERSION_4_1 || GLAD_GL_ARB_get_program_binary;
  caps.pipeline_statistics = GLAD_GL_ARB_pipeline_statistics_query;  // the loader stops at 4.5
  return caps;
}

std::vector<Limitation> limitations(const GlCapabilities& caps) {
  std::vector<Limitation> out;
  if (!caps.tessellation_shaders) {
    out.push_back({"tessellation shaders", caps.gles ? "GL ES 3.2" : "GL 4.0 or GL_ARB_tessellation_shader",
                   "tess-displacement"});
  }
  if (caps.gles && !caps.norm16_textures) {
    out.push_back({"16-bit normalised textures", "GL_EXT_texture_norm16",
                   "height and cone maps held as 16-bit floats (R16F, RG16F): 11 bits of height, not 16"});
  }
  if (caps.tessellation_shaders && caps.tess_vertices_per_draw > 0) {
    out.push_back({"tessellated vertices per draw",
                   "a draw's vertices numbered past " + std::to_string(caps.tess_vertices_per_draw - 1) +
                       " (Mesa's draw module numbers them in 16 bits)",
                   "tess-displacement: patches counted in draws of " +
                       std::to_string(patchesPerDraw(caps.tess_vertices_per_draw, caps.max_tess_gen_level)) +
                       ", then drawn about " + std::to_string(kTessVerticesPerDrawAim) +
                       " vertices a draw, so that none tears"});
  }
  if (caps.max_vertex_texture_units <= 0) {
    out.push_back(
        {"vertex texture fetch", "GL_MAX_VERTEX_TEXTURE_IMAGE_UNITS > 0", "displacement, tess-displacement"});
  }
  if (caps.timer_query_bits <= 0) {
    out.push_back({"GPU timer queries", caps.gles ? "desktop GL's GL_TIME_ELAPSED (texbench does not read GL ES's "
                                                    "GL_EXT_disjoint_timer_query)"
                                                  : "GL_TIME_ELAPSED with counter bits > 0",
                   "gpu_ms columns (frame times fall back to CPU wall time)"});
  }
  if (!caps.program_binary_length) {
    out.push_back({"program binary size", "GL 4.1 or GL_ARB_get_program_binary", "program_bytes column"});
  }
  if (!caps.pipeline_statistics) {
    if (caps.gles)
      out.push_back({"shader invocation and sample counters",
                     "desktop GL (GL ES has no pipeline statistics and its occlusion query counts no samples)",
                     "fragments, vertices_shaded, samples_passed and ns_per_fragment columns (0; work_source none)"});
    else
      out.push_back({"shader invocation counters", "GL 4.6 or GL_ARB_pipeline_statistics_query",
                     "vertices_shaded column (fragments fall back to an occlusion query's samples)"});
  }
  if (!caps.khr_debug) {
    out.push_back({"debug output", "GL 4.3 or GL_KHR_debug",
                   "debug builds check glGetError only, without driver messages"});
  }
  return out;
}

}  // namespace texbench
