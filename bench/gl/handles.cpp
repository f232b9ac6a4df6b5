#include "gl/handles.hpp"

#include <string>

#include "core/errors.hpp"

namespace texbench {
namespace {

template <typename Handle>
Handle generated(void (*gen)(GLsizei, GLuint*), const char* what) {
  GLuint id = 0;
  gen(1, &id);
  if (id == 0) throw GlError(std::string("GL gave no name for a new ") + what);
  return Handle(id);
}

}  // namespace

Buffer createBuffer() {
  return generated<Buffer>(glGenBuffers, "buffer");
}
VertexArray createVertexArray() {
  return generated<VertexArray>(glGenVertexArrays, "vertex array");
}
Texture createTexture() {
  return generated<Texture>(glGenTextures, "texture");
}
Framebuffer createFramebuffer() {
  return generated<Framebuffer>(glGenFramebuffers, "framebuffer");
}
Renderbuffer createRenderbuffer() {
  return generated<Renderbuffer>(glGenRenderbuffers, "renderbuffer");
}
Query createQuery() {
  return generated<Query>(glGenQueries, "query");
}

Shader createShader(GLenum stage) {
  const GLuint id = glCreateShader(stage);
  if (id == 0) throw GlError("glCreateShader failed for stage 0x" + std::to_string(stage));
  return Shader(id);
}

Program createProgram() {
  const GLuint id = glCreateProgram();
  if (id == 0) throw GlError("glCreateProgram failed");
  return Program(id);
}

}  // namespace texbench
