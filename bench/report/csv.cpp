#include "report/csv.hpp"

#include <algorithm>
#include <filesystem>
#include <cmath>
#include <cstdio>

#include "core/errors.hpp"

namespace texbench {

std::string formatNumber(double v, const char* fmt) {
  char buf[40];
  std::snprintf(buf, sizeof buf, fmt, v);
  return buf;
}

namespace {

std::string num(double v, const char* fmt = "%.6g") {
  return formatNumber(v, fmt);
}

// Empty, not zero, where a value does not exist (no GPU time, no group ratio, no timing at all).
std::string optional(double v, bool present) {
  return present ? num(v) : "";
}

}  // namespace

std::string csvField(const std::string& value) {
  if (value.find_first_of(",\"\n\r") == std::string::npos) return value;
  std::string out = "\"";
  for (char c : value) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

std::string csvRow(const std::vector<std::string>& fields) {
  std::string out;
  for (std::size_t i = 0; i < fields.size(); ++i) {
    if (i > 0) out += ',';
    out += csvField(fields[i]);
  }
  return out + "\n";
}

const std::vector<std::string>& resultColumns() {
  static const std::vector<std::string> columns = {
      "name", "technique", "form", "mesh", "tessellation", "triangles", "vertices", "texture", "view",
      "linear_steps", "binary_steps", "shadow", "width", "height", "frames", "median_ms", "mean_ms", "min_ms",
      "p95_ms", "stddev_ms", "cv", "ci_low_ms", "ci_high_ms", "timing_source", "gpu_median_ms",
      "cpu_median_ms", "ratio", "ratio_ci_low", "ratio_ci_high", "compile_ms", "program_bytes", "image_hash",
      "status", "error",
      // After the documented core, in this order: more statistics and the group.
      "p5_ms", "p99_ms", "mad_ms", "outliers", "warmup_frames", "group", "index", "repetitions",
      "repetition_cv", "psnr_db", "ssim",
      // Why it costs what it costs (after ssim; runs written before these lack them): steps
      // taken (--count-steps) and work per frame.
      "steps_linear_mean", "steps_linear_p95", "steps_binary_mean", "steps_shadow_mean", "steps_budget",
      "fragments", "vertices_shaded", "ns_per_fragment", "tess_evaluations", "samples_passed", "work_source",
      // The machine's state while it was measured (after work_source; runs before it lack them).
      "load_avg", "other_cpu",
      // After other_cpu (runs before them lack them): the load on the run's own CPUs, and the
      // rounds in which another process took the drawing thread's CPU, and those measured again.
      "other_cpu_own", "rounds_disturbed", "rounds_dropped",
      // After rounds_dropped (runs before them lack them): the cost relative to the run's other
      // configs, round by round, with its interval resampled by rounds (suite/relative_cost.hpp).
      "rel_cost", "rel_ci_low", "rel_ci_high"};
  return columns;
}

std::size_t requiredResultColumns() {
  static const std::size_t n = [] {
    const auto& c = resultColumns();
    return static_cast<std::size_t>(std::find(c.begin(), c.end(), "ssim") - c.begin()) + 1;
  }();
  return n;
}

std::vector<std::string> resultFields(const ConfigResult& r) {
  const bool timed = r.status == Status::ok && !r.cpu_ms.empty();
  const bool grouped = timed && r.spec.group >= 0 && r.ratio > 0;
  return {r.spec.name,
          r.spec.technique,
          r.form,
          r.spec.mesh,
          std::to_string(r.tessellation),
          std::to_string(r.triangles),
          std::to_string(r.vertices),
          r.spec.texture,
          num(r.spec.view),
          std::to_string(r.linear_steps),
          std::to_string(r.binary_steps),
          r.shadow ? "on" : "off",
          std::to_string(r.width),
          std::to_string(r.height),
          std::to_string(r.cpu_ms.size()),
          optional(r.median_ms, timed),
          optional(r.mean_ms, timed),
          optional(r.min_ms, timed),
          optional(r.p95_ms, timed),
          optional(r.stddev_ms, timed),
          optional(r.cv, timed),
          optional(r.ci_low_ms, timed),
          optional(r.ci_high_ms, timed),
          timed ? r.timing_source : "",
          optional(r.gpu_median_ms, timed && r.gpu_median_ms >= 0),
          optional(r.cpu_median_ms, timed),
          optional(r.ratio, grouped),
          optional(r.ratio_ci_low, grouped),
          optional(r.ratio_ci_high, grouped),
          optional(r.compile_ms, r.compile_ms > 0),
          r.program_bytes > 0 ? std::to_string(r.program_bytes) : "",
          r.image_hash,
          std::string(statusName(r.status)),
          r.error,
          optional(r.p5_ms, timed),
          optional(r.p99_ms, timed),
          optional(r.mad_ms, timed),
          timed ? std::to_string(r.outliers) : "",
          timed ? std::to_string(r.warmup_frames) : "",
          r.spec.group >= 0 ? std::to_string(r.spec.group) : "",
          r.spec.index >= 0 ? std::to_string(r.spec.index) : "",
          timed ? std::to_string(r.repetitions) : "",
          optional(r.repetition_cv, timed && r.repetitions > 1),
          r.has_fidelity ? (std::isinf(r.psnr_db) ? std::string("inf") : num(r.psnr_db)) : "",
          r.has_fidelity ? num(r.ssim) : "",
          optional(r.steps_linear_mean, r.has_steps),
          optional(r.steps_linear_p95, r.has_steps),
          optional(r.steps_binary_mean, r.has_steps),
          optional(r.steps_shadow_mean, r.has_steps),
          r.steps_budget,
          r.fragments >= 0 ? std::to_string(r.fragments) : "",
          r.vertices_shaded >= 0 ? std::to_string(r.vertices_shaded) : "",
          optional(r.nsPerFragment(), timed && r.fragments > 0),
          r.tess_evaluations >= 0 ? std::to_string(r.tess_evaluations) : "",
          r.samples_passed >= 0 ? std::to_string(r.samples_passed) : "",
          r.work_source,
          optional(r.load_avg, timed && r.load_avg >= 0),
          optional(r.other_cpu, timed && r.other_cpu >= 0),
          optional(r.other_cpu_own, timed && r.other_cpu_own >= 0),
          timed && r.rounds_disturbed >= 0 ? std::to_string(r.rounds_disturbed) : "",
          timed ? std::to_string(r.rounds_dropped) : "",
          optional(r.rel_cost, timed && r.rel_cost > 0),
          optional(r.rel_ci_low, timed && r.rel_cost > 0),
          optional(r.rel_ci_high, timed && r.rel_cost > 0)};
}

CsvFile::CsvFile(const std::string& path, const std::vector<std::string>& header) : path_(path), out_(path) {
  if (!out_) throw UsageError("cannot write '" + path + "'");
  const std::string text = csvRow(header);
  out_ << text;
  out_.flush();
  if (!out_) throw WriteError("cannot write '" + path_ + "' (disk full?)");
  whole_ = text.size();
}

void CsvFile::row(const std::vector<std::string>& fields) {
  const std::string text = csvRow(fields);
  out_ << text;
  out_.flush();
  if (!out_) {
    out_.close();
    std::error_code ec;
    std::filesystem::resize_file(path_, whole_, ec);  // no half row left behind
    throw WriteError("cannot write '" + path_ + "' (disk full?); it ends at its last whole row");
  }
  whole_ += text.size();
}

const std::vector<std::string>& sampleColumns() {
  static const std::vector<std::string> columns = {"config", "frame", "cpu_ms", "gpu_ms", "repetition",
                                                     "round"};
  return columns;
}

const std::vector<std::string>& roundColumns() {
  static const std::vector<std::string> columns = {"round", "chunk", "configs", "start_s", "speed_index"};
  return columns;
}

void writeSamples(CsvFile& file, const ConfigResult& r) {
  const auto rep = [&](std::size_t i) { return i < r.repetition.size() ? r.repetition[i] : 0; };
  std::size_t frame = 0;  // counts from 0 within each repetition
  for (std::size_t i = 0; i < r.cpu_ms.size(); ++i) {
    if (i > 0 && rep(i) != rep(i - 1)) frame = 0;
    const double g = i < r.gpu_ms.size() ? r.gpu_ms[i] : -1;
    file.row({r.spec.name, std::to_string(frame++), num(r.cpu_ms[i], "%.6f"), g >= 0 ? num(g, "%.6f") : "",
              std::to_string(rep(i)), i < r.round.size() ? std::to_string(r.round[i]) : ""});
  }
}

}  // namespace texbench
