#pragma once
// An estimated cost per pixel on each GPU, and it is a model, not a measurement: the straight-line
// (unrolled) program's cost figure (Intel's cycles, AMD's inverse throughput, NVIDIA's
// instructions: vendor_cost.hpp) fitted per step (step_costs.hpp), evaluated at the steps the march
// really takes per covered pixel (a timing run's counting frames, `--count-steps`, which do not
// depend on the rasteriser), divided by the SIMD width (a thread shades that many pixels). Beside
// it, what the CPU renderer that counted the steps measured per fragment. Pure.
#include <string>
#include <string_view>
#include <vector>

#include "compile/step_costs.hpp"

namespace texbench {

inline constexpr const char* kEstimateCsv = "estimate.csv";

struct StepsTaken {
  std::string name, technique, form;
  double linear_mean = 0, binary_mean = 0;  // steps per covered pixel
  double ns_per_fragment = 0;               // the run's measured cost
  std::string renderer;                     // the run's stack label
};

struct PixelEstimate {
  std::string name, technique, form, target, simd;
  double steps_linear = 0, steps_binary = 0;
  double cycles_per_thread = 0, cycles_per_pixel = 0;  // Intel's cycles (empty in the file elsewhere)
  bool has_cycles = false;
  std::string vendor, cost_unit;                      // the vendor's figure (vendor_cost.hpp)
  double cost_per_thread = 0, cost_per_pixel = 0;     // per thread, wave or warp; over its width
  double ns_per_fragment = 0;
  std::string renderer;
};

// One estimate per config counted and target and SIMD width that has an unrolled fit of the same
// technique's fragment program.
std::vector<PixelEstimate> estimatePixels(const StepCostReport& costs, const std::vector<StepsTaken>& steps);

std::string estimateCsv(const std::vector<PixelEstimate>& estimates);

// estimate.csv read back (`texbench frontier`): every row's figures checked, each error naming
// the file, line and column (UsageError). A file written before the vendor columns holds Intel's
// cycles, which are then its cost figure.
std::vector<PixelEstimate> readEstimateCsv(const std::string& path);

// How many pixels one thread of a program shades: its SIMD width, wave or warp ("8", "32");
// Intel's vec4 programs and rows without a width count as 8.
int threadWidth(std::string_view simd);

}  // namespace texbench
