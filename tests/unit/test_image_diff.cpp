// Image differences against analytic values: identical images, a uniform offset, coverage.
#include <gtest/gtest.h>

#include <cmath>

#include "textures/image_diff.hpp"

namespace texbench {
namespace {

Image pattern(int w, int h, int offset = 0) {
  Image img = Image::blank(w, h);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      std::uint8_t* p = img.pixel(x, y);
      const int v = ((x / 4 + y / 4) % 2 ? 180 : 60) + offset;
      p[0] = p[1] = p[2] = static_cast<std::uint8_t>(v);
      p[3] = 255;
    }
  return img;
}

}  // namespace

TEST(ImageDiff, IdenticalImagesAreInfinitePsnrAndSsimOne) {
  const Image a = pattern(32, 32);
  const ImageDiff d = compareImages(a, a);
  EXPECT_TRUE(std::isinf(d.psnr));
  EXPECT_EQ(d.max, 0);
  EXPECT_DOUBLE_EQ(ssim(a, a), 1.0);
}

TEST(ImageDiff, AUniformOffsetHasItsAnalyticPsnrAndSsim) {
  const Image a = pattern(32, 32), b = pattern(32, 32, 10);
  // Every channel off by 10 levels: PSNR = 20 log10(255 / 10).
  EXPECT_NEAR(compareImages(a, b).psnr, 20 * std::log10(255.0 / 10.0), 1e-9);
  EXPECT_EQ(compareImages(a, b).max, 10);
  // An offset leaves variance and covariance alone: SSIM is the luminance term
  // (2 mx my + C1) / (mx^2 + my^2 + C1), averaged over windows; between its extreme window
  // means (60 and 180) it lies within these bounds.
  const double c1 = 6.5025;
  const auto lum = [&](double m) { return (2 * m * (m + 10) + c1) / (m * m + (m + 10) * (m + 10) + c1); };
  const double s = ssim(a, b);
  EXPECT_GE(s, lum(60) - 1e-9);
  EXPECT_LE(s, lum(180) + 1e-9);
  EXPECT_LT(s, 1.0);
  // Structure destroyed (a flat image against the pattern) scores far lower.
  Image flat = Image::blank(32, 32);
  for (std::size_t i = 0; i < flat.rgba.size(); ++i) flat.rgba[i] = 120;
  EXPECT_LT(ssim(a, flat), 0.2);
}

TEST(ImageDiff, CoverageAndSizes) {
  Image a = pattern(16, 16), b = pattern(16, 16);
  // Paint the right half of b as background with a wrong colour under it in a: not compared.
  for (int y = 0; y < 16; ++y)
    for (int x = 8; x < 16; ++x) {
      std::uint8_t* p = b.pixel(x, y);
      p[0] = kBackground.r, p[1] = kBackground.g, p[2] = kBackground.b;
    }
  EXPECT_FALSE(std::isinf(compareImages(a, b).psnr));
  EXPECT_TRUE(std::isinf(compareImages(a, b, true).psnr));
  EXPECT_EQ(ssim(a, pattern(8, 8)), -1);
  EXPECT_FALSE(compareImages(a, pattern(8, 8)).comparable);
}

}  // namespace texbench
