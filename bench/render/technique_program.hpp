#pragma once
// A technique's configuration as GL programs: assembled (defines, includes, #line), compiled,
// linked, its uniforms set once; then drawn, pass by pass, as often as a frame loop wants.
#include <cstddef>
#include <functional>
#include <string>
#include <vector>

#include "gl/capabilities.hpp"
#include "gl/context.hpp"
#include "gl/handles.hpp"
#include "gl/program.hpp"
#include "gl/shader_assembly.hpp"
#include "render/camera.hpp"
#include "render/patch_draws.hpp"
#include "render/scene.hpp"
#include "techniques/technique.hpp"

namespace texbench {

// The final sources of every pass (pure: no GL), for building and for `texbench shaders`.
// In `dialect` (gl/shader_assembly.hpp): GLSL ES for a GL ES context.
std::vector<std::vector<ShaderSource>> assembleTechnique(const TechniqueInfo& t, const TechniqueConfig& c,
                                                         GlslDialect dialect = GlslDialect::desktop);

struct BuiltPass {
  Program program;
  Blend blend = Blend::none;
  bool patches = false;
  // A tessellated pass's draws where the driver limits a draw's vertices (render/patch_draws.hpp),
  // set by prepareFrame; empty: one draw of the whole mesh.
  std::vector<IndexRange> draws;
};

struct BuiltTechnique {
  std::vector<BuiltPass> passes;
  double build_ms = 0;      // compile + link wall time of every pass
  long program_bytes = 0;   // GL_PROGRAM_BINARY_LENGTH summed; 0 where the driver gives none
  std::string source_hash;  // of the final sources (sourceHash)
};

// Called with a pass's index once its program is built, or once it is drawn: where `texbench
// compile` takes what the driver's compiler said, pass by pass (a multi-pass technique's programs
// are compiled one after another, and nothing else tells their reports apart).
using PassHook = std::function<void(std::size_t pass)>;

// Throws ShaderError with the file and line of any diagnostic.
BuiltTechnique buildTechnique(const TechniqueInfo& t, const TechniqueConfig& c, GlslDialect dialect,
                              const PassHook& built_pass = {});

// Sets every uniform once: view, light, parameters, loop counts of the uniform form, samplers.
void setUniforms(const BuiltTechnique& built, const TechniqueInfo& t, const TechniqueConfig& c,
                 const ViewSetup& view, const Scene& scene);

// A configuration ready to draw: its scene uploaded, its programs built and their uniforms set.
struct PreparedFrame {
  Scene scene;
  BuiltTechnique built;
};

// The one way a configuration is set up, for `texbench render` and for the runner alike.
// Throws EnvironmentError when the driver cannot run the technique (the reason named),
// ShaderError or GlError when the programs or GL fail.
PreparedFrame prepareFrame(Context& context, const GlCapabilities& caps, const TechniqueInfo& t,
                           const TechniqueConfig& c, const MeshData& mesh, const SceneMaps& maps,
                           double view_degrees, int width, int height, const PassHook& built_pass = {});

// The colour every frame clears to.
inline constexpr glm::vec4 kClearColor{0.08f, 0.09f, 0.11f, 1.0f};  // textures/image_diff.hpp: kBackground

// Clears and draws every pass. Leaves GL state as it found it (no blending, depth test on).
// `drawn_pass`, when given, is called after each pass's draw call.
void drawFrame(const BuiltTechnique& built, const Scene& scene, const glm::vec4& clear = kClearColor,
               const PassHook* drawn_pass = nullptr);

}  // namespace texbench
