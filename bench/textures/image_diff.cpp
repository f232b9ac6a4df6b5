#include "textures/image_diff.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <vector>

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

namespace {

std::vector<double> luma(const Image& img) {
  std::vector<double> out(static_cast<std::size_t>(img.width) * static_cast<std::size_t>(img.height));
  for (std::size_t i = 0; i < out.size(); ++i)
    out[i] = 0.299 * img.rgba[4 * i] + 0.587 * img.rgba[4 * i + 1] + 0.114 * img.rgba[4 * i + 2];
  return out;
}

// Separable Gaussian blur, the window clamped at the borders and renormalised.
std::vector<double> blur(const std::vector<double>& x, int w, int h) {
  constexpr int kRadius = 5;
  constexpr double kSigma = 1.5;
  double kernel[2 * kRadius + 1];
  for (int i = -kRadius; i <= kRadius; ++i) kernel[i + kRadius] = std::exp(-(i * i) / (2 * kSigma * kSigma));
  const auto pass = [&](const std::vector<double>& in, bool horizontal) {
    std::vector<double> out(in.size());
    for (int y = 0; y < h; ++y) {
      for (int x0 = 0; x0 < w; ++x0) {
        double sum = 0, weight = 0;
        for (int k = -kRadius; k <= kRadius; ++k) {
          const int xs = horizontal ? x0 + k : x0, ys = horizontal ? y : y + k;
          if (xs < 0 || xs >= w || ys < 0 || ys >= h) continue;
          sum += kernel[k + kRadius] * in[static_cast<std::size_t>(ys) * static_cast<std::size_t>(w) + static_cast<std::size_t>(xs)];
          weight += kernel[k + kRadius];
        }
        out[static_cast<std::size_t>(y) * static_cast<std::size_t>(w) + static_cast<std::size_t>(x0)] = sum / weight;
      }
    }
    return out;
  };
  return pass(pass(x, true), false);
}

}  // namespace

double ssim(const Image& a, const Image& b, bool covered_only) {
  if (a.width != b.width || a.height != b.height || a.rgba.empty()) return -1;
  const int w = a.width, h = a.height;
  const std::vector<double> x = luma(a), y = luma(b);
  std::vector<double> xx(x.size()), yy(x.size()), xy(x.size());
  for (std::size_t i = 0; i < x.size(); ++i) xx[i] = x[i] * x[i], yy[i] = y[i] * y[i], xy[i] = x[i] * y[i];
  const auto mx = blur(x, w, h), my = blur(y, w, h), sxx = blur(xx, w, h), syy = blur(yy, w, h), sxy = blur(xy, w, h);
  constexpr double c1 = (0.01 * 255) * (0.01 * 255), c2 = (0.03 * 255) * (0.03 * 255);
  double sum = 0;
  std::size_t n = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    if (covered_only) {
      const auto bg = [&](const Image& img) {
        return img.rgba[4 * i] == kBackground.r && img.rgba[4 * i + 1] == kBackground.g &&
               img.rgba[4 * i + 2] == kBackground.b;
      };
      if (bg(a) || bg(b)) continue;
    }
    const double vx = sxx[i] - mx[i] * mx[i], vy = syy[i] - my[i] * my[i], cov = sxy[i] - mx[i] * my[i];
    sum += (2 * mx[i] * my[i] + c1) * (2 * cov + c2) / ((mx[i] * mx[i] + my[i] * my[i] + c1) * (vx + vy + c2));
    ++n;
  }
  return n == 0 ? -1 : sum / static_cast<double>(n);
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
