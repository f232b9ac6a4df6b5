#pragma once
// What a technique is, as data: its name and description, what it needs from the driver and the
// scene, its parameters with defaults and ranges, its loop forms (variants), and how a resolved
// configuration becomes GL passes. One file per technique fills one of these; registry.cpp
// lists them.
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "gl/context.hpp"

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

struct ParamSpec {
  std::string_view name;
  double default_value = 0;
  double min = 0;
  double max = 1;
  std::string_view description;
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

// A technique's settings after parsing and validation: every parameter has a value.
struct TechniqueConfig {
  int linear_steps = 0;
  int binary_steps = 0;
  Form form = Form::none;
  bool shadow = false;
  std::vector<double> params;  // in the order of TechniqueInfo::params
  // Build the step-counting variant (shaders/common/step_count.glsl): never a timed program.
  bool count_steps = false;
};

enum class Blend { none, add, modulate2x };  // modulate2x: dst = 2 * src * dst

struct ShaderDefine {
  std::string name;
  std::string value;
};

// One draw of the mesh: which shaders, with which defines, blended how.
struct PassPlan {
  std::vector<std::string> stages;  // embedded shader paths, e.g. "common/surface.vert"
  std::vector<ShaderDefine> defines;
  Blend blend = Blend::none;
  bool patches = false;  // draw GL_PATCHES (tessellation)
};

struct TechniqueInfo {
  std::string_view name;
  std::string_view description;
  GlVersion min_version{3, 3};
  bool needs_tessellation = false;
  unsigned maps = kAlbedoMap;
  bool height_field = false;  // renders a height field (issue: fidelity against displacement)
  bool has_shadow = false;
  std::vector<ParamSpec> params;
  StepsSpec steps;  // steps.linear: a ray march, whose steps --count-steps counts
  std::vector<Form> forms;  // first is the default; {Form::none} when it has no variants
  std::vector<PassPlan> (*plan)(const TechniqueConfig&) = nullptr;

  const ParamSpec* param(std::string_view name) const;
  std::string formList(std::string_view separator) const;               // "uniform|const|unrolled"
  double value(const TechniqueConfig& c, std::string_view name) const;  // a parameter's value
};

}  // namespace texbench
