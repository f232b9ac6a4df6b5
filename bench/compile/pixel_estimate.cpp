#include "compile/pixel_estimate.hpp"

#include <algorithm>
#include <cmath>
#include <charconv>
#include <map>
#include <string>
#include <tuple>

#include "compile/compile_files.hpp"
#include "compile/targets.hpp"
#include "compile/vendor_cost.hpp"
#include "core/errors.hpp"
#include "report/csv.hpp"
#include "report/csv_reader.hpp"

namespace texbench {

std::vector<PixelEstimate> estimatePixels(const StepCostReport& costs, const std::vector<StepsTaken>& steps) {
  std::vector<PixelEstimate> out;
  for (const StepsTaken& s : steps) {
    for (const StepCostRow& c : costs.rows) {
      if (c.technique != s.technique || c.form != "unrolled" || c.stage != "fragment") continue;
      // A thread shades `width` pixels: Intel's SIMD width, AMD's wave, NVIDIA's warp.
      const int width = threadWidth(c.simd);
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
      // A fit over few budgets may extrapolate to no cost at all: that is no estimate, and the
      // frontier says the config has none on this target rather than price it at 0 or below.
      if (!(e.cost_per_pixel > 0)) continue;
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

int threadWidth(std::string_view simd) {
  int width = 0;
  const auto [end, ec] = std::from_chars(simd.data(), simd.data() + simd.size(), width);
  if (ec != std::errc() || end != simd.data() + simd.size() || width < 1) return 8;
  return width;
}

std::vector<PixelEstimate> readEstimateCsv(const std::string& path) {
  const CsvTable t = readCsv(path);
  for (const char* col : {"name", "technique", "form", "target", "simd", "steps_linear_mean", "steps_binary_mean",
                          "est_cycles_per_thread", "est_cycles_per_pixel"})
    t.column(col);  // each one missing is refused by name
  const bool vendors = t.has("est_cost_per_pixel");
  std::vector<PixelEstimate> out;
  // One estimate a config, target and width (estimatePixels' loop): a row again is a damaged file.
  std::map<std::tuple<std::string, std::string, std::string>, std::size_t> seen;
  for (std::size_t i = 0; i < t.rows.size(); ++i) {
    const CsvRow row(t, i);
    PixelEstimate e;
    e.name = row.text("name");
    e.technique = row.text("technique");
    e.form = row.text("form");
    e.target = row.text("target");
    e.simd = row.text("simd");
    if (e.name.empty() || e.technique.empty() || e.target.empty()) row.refuse(e.name.empty() ? "name" : e.technique.empty() ? "technique" : "target", "empty");
    row.requireTechniqueOfName();
    // compile.csv's rules for what the estimate was fitted on: a target texbench compiles for,
    // its vendor's, at a width its compiler dispatches.
    const CompileTarget* target = knownTarget(e.target);
    if (target == nullptr) row.refuse("target", "not one texbench compiles for (`texbench info --all` lists them)");
    if (!dispatchWidth(e.simd)) row.refuse("simd", "not a width (1 to 128, a power of two) or vec4");
    const auto figure = [&](const std::string& col) {
      const double v = row.number(col, 0);
      if (row.text(col).empty() || std::fabs(v) > 1e15) row.refuse(col, "not an estimate (-1e15 to 1e15)");
      return v;
    };
    e.steps_linear = row.within("steps_linear_mean", 0, 1e6, "not a mean step count (0 or more)");
    e.steps_binary = row.within("steps_binary_mean", 0, 1e6, "not a mean step count (0 or more)");
    e.has_cycles = !row.text("est_cycles_per_pixel").empty();
    if (e.has_cycles) e.cycles_per_thread = figure("est_cycles_per_thread"), e.cycles_per_pixel = figure("est_cycles_per_pixel");
    if (vendors) {
      e.vendor = row.text("vendor");
      e.cost_unit = row.text("cost_unit");
      e.cost_per_thread = figure("est_cost_per_thread");
      e.cost_per_pixel = figure("est_cost_per_pixel");
    } else {
      if (!e.has_cycles) row.refuse("est_cycles_per_pixel", "empty in a file without est_cost_per_pixel");
      e.vendor = "intel";
      e.cost_unit = "cycles";
      e.cost_per_thread = e.cycles_per_thread;
      e.cost_per_pixel = e.cycles_per_pixel;
    }
    if (!target->vendor.empty() && target->vendor != e.vendor)
      row.refuse("vendor", ("not the vendor of target " + e.target + " (" + std::string(target->vendor) + ")").c_str());
    if (e.cost_unit != costFigure(e.vendor).unit)
      row.refuse("cost_unit", ("not " + e.vendor + "'s cost figure (" + std::string(costFigure(e.vendor).unit) + ")").c_str());
    // The writer keeps only positive estimates (estimatePixels): a cost a pixel is above 0.
    if (!(e.cost_per_pixel > 0 && e.cost_per_thread > 0))
      row.refuse(e.cost_per_pixel > 0 ? "est_cost_per_thread" : "est_cost_per_pixel", "not a cost above 0");
    if (t.has("cpu_renderer")) e.renderer = row.text("cpu_renderer");
    const auto [at, fresh] = seen.try_emplace({e.name, e.target, e.simd}, i);
    if (!fresh)
      throw UsageError(path + ":" + std::to_string(t.lines[i]) + ": the estimate of '" + e.name + "' on " + e.target +
                       " at " + e.simd + " again, first at line " + std::to_string(t.lines[at->second]));
    out.push_back(std::move(e));
  }
  return out;
}

}  // namespace texbench
