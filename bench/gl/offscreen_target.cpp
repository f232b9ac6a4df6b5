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
  color_ = storage(GL_RGBA8, spec, spec.samples);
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

Image OffscreenTarget::read() const {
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
  // GL's row 0 is the bottom; flip to top-first in place.
  const std::size_t row = static_cast<std::size_t>(spec_.width) * 4;
  std::vector<std::uint8_t> scratch(row);
  for (int y = 0; y < spec_.height / 2; ++y) {
    std::uint8_t* a = &image.rgba[static_cast<std::size_t>(y) * row];
    std::uint8_t* b = &image.rgba[static_cast<std::size_t>(spec_.height - 1 - y) * row];
    std::memcpy(scratch.data(), a, row);
    std::memcpy(a, b, row);
    std::memcpy(b, scratch.data(), row);
  }
  bind();
  return image;
}

}  // namespace texbench
