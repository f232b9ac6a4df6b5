#include "render/technique_program.hpp"

#include <algorithm>
#include <iterator>

#include <glm/gtc/type_ptr.hpp>

#include "core/errors.hpp"
#include "gl/shader_assembly.hpp"
#include "techniques/loop_defines.hpp"
#include "techniques/registry.hpp"
#include "core/clock.hpp"
#include "gl/query_wait.hpp"
#include "render/patch_draws.hpp"

namespace texbench {

namespace {
std::vector<ShaderSource> assemblePass(const TechniqueInfo& t, const PassPlan& pass, GlslDialect dialect) {
  std::vector<ShaderSource> stages;
  for (const std::string& path : pass.stages) stages.push_back(assembleShader(t.files.get(), path, pass.defines));
  const bool tessellated = std::any_of(stages.begin(), stages.end(), [](const ShaderSource& s) {
    return s.stage == GL_TESS_CONTROL_SHADER || s.stage == GL_TESS_EVALUATION_SHADER;
  });
  for (ShaderSource& s : stages) s.text = inDialect(std::move(s.text), dialect, tessellated);
  return stages;
}

// The technique's passes; in a test-only build (cmake -DTEXBENCH_TEST_EXTRA_ALU=TECHNIQUE:N,
// bench/CMakeLists.txt) that technique's shaders also get TEXBENCH_EXTRA_ALU N: more work of a
// known kind and the same image, the code change the gate is measured against.
std::vector<PassPlan> plansOf(const TechniqueInfo& t, const TechniqueConfig& c) {
  std::vector<PassPlan> plans = planPasses(t, c);
#ifdef TEXBENCH_TEST_EXTRA_ALU_TECHNIQUE
  if (t.name == TEXBENCH_TEST_EXTRA_ALU_TECHNIQUE)
    for (PassPlan& p : plans) p.defines.push_back({"TEXBENCH_EXTRA_ALU", std::to_string(TEXBENCH_TEST_EXTRA_ALU_STEPS)});
#endif
  return plans;
}
}  // namespace

std::vector<std::vector<ShaderSource>> assembleTechnique(const TechniqueInfo& t, const TechniqueConfig& c,
                                                         GlslDialect dialect) {
  std::vector<std::vector<ShaderSource>> out;
  for (const PassPlan& pass : plansOf(t, c)) out.push_back(assemblePass(t, pass, dialect));
  return out;
}

BuiltTechnique buildTechnique(const TechniqueInfo& t, const TechniqueConfig& c, GlslDialect dialect,
                              const PassHook& built_pass) {
  const auto start = Clock::now();
  BuiltTechnique built;
  std::vector<ShaderSource> all;
  for (const PassPlan& plan : plansOf(t, c)) {
    std::vector<ShaderSource> sources = assemblePass(t, plan, dialect);
    built.passes.push_back({buildProgram(sources), plan.blend, plan.patches});
    // Querying the program makes a driver that links lazily link now, inside the timed span.
    built.program_bytes += programBinaryBytes(built.passes.back().program);
    if (built_pass) built_pass(built.passes.size() - 1);
    all.insert(all.end(), std::make_move_iterator(sources.begin()), std::make_move_iterator(sources.end()));
  }
  glFinish();
  built.build_ms = msSince(start);
  built.source_hash = sourceHash(all);
  return built;
}

void setUniforms(const BuiltTechnique& built, const TechniqueInfo& t, const TechniqueConfig& c,
                 const ViewSetup& view, const Scene& scene) {
  const glm::mat4 model(1.0f);
  for (const BuiltPass& pass : built.passes) {
    const GLuint p = pass.program.id();
    glUseProgram(p);
    // Uniforms a program does not use have location -1, which GL ignores.
    const auto loc = [p](const char* name) { return glGetUniformLocation(p, name); };
    glUniformMatrix4fv(loc("u_model"), 1, GL_FALSE, glm::value_ptr(model));
    glUniformMatrix4fv(loc("u_view_proj"), 1, GL_FALSE, glm::value_ptr(view.view_proj));
    glUniform3fv(loc("u_eye"), 1, glm::value_ptr(view.eye));
    glUniform3fv(loc("u_light_dir"), 1, glm::value_ptr(view.light_dir));
    glUniform3f(loc("u_material"), 0.75f, 0.72f, 0.68f);
    glUniform1f(loc("u_world_per_uv"), scene.world_per_uv);
    // Each parameter sets the uniform it declares.
    for (const ParamSpec& param : t.params)
      if (!param.uniform.empty())
        glUniform1f(loc(std::string(param.uniform).c_str()), static_cast<float>(c.param(param.name)));
    glUniform1i(loc(loopUniform("LINEAR").c_str()), c.linear_steps);
    glUniform1i(loc(loopUniform("BINARY").c_str()), c.binary_steps);
    glUniform1i(loc(loopUniform("SHADOW").c_str()), c.linear_steps);
    glUniform1i(loc("u_albedo"), kUnitAlbedo);
    glUniform1i(loc("u_height"), kUnitHeight);
    glUniform1i(loc("u_normal_map"), kUnitNormal);
    glUniform1i(loc("u_emboss"), kUnitEmboss);
    glUniform1i(loc("u_cone"), kUnitCone);
  }
  glUseProgram(0);
}

namespace {

void drawPatches(std::size_t first_index, std::size_t count) {
  glDrawElements(GL_PATCHES, static_cast<GLsizei>(count), GL_UNSIGNED_INT,
                 reinterpret_cast<const void*>(first_index * sizeof(GLuint)));
}

// Each tessellated pass's draws on a driver that limits a draw's vertices: probe draws of the
// most patches that can never pass the limit, each counted under a tess-evaluation query with
// the rasteriser off, then joined up to kTessVerticesPerDrawAim. After setUniforms: the counts
// are this config's (a control stage may choose its levels by the view). Without the counters
// the probes are the draws.
void planPatchDraws(BuiltTechnique& built, const Scene& scene, const GlCapabilities& caps) {
  const std::size_t probe = patchesPerDraw(caps.tess_vertices_per_draw, caps.max_tess_gen_level);
  if (probe == 0) return;
  const auto indices = static_cast<std::size_t>(scene.mesh.index_count);
  for (BuiltPass& pass : built.passes) {
    if (!pass.patches) continue;
    std::vector<long> vertices;
    if (caps.pipeline_statistics) {
      std::vector<Query> queries;
      glUseProgram(pass.program.id());
      glPatchParameteri(GL_PATCH_VERTICES, 3);
      glBindVertexArray(scene.mesh.vao.id());
      glEnable(GL_RASTERIZER_DISCARD);
      forEachPatchDraw(indices, 3, probe, [&](std::size_t first, std::size_t count) {
        queries.push_back(createQuery());
        glBeginQuery(GL_TESS_EVALUATION_SHADER_INVOCATIONS_ARB, queries.back().id());
        drawPatches(first, count);
        glEndQuery(GL_TESS_EVALUATION_SHADER_INVOCATIONS_ARB);
      });
      glDisable(GL_RASTERIZER_DISCARD);
      glBindVertexArray(0);
      glUseProgram(0);
      glFinish();
      for (const Query& q : queries)
        vertices.push_back(static_cast<long>(waitQueryResult(q.id(), "GL_TESS_EVALUATION_SHADER_INVOCATIONS")));
    }
    pass.draws = joinPatchDraws(vertices, indices, 3, probe, std::min(kTessVerticesPerDrawAim, caps.tess_vertices_per_draw));
  }
}

}  // namespace

PreparedFrame prepareFrame(Context& context, const GlCapabilities& caps, const TechniqueInfo& t,
                           const TechniqueConfig& c, const MeshData& mesh, const SceneMaps& maps,
                           double view_degrees, int width, int height, const PassHook& built_pass) {
  if (const std::string why = unsupportedReason(t, caps); !why.empty()) throw EnvironmentError(why);
  PreparedFrame p{uploadScene(mesh, maps, caps), buildTechnique(t, c, glslDialectOf(caps), built_pass)};
  setUniforms(p.built, t, c, makeView(view_degrees, width, height), p.scene);
  planPatchDraws(p.built, p.scene, caps);
  context.check("preparing " + std::string(t.name));
  return p;
}

namespace {
void applyBlend(Blend blend, bool first) {
  if (blend == Blend::none) {
    glDisable(GL_BLEND);
  } else {
    glEnable(GL_BLEND);
    if (blend == Blend::add)
      glBlendFunc(GL_ONE, GL_ONE);
    else
      glBlendFunc(GL_DST_COLOR, GL_SRC_COLOR);  // src*dst + dst*src = 2 * src * dst
  }
  // Later passes draw the same surface again: equal depth passes, nothing new is written.
  glDepthFunc(first ? GL_LESS : GL_LEQUAL);
  glDepthMask(first ? GL_TRUE : GL_FALSE);
}
}  // namespace

void drawFrame(const BuiltTechnique& built, const Scene& scene, const glm::vec4& clear, const PassHook* drawn_pass) {
  glEnable(GL_DEPTH_TEST);
  glClearColor(clear.r, clear.g, clear.b, clear.a);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  scene.bindTextures();
  bool first = true;
  std::size_t index = 0;
  for (const BuiltPass& pass : built.passes) {
    applyBlend(pass.blend, first);
    glUseProgram(pass.program.id());
    if (pass.patches) {
      glPatchParameteri(GL_PATCH_VERTICES, 3);
      glBindVertexArray(scene.mesh.vao.id());
      if (pass.draws.empty()) drawPatches(0, static_cast<std::size_t>(scene.mesh.index_count));
      for (const IndexRange& r : pass.draws) drawPatches(r.first, r.count);
      glBindVertexArray(0);
    } else {
      scene.mesh.draw();
    }
    if (drawn_pass) (*drawn_pass)(index);
    ++index;
    first = false;
  }
  glDisable(GL_BLEND);
  glDepthFunc(GL_LESS);
  glDepthMask(GL_TRUE);
  glUseProgram(0);
}

}  // namespace texbench
