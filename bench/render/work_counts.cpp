#include "render/work_counts.hpp"

#include <vector>

#include "gl/handles.hpp"
#include "gl/query_wait.hpp"
#include "render/scene.hpp"
#include "render/technique_program.hpp"

namespace texbench {
namespace {

// One query of a target, begun on construction and ended by end(); targets differ, so several
// can be active at once.
class ActiveQuery {
 public:
  ActiveQuery(GLenum target, const char* name) : target_(target), name_(name), query_(createQuery()) {
    glBeginQuery(target_, query_.id());
  }
  void end() const { glEndQuery(target_); }
  // After the frame's glFinish; a device that never writes the result is an error, not a hang.
  std::int64_t result() const { return static_cast<std::int64_t>(waitQueryResult(query_.id(), name_)); }

 private:
  GLenum target_;
  const char* name_;
  Query query_;
};

bool tessellated(const BuiltTechnique& built) {
  for (const BuiltPass& p : built.passes)
    if (p.patches) return true;
  return false;
}

}  // namespace

WorkCounts countWork(const GlCapabilities& caps, const BuiltTechnique& built, const Scene& scene) {
  WorkCounts w;
  if (caps.gles) {
    // GL ES counts no samples (its occlusion query says only whether any passed) and has no
    // invocation counters: no frame is drawn for them, and the columns stay 0.
    w.source = "none";
    return w;
  }
  const bool stats = caps.pipeline_statistics;
  const bool tess = stats && tessellated(built);
  std::vector<ActiveQuery> q;
  q.reserve(4);
  q.emplace_back(GL_SAMPLES_PASSED, "GL_SAMPLES_PASSED");
  if (stats) {
    q.emplace_back(GL_FRAGMENT_SHADER_INVOCATIONS_ARB, "GL_FRAGMENT_SHADER_INVOCATIONS");
    q.emplace_back(GL_VERTEX_SHADER_INVOCATIONS_ARB, "GL_VERTEX_SHADER_INVOCATIONS");
  }
  if (tess) q.emplace_back(GL_TESS_EVALUATION_SHADER_INVOCATIONS_ARB, "GL_TESS_EVALUATION_SHADER_INVOCATIONS");
  drawFrame(built, scene);
  for (const ActiveQuery& a : q) a.end();
  glFinish();
  w.samples_passed = q[0].result();
  w.source = stats ? "pipeline-statistics" : "occlusion";
  w.fragments = stats ? q[1].result() : w.samples_passed;
  if (stats) w.vertices_shaded = q[2].result();
  if (tess) w.tess_evaluations = q[3].result();
  return w;
}

}  // namespace texbench
