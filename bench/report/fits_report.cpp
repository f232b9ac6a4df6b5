#include "report/fits_report.hpp"

#include "report/csv.hpp"

namespace texbench {
namespace {

std::string joined(const std::vector<double>& v) {
  std::string out;
  for (double x : v) out += (out.empty() ? "" : ";") + formatNumber(x, "%.6g");
  return out;
}

std::string joined(const std::vector<std::string>& v) {
  std::string out;
  for (const std::string& s : v) out += (out.empty() ? "" : ";") + s;
  return out;
}

}  // namespace

const std::vector<std::string>& fitColumns() {
  static const std::vector<std::string> columns = {
      "series",        "technique", "form",         "variable",      "points",   "x",
      "median_ms",     "fixed_ms",  "fixed_ci_low", "fixed_ci_high", "slope_ms", "slope_ci_low",
      "slope_ci_high", "r2",        "configs",      "note"};
  return columns;
}

std::vector<std::string> fitFields(const SweepFit& f) {
  const auto num = [&](double v) { return f.fitted ? formatNumber(v, "%.6g") : std::string(); };
  return {f.series,
          f.technique,
          f.form,
          fitVariableName(f.variable),
          std::to_string(f.x.size()),
          joined(f.x),
          joined(f.median_ms),
          num(f.fixed_ms),
          num(f.fixed_ci_low),
          num(f.fixed_ci_high),
          num(f.slope_ms),
          num(f.slope_ci_low),
          num(f.slope_ci_high),
          num(f.r2),
          joined(f.configs),
          f.note};
}

std::string fitsCsv(const std::vector<SweepFit>& fits) {
  std::string out = csvRow(fitColumns());
  for (const SweepFit& f : fits) out += csvRow(fitFields(f));
  return out;
}

nlohmann::ordered_json fitEntries(const std::vector<SweepFit>& fits) {
  nlohmann::ordered_json out = nlohmann::ordered_json::array();
  for (const SweepFit& f : fits) {
    if (!f.fitted) continue;
    const std::string what = std::string("slope_per_") + (f.variable == FitVariable::triangles ? "triangle"
                                                          : f.variable == FitVariable::steps   ? "step"
                                                                                             : "step_taken");
    out.push_back({{"name", f.series + "/" + what},
                   {"run_name", f.series},
                   {"run_type", "aggregate"},
                   {"aggregate_name", what},
                   {"aggregate_unit", "time"},
                   {"iterations", f.x.size()},
                   {"real_time", f.slope_ms},
                   {"cpu_time", f.slope_ms},
                   {"time_unit", "ms"},
                   {"label", "technique=" + f.technique + (f.form.empty() ? "" : " form=" + f.form) +
                                 " variable=" + std::string(fitVariableName(f.variable))},
                   {"fixed_ms", f.fixed_ms},
                   {"fixed_ci_low", f.fixed_ci_low},
                   {"fixed_ci_high", f.fixed_ci_high},
                   {"slope_ms", f.slope_ms},
                   {"slope_ci_low", f.slope_ci_low},
                   {"slope_ci_high", f.slope_ci_high},
                   {"r2", f.r2},
                   {"points", f.x.size()}});
  }
  return out;
}

}  // namespace texbench
