#pragma once
// Move-only owners of GL object names. Each frees its object when it dies; copying is
// impossible, moving hands the name over and leaves 0 behind. They must die before the
// Context that made them (declare them after it).
#include <utility>

#include "gl/gl.hpp"

namespace texbench {

template <typename Traits>
class GlHandle {
 public:
  GlHandle() noexcept = default;
  explicit GlHandle(GLuint id) noexcept : id_(id) {}
  GlHandle(const GlHandle&) = delete;
  GlHandle& operator=(const GlHandle&) = delete;
  GlHandle(GlHandle&& other) noexcept : id_(std::exchange(other.id_, 0)) {}
  GlHandle& operator=(GlHandle&& other) noexcept {
    if (this != &other) {
      reset();
      id_ = std::exchange(other.id_, 0);
    }
    return *this;
  }
  ~GlHandle() { reset(); }

  GLuint id() const noexcept { return id_; }
  explicit operator bool() const noexcept { return id_ != 0; }
  void reset() noexcept {
    if (id_ != 0) Traits::destroy(id_);
    id_ = 0;
  }

 private:
  GLuint id_ = 0;
};

struct BufferTraits {
  static void destroy(GLuint id) noexcept { glDeleteBuffers(1, &id); }
};
struct VertexArrayTraits {
  static void destroy(GLuint id) noexcept { glDeleteVertexArrays(1, &id); }
};
struct TextureTraits {
  static void destroy(GLuint id) noexcept { glDeleteTextures(1, &id); }
};
struct FramebufferTraits {
  static void destroy(GLuint id) noexcept { glDeleteFramebuffers(1, &id); }
};
struct RenderbufferTraits {
  static void destroy(GLuint id) noexcept { glDeleteRenderbuffers(1, &id); }
};
struct ShaderTraits {
  static void destroy(GLuint id) noexcept { glDeleteShader(id); }
};
struct ProgramTraits {
  static void destroy(GLuint id) noexcept { glDeleteProgram(id); }
};
struct QueryTraits {
  static void destroy(GLuint id) noexcept { glDeleteQueries(1, &id); }
};

using Buffer = GlHandle<BufferTraits>;
using VertexArray = GlHandle<VertexArrayTraits>;
using Texture = GlHandle<TextureTraits>;
using Framebuffer = GlHandle<FramebufferTraits>;
using Renderbuffer = GlHandle<RenderbufferTraits>;
using Shader = GlHandle<ShaderTraits>;
using Program = GlHandle<ProgramTraits>;
using Query = GlHandle<QueryTraits>;

// Creation through glGen*/glCreate{Shader,Program}, which GL 3.3 has too (no DSA), so the
// lower-version fallback contexts use the same code. Each throws GlError when GL returns 0.
Buffer createBuffer();
VertexArray createVertexArray();
Texture createTexture();
Framebuffer createFramebuffer();
Renderbuffer createRenderbuffer();
Shader createShader(GLenum stage);
Program createProgram();
Query createQuery();

}  // namespace texbench
