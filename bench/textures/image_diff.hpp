#pragma once
// Image differences over RGB: the largest and mean channel difference in 8-bit levels (piglit's
// and Magnum's way of stating tolerances) and PSNR. Used by the gate (a frame that draws
// something else), the fidelity measure and the tests' oracles.
#include "textures/image.hpp"

namespace texbench {

struct ImageDiff {
  int max = 0;      // largest channel difference
  double mean = 0;  // mean absolute channel difference
  double psnr = 0;  // dB, 255 peak; infinite for identical images
  bool comparable = true;  // false: sizes differ, or no pixel to compare
};

// The frame's clear colour (render/technique_program.cpp): pixels no surface covers.
inline constexpr Rgba8 kBackground{20, 23, 28, 255};

// Over every pixel, or with `covered_only` over those where both images show a surface (for
// comparisons with real geometry, whose silhouette per-pixel techniques cannot move). Images of
// different sizes, or with nothing to compare, give comparable = false, max 255, PSNR 0.
ImageDiff compareImages(const Image& a, const Image& b, bool covered_only = false);

// The structural similarity index (Wang, Bovik, Sheikh and Simoncelli 2004) of the images'
// luma (Rec. 601 weights): 11x11 Gaussian windows of sigma 1.5, C1 = (0.01 * 255)^2,
// C2 = (0.03 * 255)^2, averaged over the window centres (with `covered_only`, the centres
// where both images show a surface). 1 for identical images; -1 when sizes differ or nothing
// is compared. For the fidelity measure beside PSNR: it sees structure that PSNR averages away.
double ssim(const Image& a, const Image& b, bool covered_only = false);

// |a - b| per channel, scaled up 4x so small differences show.
Image differenceImage(const Image& a, const Image& b);

}  // namespace texbench
