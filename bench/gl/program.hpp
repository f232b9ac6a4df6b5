#pragma once
// Compiling and linking GL programs, with failures reported against the real file and line.
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "gl/handles.hpp"

namespace texbench {

// One stage's final source text. `files[i]` names source-string number i of the #line
// directives in `text`; files[0] is the file the text starts in.
struct ShaderSource {
  GLenum stage = GL_VERTEX_SHADER;
  std::string text;
  std::vector<std::string> files;
};

// The stage a file is, from its extension (.vert .tesc .tese .geom .frag .comp); 0 for another.
GLenum stageOfName(std::string_view name);

// A shader built into the binary (shaders/<path>), its stage taken from the extension
// (.vert .tesc .tese .geom .frag .comp). Throws UsageError for an unknown path or extension.
ShaderSource embeddedShaderSource(std::string_view path);

// Compiles every stage and links them. Throws ShaderError whose message names the stage's
// file and line for each driver diagnostic.
Program buildProgram(std::span<const ShaderSource> stages);

// GL_PROGRAM_BINARY_LENGTH where the driver reports one (GL 4.1 / ARB_get_program_binary),
// else 0.
GLint programBinaryBytes(const Program& program);

}  // namespace texbench
