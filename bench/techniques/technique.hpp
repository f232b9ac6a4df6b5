#pragma once
// What a technique is, as data: its name and description, what it needs from the driver and the
// scene, its parameters with defaults and ranges, its loop forms (variants), and how a resolved
// configuration becomes GL passes. One file per technique fills one of these (with designated
// initialisers); the build finds and registers it (bench/CMakeLists.txt, registry.cpp).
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
  std::string_view name;
  double default_value = 0;
  double min = 0;
  double max = 1;
  std::string_view description;
  std::string_view uniform;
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
  std::string_view name;  // a ParamSpec's (static storage)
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

// One draw of the mesh: which shaders, with which defines, blended how.
struct PassPlan {
  std::vector<std::string> stages;  // embedded shader paths, e.g. "common/surface.vert"
  std::vector<ShaderDefine> defines;
  Blend blend = Blend::none;
  bool patches = false;  // draw GL_PATCHES (tessellation)
};

// Every property is a field with one meaning, read wherever it matters: nothing about a technique
// is inferred from its name or listed elsewhere.
struct TechniqueInfo {
  std::string_view name;
  std::string_view description;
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
  std::vector<PassPlan> (*plan)(const TechniqueConfig&) = nullptr;

  const ParamSpec* param(std::string_view name) const;
  std::string formList(std::string_view separator) const;  // "uniform|const|unrolled"
  bool marches() const { return steps.linear; }             // a ray march with a step count
  // Has the loop forms (unrolled, const, uniform): the unrolled-against-uniform comparisons.
  bool hasLoopForms() const;
};

}  // namespace texbench
