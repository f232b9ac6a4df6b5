#pragma once
// Final shader text from a technique's files and texbench's shared pieces: `#include "path"`
// lines are replaced by the file they name (each file once per stage), the harness's defines are
// injected after `#version`, and `#line` directives (shader_log.hpp's lineDirective) keep every
// line attributable to its file, so a compile error names the real file and line.
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "gl/capabilities.hpp"
#include "gl/program.hpp"

namespace texbench {

// One `#define NAME VALUE` put after a stage's #version line.
struct ShaderDefine {
  std::string name;
  std::string value;
};

// A technique's own files, read once when it was loaded (a folder's, or a built-in's embedded
// one): what its stage and include names resolve to, besides `common/...`, which always names
// texbench's shared pieces (shaders/common). Held in memory, so assembling a shader never opens
// a file, and no name can reach outside the folder.
struct ShaderFiles {
  std::string label;  // put before a name in diagnostics: "shaders/techniques/pom/", "examples/pom-steps/"
  // Where its common/ pieces came from, as diagnostics name them: "" for texbench's embedded
  // ones, a --shaders tree's folder ("../old/shaders/common/") when that tree brought them.
  std::string common_label;
  std::map<std::string, std::string, std::less<>> files;  // relative name (forward slashes) -> text
};

// How many folders deep texbench reads a technique folder or a --shaders tree: a file below
// is not read, and an include of one says so.
inline constexpr int kMaxShaderFolderDepth = 4;

// The GLSL version of a stage's `#version N [core|compatibility]` line, 330 to 460 (400: GL 4.0);
// 0 for anything else (not a #version line, GLSL ES's 100 or 300 es, a version GLSL lacks).
int glslVersionOf(std::string_view line);

// Why `name` cannot be a stage or include name ("" when it can): empty, absolute, with a
// backslash, or with a `.` or `..` component.
std::string badFileName(std::string_view name);

// `path` and its includes resolved in `own` (common/ in texbench's pieces), or with `own` null,
// every name in shaders/ as embedded. Throws UsageError for a missing file, a malformed
// #include, a name that leaves the folder or an include cycle, naming the including file and line.
ShaderSource assembleShader(const ShaderFiles* own, std::string_view path, const std::vector<ShaderDefine>& defines);
inline ShaderSource assembleShader(std::string_view path, const std::vector<ShaderDefine>& defines) {
  return assembleShader(nullptr, path, defines);
}

// The GLSL a context takes: desktop (the files as written, `#version 330 core` and up), or GLSL
// ES for an OpenGL ES context: `#version 310 es` (`300 es` on a GL ES 3.0 context: every
// technique's programs are GLSL ES 3.00 too, and the tests validate each as both), `320 es` for a
// pass with tessellation stages, which GL ES has from 3.2.
enum class GlslDialect { desktop, es300, es310 };
std::string_view dialectName(GlslDialect dialect);  // "desktop", "300 es", "310 es"
// A --dialect value: desktop, es300, es310; throws UsageError naming the choices.
GlslDialect parseDialect(std::string_view text);
// The dialect a context takes: desktop GLSL, or GLSL ES 3.10 (3.00 on a GL ES 3.0 context).
GlslDialect glslDialectOf(const GlCapabilities& caps);

// A stage's text in `dialect`: for GLSL ES, its #version line replaced and, after it, every
// precision GLSL ES wants declared (highp float, int and sampler2D: the precision desktop GLSL
// has) and `#define TEXBENCH_GLES 1`; the #line directives after the defines keep every line's
// number. `tessellated`: the stage is of a pass that has tessellation stages (`320 es`). The
// desktop dialect returns the text as it is.
std::string inDialect(std::string text, GlslDialect dialect, bool tessellated);

// FNV-1a 64 of the final text of every stage, as 16 hex digits: what a program was built from.
std::string sourceHash(const std::vector<ShaderSource>& stages);

}  // namespace texbench
