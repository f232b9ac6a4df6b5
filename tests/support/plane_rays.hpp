#pragma once
// CPU oracles' view of the plane: the height field sampled as the GPU samples it (bilinear,
// wrapped), and each pixel's view ray in tangent space, for tests that march a height field on
// the CPU and hold a technique's frame against it.
#include <cmath>

#include <glm/glm.hpp>

#include "render/camera.hpp"
#include "textures/float_image.hpp"

namespace texbench::testing {

// Depth 1 - h, bilinear and wrapped, in GL's orientation (v up; image rows top first).
inline double depthAt(const FloatImage& h, double u, double v) {
  const double x = u * h.width - 0.5, y = (1.0 - v) * h.height - 0.5;
  const int x0 = static_cast<int>(std::floor(x)), y0 = static_cast<int>(std::floor(y));
  const double fx = x - x0, fy = y - y0;
  const auto at = [&](int xx, int yy) { return 1.0 - h.wrapped(xx, yy); };
  return (at(x0, y0) * (1 - fx) + at(x0 + 1, y0) * fx) * (1 - fy) +
         (at(x0, y0 + 1) * (1 - fx) + at(x0 + 1, y0 + 1) * fx) * fy;
}

// A pixel's ray where it meets the plane's top (y = 0): its UV, and the view vector V (surface
// to eye) in the plane's tangent frame (+X, -Z, +Y).
struct PixelRay {
  glm::dvec2 uv;
  glm::dvec3 V;
};

// Pixel (x, y) of a frame x frame image, rows top first, seen from `view`.
inline PixelRay pixelRay(const ViewSetup& view, int x, int y, int frame) {
  const glm::mat4 inverse = glm::inverse(view.view_proj);
  const float f = static_cast<float>(frame);
  const float nx = (static_cast<float>(x) + 0.5f) / f * 2 - 1,
              ny = 1 - (static_cast<float>(y) + 0.5f) / f * 2;
  const glm::vec4 a = inverse * glm::vec4(nx, ny, -1, 1), b = inverse * glm::vec4(nx, ny, 1, 1);
  const glm::vec3 p0 = glm::vec3(a) / a.w, p1 = glm::vec3(b) / b.w;
  const glm::vec3 top = p0 + (p1 - p0) * (p0.y / (p0.y - p1.y));
  const glm::vec3 to_eye = view.eye - top;
  return {{(top.x + 1) / 2, (1 - top.z) / 2}, glm::normalize(glm::dvec3(to_eye.x, -to_eye.z, to_eye.y))};
}

// The light in the plane's tangent frame.
inline glm::dvec3 tangentLight(const ViewSetup& view) {
  return {view.light_dir.x, -view.light_dir.z, view.light_dir.y};
}

}  // namespace texbench::testing
