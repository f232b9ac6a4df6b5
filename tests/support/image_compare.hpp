#pragma once
// Image differences over RGB, with thresholds in 8-bit levels (piglit/Magnum style: max and
// mean), and the difference image to keep when a comparison fails.
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>

#include "textures/image.hpp"

namespace texbench::testing {

struct ImageDiff {
  int max = 0;       // largest channel difference
  double mean = 0;   // mean absolute channel difference
  double psnr = std::numeric_limits<double>::infinity();  // dB, 255 peak
};

// The frame's clear colour (technique_program.cpp): pixels no surface covers.
inline constexpr Rgba8 kBackground{20, 23, 28, 255};

// Over every pixel, or with `covered_only` over those where both images show a surface (for
// comparisons with real geometry, whose silhouette per-pixel techniques cannot move).
inline ImageDiff compareImages(const Image& a, const Image& b, bool covered_only = false) {
  ImageDiff d;
  if (a.width != b.width || a.height != b.height) return {255, 255, 0};
  double sum = 0, sq = 0;
  std::size_t n = 0;
  const auto background = [](const Image& img, std::size_t i) {
    return img.rgba[i] == kBackground.r && img.rgba[i + 1] == kBackground.g && img.rgba[i + 2] == kBackground.b;
  };
  for (std::size_t i = 0; i < a.rgba.size(); i += 4) {
    if (covered_only && (background(a, i) || background(b, i))) continue;
    for (std::size_t c = 0; c < 3; ++c) {
      const int e = std::abs(int(a.rgba[i + c]) - int(b.rgba[i + c]));
      d.max = std::max(d.max, e);
      sum += e;
      sq += double(e) * e;
      ++n;
    }
  }
  if (n == 0) return {255, 255, 0};
  d.mean = sum / double(n);
  if (sq > 0) d.psnr = 10.0 * std::log10(255.0 * 255.0 / (sq / double(n)));
  return d;
}

// |a - b| per channel, scaled up 4x so small differences show.
inline Image differenceImage(const Image& a, const Image& b) {
  Image out = Image::blank(a.width, a.height);
  for (std::size_t i = 0; i < a.rgba.size() && i < b.rgba.size(); i += 4) {
    for (std::size_t c = 0; c < 3; ++c)
      out.rgba[i + c] = static_cast<std::uint8_t>(std::min(255, 4 * std::abs(int(a.rgba[i + c]) - int(b.rgba[i + c]))));
    out.rgba[i + 3] = 255;
  }
  return out;
}

}  // namespace texbench::testing
