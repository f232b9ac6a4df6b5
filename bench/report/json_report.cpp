#include "report/json_report.hpp"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "core/atomic_file.hpp"
#include "core/errors.hpp"
#include "report/csv.hpp"
#include "suite/summary.hpp"
#include "timing/statistics.hpp"
#include "report/json_text.hpp"

namespace texbench {

nlohmann::ordered_json benchmarkContext(const nlohmann::ordered_json& meta) {
  const auto get = [&](const char* k) { return meta.contains(k) ? meta[k] : nlohmann::ordered_json(); };
  return {{"json_schema_version", 1},
          {"date", get("date")},
          {"host_name", get("host")},
          {"executable", get("executable")},
          {"num_cpus", get("cores")},
          {"mhz_per_cpu", get("cpu_mhz")},
          {"cpu_scaling_enabled", false},
          {"caches", get("caches")},
          {"load_avg", get("load_avg")},
          {"library_build_type", get("build_type")},
          {"library_version", get("texbench_version")},
          {"renderer", get("renderer")},
          {"driver", get("version")},
          {"timing_source", get("timing_source")}};
}

namespace {

// A config's strings: in `label`, the one free-text field Google Benchmark's format has, as
// space-separated key=value pairs, because every other key of an entry is read as a number
// (a counter) by the tools that read the format.
std::string label(const ConfigResult& r) {
  std::string out = "technique=" + r.spec.technique;
  const auto add = [&](const char* key, const std::string& value) {
    if (!value.empty()) out += std::string(" ") + key + "=" + value;
  };
  add("form", r.form);
  add("timing_source", r.timing_source);
  add("status", std::string(statusName(r.status)));
  add("image_hash", r.image_hash);
  add("steps_budget", r.has_steps ? r.steps_budget : "");
  add("work_source", r.work_source);
  if (r.has_fidelity && std::isinf(r.psnr_db)) add("psnr_db", "inf");  // JSON has no infinity
  return out;
}

// The counters every entry of a config carries that do not vary between its launches: what it
// drew and the work it did. Numbers only; a value that does not exist is absent, never -1 or 0.
nlohmann::ordered_json constantCounters(const ConfigResult& r) {
  nlohmann::ordered_json c = nlohmann::ordered_json::object();
  if (r.triangles > 0) c["triangles"] = r.triangles;
  if (r.compile_ms > 0) c["compile_ms"] = r.compile_ms;
  if (r.program_bytes > 0) c["program_bytes"] = r.program_bytes;
  if (r.has_fidelity) {
    if (!std::isinf(r.psnr_db)) c["psnr_db"] = r.psnr_db;
    c["ssim"] = r.ssim;
  }
  if (r.has_steps) {
    c["steps_linear_mean"] = r.steps_linear_mean;
    c["steps_linear_p95"] = r.steps_linear_p95;
    c["steps_binary_mean"] = r.steps_binary_mean;
    c["steps_shadow_mean"] = r.steps_shadow_mean;
  }
  if (!r.work_source.empty()) {
    if (r.fragments >= 0) c["fragments"] = r.fragments;
    if (r.vertices_shaded >= 0) c["vertices_shaded"] = r.vertices_shaded;
    if (r.tess_evaluations >= 0) c["tess_evaluations"] = r.tess_evaluations;
    if (r.samples_passed >= 0) c["samples_passed"] = r.samples_passed;
  }
  // The machine's state (over launches, the busiest's): a config's, not a launch's, here.
  if (r.load_avg >= 0) c["load_avg"] = r.load_avg;
  if (r.other_cpu >= 0) c["other_cpu"] = r.other_cpu;
  if (r.other_cpu_own >= 0) c["other_cpu_own"] = r.other_cpu_own;
  if (r.status == Status::ok && r.rounds_disturbed >= 0) c["rounds_disturbed"] = r.rounds_disturbed;
  if (r.status == Status::ok) c["rounds_dropped"] = r.rounds_dropped;
  if (r.rel_cost > 0) {
    c["rel_cost"] = r.rel_cost;
    c["rel_ci_low"] = r.rel_ci_low;
    c["rel_ci_high"] = r.rel_ci_high;
  }
  return c;
}

// The timing counters of one set of frames (a whole config, or one launch of it).
struct FramesSummary {
  std::size_t frames = 0;
  double median_ms = 0, ci_low_ms = 0, ci_high_ms = 0, cv = 0, cpu_median_ms = 0;
  double gpu_median_ms = -1;  // -1: no GPU time
};

nlohmann::ordered_json timingCounters(const FramesSummary& f, const ConfigResult& r) {
  nlohmann::ordered_json c = nlohmann::ordered_json::object();
  c["frames"] = f.frames;
  c["median_ms"] = f.median_ms;
  c["ci_low_ms"] = f.ci_low_ms;
  c["ci_high_ms"] = f.ci_high_ms;
  c["cv"] = f.cv;
  if (f.gpu_median_ms >= 0) c["gpu_median_ms"] = f.gpu_median_ms;
  if (r.spec.group >= 0 && r.ratio > 0) {
    c["ratio"] = r.ratio;
    c["ratio_ci_low"] = r.ratio_ci_low;
    c["ratio_ci_high"] = r.ratio_ci_high;
  }
  if (r.fragments > 0) c["ns_per_fragment"] = nsPerFragment(f.median_ms, r.fragments);
  return c;
}

nlohmann::ordered_json entry(const ConfigResult& r, const std::string& name, const char* run_type, int index) {
  return {{"name", name},
          {"family_index", std::max(r.spec.index, 0)},
          {"per_family_instance_index", 0},
          {"run_name", r.spec.name},
          {"run_type", run_type},
          {"repetitions", r.repetitions},
          {"repetition_index", index},
          {"threads", 1}};
}

void addTimes(nlohmann::ordered_json& e, std::size_t iterations, double real_time, double cpu_time) {
  e["iterations"] = iterations;
  e["real_time"] = real_time;
  e["cpu_time"] = cpu_time;
  e["time_unit"] = "ms";
}

void addCounters(nlohmann::ordered_json& e, const nlohmann::ordered_json& counters) {
  for (const auto& [key, value] : counters.items()) e[key] = value;
}

// One launch's frames of a config measured in repetitions, summarised as the whole config is.
FramesSummary launchSummary(std::span<const double> reported, std::span<const double> wall,
                            std::span<const double> gpu) {
  FramesSummary f;
  f.frames = reported.size();
  f.median_ms = median(reported);
  f.cpu_median_ms = median(wall);
  if (reported.size() >= 10) {
    const Interval ci = medianCiOrderStatistics(reported);
    f.ci_low_ms = ci.low;
    f.ci_high_ms = ci.high;
  } else {
    f.ci_low_ms = f.ci_high_ms = f.median_ms;
  }
  f.cv = reported.size() > 1 ? cv(reported) : 0;
  std::vector<double> g;
  for (double v : gpu)
    if (v >= 0) g.push_back(v);
  if (!g.empty() && g.size() == reported.size()) f.gpu_median_ms = median(g);
  return f;
}

// Each numeric counter of the launches' entries aggregated across them, as Google Benchmark
// aggregates user counters (its mean, median, stddev and cv of the per-repetition values).
nlohmann::ordered_json aggregateCounters(const std::vector<nlohmann::ordered_json>& launches,
                                         double (*statistic)(std::span<const double>)) {
  nlohmann::ordered_json out = nlohmann::ordered_json::object();
  for (const auto& [key, first] : launches.front().items()) {
    std::vector<double> values;
    for (const auto& l : launches)
      if (l.contains(key) && l[key].is_number()) values.push_back(l[key].get<double>());
    if (values.size() != launches.size()) continue;
    const double v = statistic(values);
    if (std::isfinite(v)) out[key] = v;  // the cv of a counter that is 0 in every launch has none
  }
  return out;
}

double medianOf(std::span<const double> x) { return median(x); }
double meanOf(std::span<const double> x) { return mean(x); }
double stddevOf(std::span<const double> x) { return x.size() > 1 ? stddev(x) : 0.0; }
double cvOf(std::span<const double> x) { return x.size() > 1 ? cv(x) : 0.0; }

}  // namespace

nlohmann::ordered_json benchmarkEntries(const ConfigResult& r) {
  nlohmann::ordered_json out = nlohmann::ordered_json::array();
  const bool timed = r.status == Status::ok && !r.cpu_ms.empty();
  const nlohmann::ordered_json constants = constantCounters(r);
  if (!timed) {
    // As Google Benchmark writes an error: no time at all, so that no reader takes one of 0 ms.
    nlohmann::ordered_json e = entry(r, r.spec.name, "iteration", 0);
    e["error_occurred"] = true;
    e["error_message"] = std::string(statusName(r.status)) + ": " + r.error;
    e["label"] = label(r);
    addCounters(e, constants);
    out.push_back(e);
    return out;
  }
  if (r.repetitions <= 1) {
    nlohmann::ordered_json e = entry(r, r.spec.name, "iteration", 0);
    addTimes(e, r.cpu_ms.size(), r.median_ms, r.cpu_median_ms);
    e["label"] = label(r);
    addCounters(e, constants);
    addCounters(e, timingCounters({r.cpu_ms.size(), r.median_ms, r.ci_low_ms, r.ci_high_ms, r.cv, r.cpu_median_ms,
                                   r.gpu_median_ms},
                                  r));
    out.push_back(e);
    return out;
  }
  // As Google Benchmark writes repetitions: one iteration entry per launch with that launch's
  // figures, then the aggregates of the launches' values (times and counters alike).
  const RepetitionSplit split = splitByRepetition(r);
  std::vector<double> reported, wall;
  std::vector<nlohmann::ordered_json> launch_counters;
  std::size_t offset = 0;
  for (std::size_t k = 0; k < split.spans.size(); ++k) {
    const std::size_t n = split.spans[k].size();
    const std::span<const double> cpu(r.cpu_ms.data() + offset, n);
    const std::span<const double> gpu = r.gpu_ms.size() == r.cpu_ms.size()
                                            ? std::span<const double>(r.gpu_ms.data() + offset, n)
                                            : std::span<const double>();
    offset += n;
    const FramesSummary f = launchSummary(split.spans[k], cpu, gpu);
    reported.push_back(f.median_ms);
    wall.push_back(f.cpu_median_ms);
    nlohmann::ordered_json counters = constants;
    addCounters(counters, timingCounters(f, r));
    nlohmann::ordered_json e = entry(r, r.spec.name, "iteration", static_cast<int>(k));
    addTimes(e, n, f.median_ms, f.cpu_median_ms);
    e["label"] = label(r);
    addCounters(e, counters);
    out.push_back(e);
    launch_counters.push_back(std::move(counters));
  }
  const auto aggregate = [&](const char* what, const char* unit, double (*statistic)(std::span<const double>)) {
    nlohmann::ordered_json e = entry(r, r.spec.name + "_" + what, "aggregate", 0);
    e.erase("repetition_index");
    e["aggregate_name"] = what;
    e["aggregate_unit"] = unit;
    addTimes(e, split.spans.size(), statistic(reported), statistic(wall));
    e["label"] = label(r);
    addCounters(e, aggregateCounters(launch_counters, statistic));
    out.push_back(e);
  };
  aggregate("mean", "time", meanOf);
  aggregate("median", "time", medianOf);
  aggregate("stddev", "time", stddevOf);
  aggregate("cv", "percentage", cvOf);
  return out;
}

nlohmann::ordered_json totalsJson(const RunTotals& t) {
  nlohmann::ordered_json j{{"setup_s", t.setup_s}, {"warmup_s", t.warmup_s}, {"measure_s", t.measure_s},
                           {"final_s", t.final_s}, {"frame_s", t.frame_s},   {"frames", t.frames},
                           {"statistics_s", t.statistics_s}};
  if (t.frames > 0) j["overhead_ms_per_frame"] = t.overheadMsPerFrame();
  if (t.launches > 0) {
    j["launches"] = t.launches;
    j["launch_s"] = t.launch_s;
  }
  return j;
}

RunTotals totalsFromJson(const nlohmann::ordered_json& j) {
  RunTotals t;
  if (j.is_null()) return t;  // a run from before the totals
  if (!j.is_object()) throw UsageError("meta.json's 'totals' holds " + quoteValue(j.dump()) + ", not an object");
  // Each as totalsJson writes it: seconds and counts, never negative, never past what a double
  // holds exactly (2^53), or the cast below would be undefined and the merge's sums nonsense.
  const auto number = [&](const char* key, double hi) {
    if (!j.contains(key)) return 0.0;
    const auto& v = j[key];
    if (!v.is_number() || !(v.get<double>() >= 0) || v.get<double>() > hi)
      throw UsageError("totals." + std::string(key) + " holds " + quoteValue(v.dump()) +
                       ", not a figure in 0.." + formatNumber(hi, "%.6g"));
    return v.get<double>();
  };
  const auto count = [&](const char* key, double hi) {
    const double v = number(key, hi);
    if (v != std::floor(v))
      throw UsageError("totals." + std::string(key) + " holds " + quoteValue(j[key].dump()) +
                       ", not a whole number");
    return v;
  };
  constexpr double kSeconds = 1e9;  // 30 years: far beyond any run, far inside a double
  t.setup_s = number("setup_s", kSeconds);
  t.warmup_s = number("warmup_s", kSeconds);
  t.measure_s = number("measure_s", kSeconds);
  t.final_s = number("final_s", kSeconds);
  t.frame_s = number("frame_s", kSeconds);
  t.statistics_s = number("statistics_s", kSeconds);
  t.frames = static_cast<std::size_t>(count("frames", 9007199254740992.0));
  t.launches = static_cast<int>(count("launches", 2147483647.0));
  t.launch_s = number("launch_s", kSeconds);
  return t;
}

void writeJsonAtomically(const std::string& path, const nlohmann::ordered_json& doc) {
  writeFileAtomically(path, jsonText(doc) + "\n");
}

}  // namespace texbench
