#pragma once
// Cost per step and per triangle: where a run sweeps a config over step counts (or over
// tessellation), a least-squares line through the medians, frame_ms = fixed + slope * x, with
// bootstrap intervals from the samples. Pure: results in, fits out (fits.csv and results.json
// are written from these by report/fits_report.cpp).
#include <cstdint>
#include <string>
#include <vector>

#include "suite/result.hpp"

namespace texbench {

// What a series is swept over:
//  steps        the configured steps per pixel: linear + binary (+ linear again for the shadow march)
//  steps_taken  the steps the pixels actually took (--count-steps): the steps_*_mean summed
//  triangles    the mesh's triangle count, over its tessellations
enum class FitVariable { steps, steps_taken, triangles };
const char* fitVariableName(FitVariable v);

struct SweepFit {
  std::string series;  // the configs' name with the swept field left out
  std::string technique;
  std::string form;
  FitVariable variable = FitVariable::steps;
  std::vector<std::string> configs;  // in order of x
  std::vector<double> x, median_ms;  // a point per config
  bool fitted = false;
  std::string note;  // why there is no fit
  double fixed_ms = 0, slope_ms = 0, r2 = 0;
  double fixed_ci_low = 0, fixed_ci_high = 0, slope_ci_low = 0, slope_ci_high = 0;  // 95%, bootstrap
};

// Every series of `results` (status ok, timed) that sweeps steps (a `steps=` field) or
// tessellation (a `tess=` field), and for step series whose configs all counted steps, the
// same series over steps taken. A series with fewer than three distinct x values is listed
// with a note and no fit. `seed` makes the bootstrap reproducible.
std::vector<SweepFit> fitSweeps(const std::vector<ConfigResult>& results, std::uint64_t seed);

}  // namespace texbench
