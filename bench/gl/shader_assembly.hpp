#pragma once
// Final shader text from the files under shaders/: `#include "path"` lines are replaced by the
// file they name (each file once per stage, relative to shaders/), the harness's defines are
// injected after `#version`, and `#line` directives (shader_log.hpp's lineDirective) keep every
// line attributable to its file, so a compile error names the real file and line.
#include <string>
#include <string_view>
#include <vector>

#include "gl/program.hpp"

namespace texbench {

// One `#define NAME VALUE` put after a stage's #version line.
struct ShaderDefine {
  std::string name;
  std::string value;
};

// Throws UsageError for a missing file, a malformed #include or an include cycle.
ShaderSource assembleShader(std::string_view path, const std::vector<ShaderDefine>& defines);

// FNV-1a 64 of the final text of every stage, as 16 hex digits: what a program was built from.
std::string sourceHash(const std::vector<ShaderSource>& stages);

}  // namespace texbench
