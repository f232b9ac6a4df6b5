#include "compile/pixel_estimate.hpp"

#include "report/csv.hpp"

namespace texbench {

std::vector<PixelEstimate> estimatePixels(const StepCostReport& costs, const std::vector<StepsTaken>& steps) {
  std::vector<PixelEstimate> out;
  for (const StepsTaken& s : steps) {
    for (const StepCostRow& c : costs.rows) {
      if (c.technique != s.technique || c.form != "unrolled" || c.stage != "fragment") continue;
      const int width = c.simd == "32" ? 32 : c.simd == "16" ? 16 : 8;
      PixelEstimate e{s.name, s.technique, s.form, c.target, c.simd, s.linear_mean, s.binary_mean};
      e.cycles_per_thread = c.cycles.base + c.cycles.per_linear * s.linear_mean + c.cycles.per_binary * s.binary_mean;
      e.cycles_per_pixel = e.cycles_per_thread / width;
      e.ns_per_fragment = s.ns_per_fragment;
      e.renderer = s.renderer;
      out.push_back(std::move(e));
    }
  }
  return out;
}

std::string estimateCsv(const std::vector<PixelEstimate>& estimates) {
  std::string text = csvRow({"name", "technique", "form", "target", "simd", "steps_linear_mean", "steps_binary_mean",
                             "est_cycles_per_thread", "est_cycles_per_pixel", "cpu_ns_per_fragment", "cpu_renderer"});
  for (const PixelEstimate& e : estimates)
    text += csvRow({e.name, e.technique, e.form, e.target, e.simd, formatNumber(e.steps_linear, "%.4g"),
                    formatNumber(e.steps_binary, "%.4g"), formatNumber(e.cycles_per_thread, "%.5g"),
                    formatNumber(e.cycles_per_pixel, "%.5g"), formatNumber(e.ns_per_fragment, "%.4g"), e.renderer});
  return text;
}

}  // namespace texbench
