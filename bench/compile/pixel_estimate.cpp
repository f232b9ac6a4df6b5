#include "compile/pixel_estimate.hpp"

#include <algorithm>
#include <string>

#include "report/csv.hpp"

namespace texbench {

std::vector<PixelEstimate> estimatePixels(const StepCostReport& costs, const std::vector<StepsTaken>& steps) {
  std::vector<PixelEstimate> out;
  for (const StepsTaken& s : steps) {
    for (const StepCostRow& c : costs.rows) {
      if (c.technique != s.technique || c.form != "unrolled" || c.stage != "fragment") continue;
      // A thread shades `width` pixels: Intel's SIMD width, AMD's wave, NVIDIA's warp.
      const int width = c.simd == "vec4" || c.simd.empty() ? 8 : std::max(1, std::stoi(c.simd));
      PixelEstimate e{s.name, s.technique, s.form, c.target, c.simd, s.linear_mean, s.binary_mean};
      const auto at = [&](const StepFit& f) { return f.base + f.per_linear * s.linear_mean + f.per_binary * s.binary_mean; };
      e.has_cycles = c.has_cycles;
      e.cycles_per_thread = c.has_cycles ? at(c.cycles) : 0;
      e.cycles_per_pixel = e.cycles_per_thread / width;
      e.vendor = c.vendor;
      e.cost_unit = c.cost_unit;
      e.cost_per_thread = at(c.cost);
      e.cost_per_pixel = e.cost_per_thread / width;
      e.ns_per_fragment = s.ns_per_fragment;
      e.renderer = s.renderer;
      out.push_back(std::move(e));
    }
  }
  return out;
}

std::string estimateCsv(const std::vector<PixelEstimate>& estimates) {
  std::string text = csvRow({"name", "technique", "form", "target", "simd", "steps_linear_mean", "steps_binary_mean",
                             "est_cycles_per_thread", "est_cycles_per_pixel", "cpu_ns_per_fragment", "cpu_renderer",
                             "vendor", "cost_unit", "est_cost_per_thread", "est_cost_per_pixel"});
  for (const PixelEstimate& e : estimates)
    text += csvRow({e.name, e.technique, e.form, e.target, e.simd, formatNumber(e.steps_linear, "%.4g"),
                    formatNumber(e.steps_binary, "%.4g"),
                    e.has_cycles ? formatNumber(e.cycles_per_thread, "%.5g") : "",
                    e.has_cycles ? formatNumber(e.cycles_per_pixel, "%.5g") : "", formatNumber(e.ns_per_fragment, "%.4g"), e.renderer, e.vendor,
                    e.cost_unit, formatNumber(e.cost_per_thread, "%.5g"), formatNumber(e.cost_per_pixel, "%.5g")});
  return text;
}

}  // namespace texbench
