#include "report/json_report.hpp"

#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>

#include "core/errors.hpp"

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

nlohmann::ordered_json benchmarkEntry(const ConfigResult& r) {
  const bool timed = r.status == "ok" && !r.cpu_ms.empty();
  nlohmann::ordered_json e{{"name", r.spec.name},
                           {"family_index", 0},
                           {"per_family_instance_index", 0},
                           {"run_name", r.spec.name},
                           {"run_type", "iteration"},
                           {"repetitions", 1},
                           {"repetition_index", 0},
                           {"threads", 1},
                           {"iterations", r.cpu_ms.size()},
                           {"real_time", timed ? r.median_ms : 0.0},
                           {"cpu_time", timed ? r.cpu_median_ms : 0.0},
                           {"time_unit", "ms"}};
  if (!timed) {
    e["error_occurred"] = true;
    e["error_message"] = r.status + ": " + r.error;
  }
  e["technique"] = r.spec.technique;
  e["form"] = r.form;
  e["timing_source"] = r.timing_source;
  e["status"] = r.status;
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
  return e;
}

void writeJsonAtomically(const std::string& path, const nlohmann::ordered_json& doc) {
  const std::string temp = path + ".tmp" + std::to_string(::getpid());
  {
    std::ofstream out(temp);
    out << doc.dump(2) << '\n';
    if (!out) {
      std::remove(temp.c_str());
      throw UsageError("cannot write '" + path + "'");
    }
  }
  std::error_code ec;
  std::filesystem::rename(temp, path, ec);
  if (ec) throw UsageError("cannot write '" + path + "': " + ec.message());
}

}  // namespace texbench
