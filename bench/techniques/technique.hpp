#pragma once
// What a technique is, as data: its name and description, what it needs from the driver and the
// scene, its parameters with defaults and ranges, its loop forms (variants), and its passes.
// Every technique, built-in or a user's, is read into one of these from its folder's
// technique.toml (techniques/manifest.hpp), so the two cannot differ in what they may declare.
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "gl/context.hpp"
#include "gl/shader_assembly.hpp"

namespace texbench {

// The variants a technique can be measured in. The loop forms: `unrolled` (the body repeated in
// generated source), `const` (a compile-time bound), `uniform` (the bound a uniform),
// `dynamic` (the count from the view angle, per pixel). Emboss's `one-pass` and `multi-pass`
// are variants of the same kind: one image, two costs.
enum class Form { none, unrolled, constant, uniform, dynamic, one_pass, multi_pass };
std::string_view formName(Form form);
std::optional<Form> parseForm(std::string_view text);

// Which textures a technique samples (the scene uploads only these).
enum MapBits : unsigned {
  kAlbedoMap = 1u << 0,
  kHeightMap = 1u << 1,
  kNormalMap = 1u << 2,
  kEmbossMap = 1u << 3,
  kConeMap = 1u << 4,
};

// A parameter (`--param name=value`, a suite's `name=value`): its range, and the float uniform
// its value is set to in every pass (empty for a parameter that selects shader code instead,
// read by the technique's plan).
struct ParamSpec {
  std::string name;
  double default_value = 0;
  double min = 0;
  double max = 1;
  std::string description;
  std::string uniform;
  // Or a switch: at 0.5 or more, `#define <switch_define> 1` in every stage (displacement's
  // normal-map); never both a uniform and a switch.
  std::string switch_define;
};

struct StepsSpec {
  bool linear = false;  // takes a step count at all
  bool binary = false;  // and a second (binary search) count
  int default_linear = 0;
  int default_binary = 0;
  int min = 1;
  int max = 256;
  int binary_min = 1;  // 0 where the linear search alone is a valid config (relief, cone)
};

struct ParamValue {
  std::string name;  // a ParamSpec's
  double value = 0;
};

// A technique's settings after parsing and validation: every parameter has a value.
struct TechniqueConfig {
  int linear_steps = 0;
  int binary_steps = 0;
  Form form = Form::none;
  bool shadow = false;
  std::vector<ParamValue> params;  // every parameter of the technique, by name
  // Build the step-counting variant (shaders/common/step_count.glsl): never a timed program.
  bool count_steps = false;

  // A parameter's value; throws std::logic_error for a name the technique does not have (a
  // plan asking for another technique's parameter is a bug, never a user's error).
  double param(std::string_view name) const;
  // The depth of the relief (`scale`) the maps are derived for, 0 for a technique without a
  // height field.
  double heightScale() const;
};

enum class Blend { none, add, modulate2x };  // modulate2x: dst = 2 * src * dst

// One draw of the mesh as a manifest declares it: which stages (names in the technique's files,
// or common/...), with which fixed defines, blended how, in which forms.
struct PassSpec {
  std::vector<std::string> stages;  // e.g. "common/surface.vert", "steep.frag"
  std::vector<ShaderDefine> defines;
  Blend blend = Blend::none;
  bool patches = false;     // draw GL_PATCHES (tessellation)
  std::vector<Form> forms;  // drawn only in these forms; empty: in every form
};

// One draw of a resolved configuration: the pass's stages with every define it gets.
struct PassPlan {
  std::vector<std::string> stages;
  std::vector<ShaderDefine> defines;
  Blend blend = Blend::none;
  bool patches = false;
};

// Every property is a field with one meaning, read wherever it matters: nothing about a technique
// is inferred from its name or listed elsewhere.
struct TechniqueInfo {
  std::string name;
  std::string description;
  // Its place in lists and the built-in suites: the thesis's order (per-pixel lighting, texture,
  // bump, emboss, normal, displacement, parallax, steep, relief), the techniques after it in the
  // order they were published, utilities (null, procedural) at the ends. Unique.
  int order = 0;
  GlVersion min_version{3, 3};
  bool needs_tessellation = false;          // tessellation shaders (GL 4.0)
  bool needs_vertex_texture_fetch = false;  // samples a texture in the vertex shader
  unsigned maps = kAlbedoMap;               // the textures it samples (MapBits)
  // Shades from the height field (takes `scale`), so its frame can be measured against the
  // height field as real geometry (--fidelity).
  bool height_field = false;
  bool has_shadow = false;  // a self-shadowing march (--shadow on)
  std::vector<ParamSpec> params;
  StepsSpec steps;  // steps.linear: a ray march, whose steps --count-steps counts
  std::vector<Form> forms = {Form::none};  // first is the default
  std::vector<PassSpec> passes;            // in drawing order; none: clear only (null)
  // Where its stage and include names resolve (besides common/): the folder's files, read once.
  std::shared_ptr<const ShaderFiles> files;
  std::string folder;        // the folder it was read from, as given; "" for a built-in
  bool embedded = false;     // a built-in as this executable embeds it (not one of a --shaders tree)
  std::string content_hash;  // FNV-1a 64 of the folder's manifest and GLSL (techniques/manifest.hpp)

  const ParamSpec* param(std::string_view name) const;
  std::string formList(std::string_view separator) const;  // "uniform|const|unrolled"
  bool marches() const { return steps.linear; }             // a ray march with a step count
  // Has the loop forms (unrolled, const, uniform): the unrolled-against-uniform comparisons.
  bool hasLoopForms() const;
  bool builtIn() const { return folder.empty(); }
};

// The passes a configuration draws, each with its defines: the pass's own, the loop defines of
// a march (techniques/loop_defines.hpp), the switches of its parameters.
std::vector<PassPlan> planPasses(const TechniqueInfo& t, const TechniqueConfig& c);

}  // namespace texbench
