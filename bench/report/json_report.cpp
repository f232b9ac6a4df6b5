#include "report/json_report.hpp"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "core/atomic_file.hpp"
#include "core/errors.hpp"
#include "suite/summary.hpp"
#include "timing/statistics.hpp"

namespace texbench {

nlohmann::ordered_json benchmarkContext(const nlohmann::ordered_json& meta) {
  const auto get = [&](const char* k) { return meta.contains(k) ? meta[k] : nlohmann::ordered_json(); };
  return {{"date", get("date")},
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

// texbench's own fields, the same on every entry of a config.
void addCounters(nlohmann::ordered_json& e, const ConfigResult& r) {
  e["technique"] = r.spec.technique;
  e["form"] = r.form;
  e["timing_source"] = r.timing_source;
  e["status"] = statusName(r.status);
  e["triangles"] = r.triangles;
  e["frames"] = r.cpu_ms.size();
  e["median_ms"] = r.median_ms;
  e["ci_low_ms"] = r.ci_low_ms;
  e["ci_high_ms"] = r.ci_high_ms;
  e["cv"] = r.cv;
  e["gpu_median_ms"] = r.gpu_median_ms;
  e["compile_ms"] = r.compile_ms;
  e["program_bytes"] = r.program_bytes;
  if (r.spec.group >= 0 && r.ratio > 0) {
    e["ratio"] = r.ratio;
    e["ratio_ci_low"] = r.ratio_ci_low;
    e["ratio_ci_high"] = r.ratio_ci_high;
  }
  e["image_hash"] = r.image_hash;
  if (r.has_fidelity) {
    e["psnr_db"] = std::isinf(r.psnr_db) ? nlohmann::ordered_json("inf") : nlohmann::ordered_json(r.psnr_db);
    e["ssim"] = r.ssim;
  }
  if (r.has_steps) {
    e["steps_linear_mean"] = r.steps_linear_mean;
    e["steps_linear_p95"] = r.steps_linear_p95;
    e["steps_binary_mean"] = r.steps_binary_mean;
    e["steps_shadow_mean"] = r.steps_shadow_mean;
    e["steps_budget"] = r.steps_budget;
  }
  if (!r.work_source.empty()) {
    e["work_source"] = r.work_source;
    e["fragments"] = r.fragments;
    if (r.vertices_shaded >= 0) e["vertices_shaded"] = r.vertices_shaded;
    if (r.tess_evaluations >= 0) e["tess_evaluations"] = r.tess_evaluations;
    e["samples_passed"] = r.samples_passed;
    if (r.fragments > 0 && r.status == Status::ok) e["ns_per_fragment"] = r.nsPerFragment();
  }
}

nlohmann::ordered_json entry(const ConfigResult& r, const std::string& name, const char* run_type, int index,
                             std::size_t iterations, double real_time, double cpu_time) {
  return {{"name", name},
          {"family_index", std::max(r.spec.index, 0)},
          {"per_family_instance_index", 0},
          {"run_name", r.spec.name},
          {"run_type", run_type},
          {"repetitions", r.repetitions},
          {"repetition_index", index},
          {"threads", 1},
          {"iterations", iterations},
          {"real_time", real_time},
          {"cpu_time", cpu_time},
          {"time_unit", "ms"}};
}

}  // namespace

nlohmann::ordered_json benchmarkEntries(const ConfigResult& r) {
  nlohmann::ordered_json out = nlohmann::ordered_json::array();
  const bool timed = r.status == Status::ok && !r.cpu_ms.empty();
  if (!timed) {
    nlohmann::ordered_json e = entry(r, r.spec.name, "iteration", 0, 0, 0.0, 0.0);
    e["error_occurred"] = true;
    e["error_message"] = std::string(statusName(r.status)) + ": " + r.error;
    addCounters(e, r);
    out.push_back(e);
    return out;
  }
  if (r.repetitions <= 1) {
    nlohmann::ordered_json e = entry(r, r.spec.name, "iteration", 0, r.cpu_ms.size(), r.median_ms, r.cpu_median_ms);
    addCounters(e, r);
    out.push_back(e);
    return out;
  }
  // As Google Benchmark writes repetitions: one iteration entry per launch, then aggregates.
  const RepetitionSplit split = splitByRepetition(r);
  std::vector<double> reported, wall;
  std::size_t offset = 0;
  for (std::size_t k = 0; k < split.spans.size(); ++k) {
    const std::span<const double> cpu(r.cpu_ms.data() + offset, split.spans[k].size());
    offset += cpu.size();
    reported.push_back(median(split.spans[k]));
    wall.push_back(median(cpu));
    nlohmann::ordered_json e =
        entry(r, r.spec.name, "iteration", static_cast<int>(k), cpu.size(), reported.back(), wall.back());
    addCounters(e, r);
    out.push_back(e);
  }
  const auto aggregate = [&](const char* what, const char* unit, double real_time, double cpu_time) {
    nlohmann::ordered_json e =
        entry(r, r.spec.name + "_" + what, "aggregate", 0, split.spans.size(), real_time, cpu_time);
    e.erase("repetition_index");
    e["aggregate_name"] = what;
    e["aggregate_unit"] = unit;
    addCounters(e, r);
    out.push_back(e);
  };
  aggregate("mean", "time", mean(reported), mean(wall));
  aggregate("median", "time", median(reported), median(wall));
  aggregate("stddev", "time", stddev(reported), stddev(wall));
  aggregate("cv", "percentage", cv(reported), cv(wall));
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
  const auto number = [&](const char* key) {
    return j.is_object() && j.contains(key) && j[key].is_number() ? j[key].get<double>() : 0.0;
  };
  RunTotals t;
  t.setup_s = number("setup_s");
  t.warmup_s = number("warmup_s");
  t.measure_s = number("measure_s");
  t.final_s = number("final_s");
  t.frame_s = number("frame_s");
  t.statistics_s = number("statistics_s");
  t.frames = static_cast<std::size_t>(number("frames"));
  t.launches = static_cast<int>(number("launches"));
  t.launch_s = number("launch_s");
  return t;
}

void writeJsonAtomically(const std::string& path, const nlohmann::ordered_json& doc) {
  writeFileAtomically(path, doc.dump(2) + "\n");
}

}  // namespace texbench
