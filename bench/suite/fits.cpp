#include "suite/fits.hpp"

#include <algorithm>
#include <map>
#include <set>

#include "suite/summary.hpp"
#include "timing/statistics.hpp"

namespace texbench {
namespace {

constexpr int kResamples = 1000;

const char* const kSweepFields[] = {"steps", "tess"};

// The canonical name without `field=...` (the series every value of the field shares); empty
// when the name has no such field.
std::string withoutField(const std::string& name, const std::string& field) {
  const std::string key = ":" + field + "=";
  const std::size_t at = name.find(key);
  if (at == std::string::npos) return "";
  const std::size_t end = name.find(':', at + 1);
  return name.substr(0, at) + (end == std::string::npos ? "" : name.substr(end));
}

double xOf(const ConfigResult& r, FitVariable v) {
  switch (v) {
    case FitVariable::steps:
      return r.linear_steps + r.binary_steps + (r.shadow ? r.linear_steps : 0);
    case FitVariable::steps_taken:
      return r.steps_linear_mean + r.steps_binary_mean + r.steps_shadow_mean;
    default:
      return static_cast<double>(r.triangles);
  }
}

// Each config's bootstrap medians (clustered by launch where it had several), replicate k of
// every config then fitted together: the interval of a fit over independent measurements.
void bootstrap(SweepFit& f, const std::vector<const ConfigResult*>& points, std::uint64_t seed) {
  std::vector<std::vector<double>> replicates;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const RepetitionSplit split = splitByRepetition(*points[i]);
    replicates.push_back(clusteredMedianReplicates(split.spans, kResamples, seed + 7919 * (i + 1)));
  }
  std::vector<double> slopes, fixeds, y(points.size());
  for (int k = 0; k < kResamples; ++k) {
    for (std::size_t i = 0; i < points.size(); ++i) y[i] = replicates[i][static_cast<std::size_t>(k)];
    const LineFit line = fitLine(f.x, y);
    slopes.push_back(line.slope);
    fixeds.push_back(line.intercept);
  }
  const Interval s = percentileInterval(slopes, 0.95), c = percentileInterval(fixeds, 0.95);
  f.slope_ci_low = s.low, f.slope_ci_high = s.high;
  f.fixed_ci_low = c.low, f.fixed_ci_high = c.high;
}

SweepFit fitSeries(const std::string& series, std::vector<const ConfigResult*> points, FitVariable v,
                   std::uint64_t seed) {
  std::sort(points.begin(), points.end(),
            [&](const ConfigResult* a, const ConfigResult* b) { return xOf(*a, v) < xOf(*b, v); });
  SweepFit f;
  f.series = series;
  f.technique = points.front()->spec.technique;
  f.form = points.front()->form;
  f.variable = v;
  for (const ConfigResult* r : points) {
    f.configs.push_back(r->spec.name);
    f.x.push_back(xOf(*r, v));
    f.median_ms.push_back(r->median_ms);
  }
  const std::size_t distinct = std::set<double>(f.x.begin(), f.x.end()).size();
  if (distinct < 3) {
    f.note = "fewer than three distinct " + std::string(fitVariableName(v)) + " values (" +
             std::to_string(distinct) + "): no fit";
    return f;
  }
  const LineFit line = fitLine(f.x, f.median_ms);
  f.fitted = true;
  f.fixed_ms = line.intercept;
  f.slope_ms = line.slope;
  f.r2 = line.r2;
  bootstrap(f, points, seed);
  return f;
}

}  // namespace

const char* fitVariableName(FitVariable v) {
  switch (v) {
    case FitVariable::steps:
      return "steps";
    case FitVariable::steps_taken:
      return "steps_taken";
    default:
      return "triangles";
  }
}

std::vector<SweepFit> fitSweeps(const std::vector<ConfigResult>& results, std::uint64_t seed) {
  std::vector<SweepFit> out;
  for (const std::string field : kSweepFields) {
    // Series in the order their first config ran.
    std::vector<std::string> order;
    std::map<std::string, std::vector<const ConfigResult*>> series;
    for (const ConfigResult& r : results) {
      if (r.status != Status::ok || r.cpu_ms.empty()) continue;
      const std::string key = withoutField(r.spec.name, field);
      if (key.empty()) continue;
      auto [it, fresh] = series.try_emplace(key);
      if (fresh) order.push_back(key);
      it->second.push_back(&r);
    }
    for (const std::string& key : order) {
      const auto& points = series[key];
      if (points.size() < 2) continue;  // one config is not a sweep
      if (field == "tess") {
        out.push_back(fitSeries(key, points, FitVariable::triangles, seed));
        continue;
      }
      out.push_back(fitSeries(key, points, FitVariable::steps, seed));
      const bool counted =
          std::all_of(points.begin(), points.end(), [](const ConfigResult* r) { return r->has_steps; });
      if (counted) out.push_back(fitSeries(key, points, FitVariable::steps_taken, seed));
    }
  }
  return out;
}

}  // namespace texbench
