#include "gl/program.hpp"

#include <string>

#include "core/embedded_files.hpp"
#include "core/errors.hpp"
#include "gl/shader_log.hpp"

namespace texbench {

GLenum stageOfName(std::string_view name) {
  const std::size_t dot = name.rfind('.');
  const std::string_view ext = dot == std::string_view::npos ? "" : name.substr(dot + 1);
  if (ext == "vert") return GL_VERTEX_SHADER;
  if (ext == "tesc") return GL_TESS_CONTROL_SHADER;
  if (ext == "tese") return GL_TESS_EVALUATION_SHADER;
  if (ext == "geom") return GL_GEOMETRY_SHADER;
  if (ext == "frag") return GL_FRAGMENT_SHADER;
  if (ext == "comp") return GL_COMPUTE_SHADER;
  return 0;
}

namespace {

GLenum stageFromPath(std::string_view path) {
  if (const GLenum stage = stageOfName(path)) return stage;
  throw UsageError("shader '" + std::string(path) +
                   "' has no stage extension (.vert .tesc .tese .geom .frag .comp)");
}

std::string infoLog(GLuint object, bool is_program) {
  GLint length = 0;
  if (is_program)
    glGetProgramiv(object, GL_INFO_LOG_LENGTH, &length);
  else
    glGetShaderiv(object, GL_INFO_LOG_LENGTH, &length);
  std::string log(static_cast<std::size_t>(length > 0 ? length : 0), '\0');
  if (length > 0) {
    if (is_program)
      glGetProgramInfoLog(object, length, nullptr, log.data());
    else
      glGetShaderInfoLog(object, length, nullptr, log.data());
  }
  return log;
}

Shader compile(const ShaderSource& source) {
  Shader shader = createShader(source.stage);
  const char* text = source.text.c_str();
  glShaderSource(shader.id(), 1, &text, nullptr);
  glCompileShader(shader.id());
  GLint ok = GL_FALSE;
  glGetShaderiv(shader.id(), GL_COMPILE_STATUS, &ok);
  if (ok != GL_TRUE) {
    const std::string name = source.files.empty() ? "shader" : source.files.front();
    std::string log = annotateShaderLog(infoLog(shader.id(), false), source.files);
    throw ShaderError(name + " failed to compile:\n" + (log.empty() ? "(the driver gave no log)" : log));
  }
  return shader;
}

}  // namespace

ShaderSource embeddedShaderSource(std::string_view path) {
  return ShaderSource{
      stageFromPath(path), std::string(embeddedShader(path)), {"shaders/" + std::string(path)}};
}

Program buildProgram(std::span<const ShaderSource> stages) {
  std::vector<Shader> shaders;
  shaders.reserve(stages.size());
  for (const ShaderSource& stage : stages) shaders.push_back(compile(stage));
  Program program = createProgram();
  for (const Shader& s : shaders) glAttachShader(program.id(), s.id());
  glLinkProgram(program.id());
  // Detach so the shader objects are freed with their handles, not kept alive by the program.
  for (const Shader& s : shaders) glDetachShader(program.id(), s.id());
  GLint ok = GL_FALSE;
  glGetProgramiv(program.id(), GL_LINK_STATUS, &ok);
  if (ok != GL_TRUE) {
    std::string names;
    for (const ShaderSource& stage : stages) {
      if (!names.empty()) names += " + ";
      names += stage.files.empty() ? "shader" : stage.files.front();
    }
    const std::string log = infoLog(program.id(), true);
    throw ShaderError(names + " failed to link:\n" + (log.empty() ? "(the driver gave no log)" : log));
  }
  return program;
}

GLint programBinaryBytes(const Program& program) {
  if (!(GLAD_GL_VERSION_4_1 || GLAD_GL_ARB_get_program_binary)) return 0;
  GLint bytes = 0;
  glGetProgramiv(program.id(), GL_PROGRAM_BINARY_LENGTH, &bytes);
  return bytes;
}

}  // namespace texbench
