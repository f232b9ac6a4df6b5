#include "gl/offscreen_target.hpp"

#include <cstring>
#include <string>

#include "core/errors.hpp"

namespace texbench {
namespace {

void validate(const TargetSpec& spec, const GlCapabilities& caps) {
  const int limit = caps.max_renderbuffer_size;
  if (spec.width < 1 || spec.height < 1 || spec.width > limit || spec.height > limit) {
    throw UsageError("size " + std::to_string(spec.width) + "x" + std::to_string(spec.height) +
                     " is outside 1.." + std::to_string(limit) + " (this driver's GL_MAX_RENDERBUFFER_SIZE)");
  }
  if (spec.float_color && spec.samples != 0) throw UsageError("a float target is never multisampled");
  if (spec.samples < 0 || spec.samples > caps.max_samples) {
    throw UsageError(std::to_string(spec.samples) + " MSAA samples is outside 0.." +
                     std::to_string(caps.max_samples) + " (this driver's GL_MAX_SAMPLES)");
  }
}

Renderbuffer storage(GLenum format, const TargetSpec& spec, int samples) {
  Renderbuffer rb = createRenderbuffer();
  glBindRenderbuffer(GL_RENDERBUFFER, rb.id());
  glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples, format, spec.width, spec.height);
  return rb;
}

void requireComplete(const char* which) {
  const GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
  if (status != GL_FRAMEBUFFER_COMPLETE) {
    throw GlError(std::string(which) + " framebuffer incomplete (status 0x" + std::to_string(status) + ")");
  }
}

}  // namespace

OffscreenTarget::OffscreenTarget(const TargetSpec& spec, const GlCapabilities& caps) : spec_(spec) {
  validate(spec, caps);
  color_ = storage(spec.float_color ? GL_RGBA32F : GL_RGBA8, spec, spec.samples);
  depth_ = storage(GL_DEPTH_COMPONENT24, spec, spec.samples);
  draw_fbo_ = createFramebuffer();
  glBindFramebuffer(GL_FRAMEBUFFER, draw_fbo_.id());
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, color_.id());
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depth_.id());
  requireComplete("draw");
  if (spec.samples > 0) {
    resolve_color_ = storage(GL_RGBA8, spec, 0);
    resolve_fbo_ = createFramebuffer();
    glBindFramebuffer(GL_FRAMEBUFFER, resolve_fbo_.id());
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, resolve_color_.id());
    requireComplete("resolve");
  }
  bind();
}

void OffscreenTarget::bind() const {
  glBindFramebuffer(GL_FRAMEBUFFER, draw_fbo_.id());
  glViewport(0, 0, spec_.width, spec_.height);
}

namespace {
// GL's row 0 is the bottom; texbench's images are top row first.
template <typename T>
void flipRows(std::vector<T>& pixels, std::size_t row, int height) {
  std::vector<T> scratch(row);
  for (int y = 0; y < height / 2; ++y) {
    T* a = &pixels[static_cast<std::size_t>(y) * row];
    T* b = &pixels[static_cast<std::size_t>(height - 1 - y) * row];
    std::memcpy(scratch.data(), a, row * sizeof(T));
    std::memcpy(a, b, row * sizeof(T));
    std::memcpy(b, scratch.data(), row * sizeof(T));
  }
}
}  // namespace

std::vector<float> OffscreenTarget::readFloats() const {
  if (!spec_.float_color) throw GlError("readFloats on an RGBA8 target");
  glBindFramebuffer(GL_READ_FRAMEBUFFER, draw_fbo_.id());
  glPixelStorei(GL_PACK_ALIGNMENT, 4);
  std::vector<float> out(static_cast<std::size_t>(spec_.width) * static_cast<std::size_t>(spec_.height) * 4);
  glReadPixels(0, 0, spec_.width, spec_.height, GL_RGBA, GL_FLOAT, out.data());
  flipRows(out, static_cast<std::size_t>(spec_.width) * 4, spec_.height);
  bind();
  return out;
}

Image OffscreenTarget::read() const {
  if (spec_.float_color) throw GlError("read (RGBA8) on a float target; use readFloats");
  GLuint source = draw_fbo_.id();
  if (spec_.samples > 0) {
    glBindFramebuffer(GL_READ_FRAMEBUFFER, draw_fbo_.id());
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, resolve_fbo_.id());
    glBlitFramebuffer(0, 0, spec_.width, spec_.height, 0, 0, spec_.width, spec_.height, GL_COLOR_BUFFER_BIT,
                      GL_NEAREST);
    source = resolve_fbo_.id();
  }
  glBindFramebuffer(GL_READ_FRAMEBUFFER, source);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  Image image = Image::blank(spec_.width, spec_.height);
  glReadPixels(0, 0, spec_.width, spec_.height, GL_RGBA, GL_UNSIGNED_BYTE, image.rgba.data());
  flipRows(image.rgba, static_cast<std::size_t>(spec_.width) * 4, spec_.height);
  bind();
  return image;
}

}  // namespace texbench
