#pragma once
// The framebuffer every frame renders into: RGBA8 colour and 24-bit depth, W x H, optionally
// multisampled (resolved into a single-sample framebuffer for readback). A float target
// (RGBA32F, never multisampled) holds values that are not colours: the step counts.
#include <vector>

#include "gl/capabilities.hpp"
#include "gl/handles.hpp"
#include "textures/image.hpp"

namespace texbench {

struct TargetSpec {
  int width = 512;
  int height = 512;
  int samples = 0;  // 0 = no MSAA
  bool float_color = false;  // RGBA32F instead of RGBA8
};

class OffscreenTarget {
 public:
  // Throws UsageError when the size or sample count exceeds what the driver allows, GlError
  // when the framebuffer is incomplete.
  OffscreenTarget(const TargetSpec& spec, const GlCapabilities& caps);

  // Binds the framebuffer for drawing and sets the viewport to cover it.
  void bind() const;
  // Resolves (when multisampled) and reads the colour back, top row first.
  Image read() const;
  // A float target's RGBA values, 4 a pixel, top row first.
  std::vector<float> readFloats() const;

  const TargetSpec& spec() const { return spec_; }

 private:
  TargetSpec spec_;
  Framebuffer draw_fbo_;
  Renderbuffer color_;
  Renderbuffer depth_;
  Framebuffer resolve_fbo_;  // only when multisampled
  Renderbuffer resolve_color_;
};

}  // namespace texbench
