#include "textures/image_diff.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>

namespace texbench {

ImageDiff compareImages(const Image& a, const Image& b, bool covered_only) {
  const ImageDiff incomparable{255, 255, 0, false};
  if (a.width != b.width || a.height != b.height) return incomparable;
  const auto background = [](const Image& img, std::size_t i) {
    return img.rgba[i] == kBackground.r && img.rgba[i + 1] == kBackground.g && img.rgba[i + 2] == kBackground.b;
  };
  ImageDiff d;
  double sum = 0, sq = 0;
  std::size_t n = 0;
  for (std::size_t i = 0; i + 3 < a.rgba.size(); i += 4) {
    if (covered_only && (background(a, i) || background(b, i))) continue;
    for (std::size_t c = 0; c < 3; ++c) {
      const int e = std::abs(int(a.rgba[i + c]) - int(b.rgba[i + c]));
      d.max = std::max(d.max, e);
      sum += e;
      sq += double(e) * e;
      ++n;
    }
  }
  if (n == 0) return incomparable;
  d.mean = sum / double(n);
  d.psnr = sq > 0 ? 10.0 * std::log10(255.0 * 255.0 / (sq / double(n))) : std::numeric_limits<double>::infinity();
  return d;
}

Image differenceImage(const Image& a, const Image& b) {
  Image out = Image::blank(a.width, a.height);
  for (std::size_t i = 0; i + 3 < a.rgba.size() && i + 3 < b.rgba.size(); i += 4) {
    for (std::size_t c = 0; c < 3; ++c)
      out.rgba[i + c] = static_cast<std::uint8_t>(std::min(255, 4 * std::abs(int(a.rgba[i + c]) - int(b.rgba[i + c]))));
    out.rgba[i + 3] = 255;
  }
  return out;
}

}  // namespace texbench
