#pragma once
// What a technique file includes: the building blocks the technique files share to describe
// their passes. A technique file defines `TechniqueInfo nameTechnique() {` at the start of a
// line, which the build registers (bench/CMakeLists.txt).
#include <string>
#include <vector>

#include "techniques/loop_defines.hpp"
#include "techniques/technique.hpp"

namespace texbench {

// One pass through common/surface.vert and the given fragment shader.
inline PassPlan surfacePass(const std::string& fragment, std::vector<ShaderDefine> defines = {}) {
  return PassPlan{.stages = {"common/surface.vert", fragment}, .defines = std::move(defines)};
}

// The loop defines of a ray-marching technique: LINEAR always, BINARY when it has a binary
// search, SHADOW (and the SHADOW switch) when self-shadowing is on. The shadow march takes the
// linear count; in the dynamic form it runs that maximum count with a constant bound.
inline std::vector<ShaderDefine> marchDefines(const TechniqueConfig& c, bool binary) {
  std::vector<ShaderDefine> d = loopDefines("LINEAR", c.form, c.linear_steps);
  if (binary) {
    const auto b = loopDefines("BINARY", c.form == Form::dynamic ? Form::constant : c.form, c.binary_steps);
    d.insert(d.end(), b.begin(), b.end());
  }
  if (c.shadow) {
    const auto s = loopDefines("SHADOW", c.form == Form::dynamic ? Form::constant : c.form, c.linear_steps);
    d.insert(d.end(), s.begin(), s.end());
    d.push_back({"SHADOW", "1"});
  }
  if (c.count_steps) d.push_back({"COUNT_STEPS", "1"});
  return d;
}

// The height scale every height-field technique takes: the relief's depth in UV units.
inline ParamSpec scaleParam(double default_value = 0.05) {
  return {.name = "scale",
          .default_value = default_value,
          .min = 0.0,
          .max = 0.5,
          .description = "depth of the relief in UV units",
          .uniform = "u_scale"};
}

inline const std::vector<Form> kLoopForms = {Form::uniform, Form::constant, Form::unrolled};

}  // namespace texbench
