#include "report/run_reader.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>

#include "core/errors.hpp"
#include "core/input_file.hpp"
#include "report/csv.hpp"
#include "report/csv_reader.hpp"
#include "report/json_input.hpp"
#include "report/meta_check.hpp"
#include "render/camera.hpp"
#include "suite/config_spec.hpp"
#include "suite/summary.hpp"
#include "timing/statistics.hpp"

namespace texbench {
namespace {

using Row = CsvRow;

// A config's name says its technique, mesh and view (config_spec.cpp writes it from them): a
// row whose columns say otherwise is not one texbench wrote, and a frontier or a claim would
// file it under the wrong scene.
void requireNameAgrees(const Row& row, const ConfigResult& r) {
  const std::string& name = r.spec.name;
  if (name.empty()) row.refuse("name", "not a config name");
  row.requireTechniqueOfName();
  if (const std::string mesh = nameField(name, "mesh"); !mesh.empty() && mesh != r.spec.mesh)
    row.refuse("mesh", ("not the mesh config '" + name + "' names").c_str());
  if (const std::string view = nameField(name, "view"); !view.empty() && view != row.text("view"))
    row.refuse("view", ("not the view config '" + name + "' names").c_str());
}

// A timed config's frame-time figures (results.csv's summary of samples.csv): 0 to an hour,
// the median above 0, as samples.csv's own frame times are (csv_reader.hpp's frameTime).
void requireFrameFigures(const Row& row, const ConfigResult& r) {
  static const char* const kFigures[] = {"mean_ms", "min_ms", "p5_ms", "p95_ms", "p99_ms", "stddev_ms",
                                         "mad_ms", "ci_low_ms", "ci_high_ms", "cpu_median_ms"};
  for (const char* col : kFigures)
    if (row.has(col)) row.within(col, 0, 3.6e6, "not a frame-time figure (0 to 3.6e6 ms)");
  if (!(r.median_ms >= 1e-6 && r.median_ms <= 3.6e6)) row.refuse("median_ms", "not a frame time (1e-6 to 3.6e6 ms where timed, else 0)");
}

ConfigResult resultOf(const Row& row, double cores) {
  ConfigResult r;
  r.spec.name = row.text("name");
  r.spec.technique = row.text("technique");
  r.spec.mesh = row.text("mesh");
  r.spec.texture = row.text("texture");
  r.spec.view = row.within("view", 0, kMaxViewDegrees, "not a view (0 to 89 degrees)");
  requireNameAgrees(row, r);
  r.spec.group = static_cast<int>(row.integer("group", -1, -1));
  r.spec.index = static_cast<int>(row.integer("index", -1, -1));
  const std::string status = row.text("status");
  const std::optional<Status> parsed = parseStatus(status);
  if (!parsed)
    throw UsageError("config '" + r.spec.name + "' has status '" + status + "' (ok, failed or skipped expected)");
  r.status = *parsed;
  r.error = row.text("error");
  r.form = row.text("form");
  r.tessellation = static_cast<int>(row.integer("tessellation"));
  r.triangles = static_cast<std::uint64_t>(row.integer("triangles", 0, 0, Row::kCountMax));
  r.vertices = static_cast<std::uint64_t>(row.integer("vertices", 0, 0, Row::kCountMax));
  r.linear_steps = static_cast<int>(row.integer("linear_steps"));
  r.binary_steps = static_cast<int>(row.integer("binary_steps"));
  r.shadow = row.text("shadow") == "on";
  r.width = static_cast<int>(row.integer("width"));
  r.height = static_cast<int>(row.integer("height"));
  r.program_bytes = row.integer("program_bytes", 0, 0, Row::kCountMax);
  r.image_hash = row.text("image_hash");
  r.warmup_frames = static_cast<int>(row.integer("warmup_frames"));
  r.frames_read = row.integer("frames", 0, 0, Row::kCountMax);
  r.timing_source = row.text("timing_source");
  // The clock a timed config's figures come from (resultFields: status ok with frames); one not
  // timed (failed or skipped, frames or none) has none written.
  const bool timed = r.status == Status::ok && row.text("frames") != "0";
  if (!(r.timing_source == "cpu-wall" || r.timing_source == "gpu-query" || (r.timing_source.empty() && !timed)))
    row.refuse("timing_source", timed ? "not a clock (cpu-wall or gpu-query)" : "not a clock (cpu-wall, gpu-query or empty)");
  r.median_ms = row.within("median_ms", 0, 3.6e6, "not a frame time (1e-6 to 3.6e6 ms where timed, else 0)");
  r.mean_ms = row.number("mean_ms");
  r.min_ms = row.number("min_ms");
  r.p5_ms = row.number("p5_ms");
  r.p95_ms = row.number("p95_ms");
  r.p99_ms = row.number("p99_ms");
  r.stddev_ms = row.number("stddev_ms");
  r.cv = row.within("cv", 0, 1e6, "not a coefficient of variation (0 or more)");
  r.mad_ms = row.number("mad_ms");
  r.ci_low_ms = row.number("ci_low_ms");
  r.ci_high_ms = row.number("ci_high_ms");
  r.cpu_median_ms = row.number("cpu_median_ms");
  r.gpu_median_ms = row.number("gpu_median_ms", -1);
  if (r.gpu_median_ms != -1) row.within("gpu_median_ms", 0, 3.6e6, "not a frame time (0 to 3.6e6 ms) or empty");
  r.compile_ms = row.within("compile_ms", 0, 3.6e6, "not a compile time (0 to 3.6e6 ms)");
  if (timed) requireFrameFigures(row, r);
  r.outliers = static_cast<int>(row.integer("outliers"));
  r.ratio = row.number("ratio");
  r.ratio_ci_low = row.number("ratio_ci_low");
  r.ratio_ci_high = row.number("ratio_ci_high");
  r.repetitions = static_cast<int>(row.integer("repetitions", 1, 1));
  r.repetition_cv = row.number("repetition_cv");
  // Fidelity: empty when not measured; "inf" for a frame identical to its reference.
  r.has_fidelity = !row.text("psnr_db").empty();
  // A PSNR of images in 0..1 is above 0 dB (a mean squared error under 1) and, short of
  // identical ("inf"), within 200 dB, the range --min-psnr takes; an SSIM is in -1..1.
  r.psnr_db = row.text("psnr_db") == "inf" ? std::numeric_limits<double>::infinity()
                                            : row.within("psnr_db", 0, 200, "not a PSNR (above 0, to 200 dB, or inf)");
  if (r.has_fidelity && !(r.psnr_db > 0)) row.refuse("psnr_db", "not a PSNR (above 0, to 200 dB, or inf)");
  r.ssim = row.within("ssim", -1, 1, "not an SSIM (-1 to 1)");
  if (!row.has("steps_budget")) return r;  // a run from before the work and step columns
  r.has_steps = !row.text("steps_linear_mean").empty();
  r.steps_linear_mean = row.number("steps_linear_mean");
  r.steps_linear_p95 = row.number("steps_linear_p95");
  r.steps_binary_mean = row.number("steps_binary_mean");
  r.steps_shadow_mean = row.number("steps_shadow_mean");
  r.steps_budget = row.text("steps_budget");
  r.fragments = row.integer("fragments", -1, -1, Row::kCountMax);
  r.vertices_shaded = row.integer("vertices_shaded", -1, -1, Row::kCountMax);
  r.tess_evaluations = row.integer("tess_evaluations", -1, -1, Row::kCountMax);
  r.samples_passed = row.integer("samples_passed", -1, -1, Row::kCountMax);
  r.work_source = row.text("work_source");
  if (!row.has("other_cpu")) return r;  // a run from before the machine-state columns
  // Cores' worth of others' CPU time: -1 (not measured) up to the machine's cores, with room
  // for the sampling's rounding; a load average has no such bound but a sign.
  const std::string over_cores = "not -1 or a share of the machine's " + formatNumber(cores, "%g") + " cores";
  r.load_avg = row.within("load_avg", -1, 1e6, "not a load average (-1 or 0 and more)", -1);
  r.other_cpu = row.within("other_cpu", -1, cores * 1.1, over_cores, -1);
  if (!row.has("other_cpu_own")) return r;  // a run from before the own-CPU columns
  r.other_cpu_own = row.within("other_cpu_own", -1, cores * 1.1, over_cores, -1);
  r.rounds_disturbed = static_cast<int>(row.integer("rounds_disturbed", -1, -1));
  r.rounds_dropped = static_cast<int>(row.integer("rounds_dropped"));
  if (!row.has("rel_cost")) return r;  // a run from before the relative costs
  r.rel_cost = row.number("rel_cost");
  r.rel_ci_low = row.number("rel_ci_low");
  r.rel_ci_high = row.number("rel_ci_high");
  // Empty, or a positive cost inside its positive interval: claims and the matrix divide by it.
  const bool empty = row.text("rel_cost").empty() && row.text("rel_ci_low").empty() && row.text("rel_ci_high").empty();
  if (!empty && !(r.rel_cost > 0 && std::isfinite(r.rel_cost) && r.rel_ci_low > 0 && r.rel_ci_low <= r.rel_cost &&
                  r.rel_cost <= r.rel_ci_high && std::isfinite(r.rel_ci_high)))
    throw UsageError("config '" + r.spec.name + "' has rel_cost '" + row.text("rel_cost") + "' with interval [" +
                     row.text("rel_ci_low") + ", " + row.text("rel_ci_high") +
                     "]: a relative cost is a positive number inside its interval, or empty");
  return r;
}

nlohmann::ordered_json readMeta(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::exists(std::filesystem::symlink_status(path, ec)))
    throw UsageError("cannot read '" + path + "'; is the directory one that `texbench run` wrote?");
  return readJsonObject(path, "is it a meta.json texbench wrote?");
}

// A measured config's median_ms is the median of its samples of the reported clock: the two
// files are written from the same frames, so a difference beyond the files' rounding (%.6g
// against %.6f) means they are not one run's, or were edited, and no figure of either can be
// trusted.
void requireMedianOfSamples(const ConfigResult& r, const std::string& path) {
  if (r.status != Status::ok || r.cpu_ms.empty()) return;
  if (reportsGpu(r) && std::find(r.gpu_ms.begin(), r.gpu_ms.end(), -1.0) != r.gpu_ms.end())
    throw UsageError(path + ": config '" + r.spec.name +
                     "' reports gpu-query times but samples.csv lacks a frame's gpu_ms");
  const double of_samples = median(splitByRepetition(r).values);
  if (std::abs(of_samples - r.median_ms) > 1e-5 * std::abs(of_samples) + 1e-6) {
    throw UsageError(path + ": config '" + r.spec.name + "' has median_ms " + formatNumber(r.median_ms, "%.6g") +
                     " but its samples' median is " + formatNumber(of_samples, "%.6g") +
                     ": results.csv and samples.csv are not one run's");
  }
}

}  // namespace

void requireSchema(const RunData& run) {
  const auto it = run.meta.find("schema");
  if (it == run.meta.end()) return;  // written before the field existed: version 1
  // An integer exactly: 1.5, "1", null, [1] and 2^64+1 (a float to the parser) are not schema 1.
  if (it->is_number_integer() && it->get<std::int64_t>() == kRunSchema) return;
  std::string shown = it->dump();
  if (shown.size() > 40) shown = shown.substr(0, 40) + "...";
  throw UsageError(run.dir + "/meta.json has schema " + shown + "; this texbench reads schema " +
                   std::to_string(kRunSchema) + " (read it with the texbench that wrote it)");
}

void requireFinished(const RunData& run) {
  const auto it = run.meta.find("status");
  if (it != run.meta.end() && it->is_string() && it->get<std::string>() == "running") {
    throw UsageError("'" + run.dir + "' is a run that never finished (meta.json status 'running': it was killed, " +
                     "or is still running); give a finished run");
  }
}

std::string metaText(const nlohmann::ordered_json& meta, const char* key) {
  const auto it = meta.find(key);
  if (it == meta.end()) return "";
  return it->is_string() ? it->get<std::string>() : it->dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
}

std::map<std::string, const ConfigResult*> resultsByName(const RunData& run) {
  std::map<std::string, const ConfigResult*> out;
  for (const ConfigResult& r : run.results) out.emplace(r.spec.name, &r);
  return out;
}

RunData readRun(const std::string& dir, Samples samples_wanted) {
  std::error_code ec;
  if (!std::filesystem::is_directory(dir, ec)) throw UsageError("no run directory '" + dir + "'");
  // Another command's directory given where a run goes: named for what it is (issue 47).
  for (const auto& [file, kind] : {std::pair{"compile.csv", "a compile dir"}, std::pair{"frontier.json", "a frontier dir"},
                                   std::pair{"matrix.json", "a matrix dir"}})
    if (!std::filesystem::exists(std::filesystem::path(dir) / "results.csv", ec) &&
        std::filesystem::exists(std::filesystem::symlink_status(std::filesystem::path(dir) / file, ec)))
      throw UsageError("'" + dir + "' is " + kind + ", not a run directory (it has " + file + " and no results.csv)");
  RunData run;
  run.dir = dir;
  run.meta = readMeta(dir + "/meta.json");
  requireSchema(run);
  checkRunMeta(run.meta, dir + "/meta.json");
  // Row by row (csv_reader.hpp): a run of 10^5 configs is read in the memory of its results.
  const std::string results_path = dir + "/results.csv";
  // The cores others' CPU time is bounded by (meta_check.cpp has checked the field's form).
  const auto cores_it = run.meta.find("cores");
  const double cores = cores_it != run.meta.end() && cores_it->is_number() && *cores_it >= 1 ? cores_it->get<double>() : 4096;
  std::map<std::string, std::size_t> by_name;
  std::vector<std::string> frames_written;  // each row's frames cell, against samples.csv below
  forEachCsvRow(
      readInputFile(results_path), results_path,
      [](const CsvTable& header) {
        // The columns every run has, or say which is not there; later ones are read when present.
        for (std::size_t i = 0; i < requiredResultColumns(); ++i) header.column(resultColumns()[i]);
      },
      [&](CsvTable& t) {
        run.results.push_back(resultOf(Row(t, 0), cores));
        if (!by_name.emplace(run.results.back().spec.name, run.results.size() - 1).second)
          throw UsageError(results_path + ":" + std::to_string(t.lines[0]) + ": config '" + run.results.back().spec.name +
                           "' appears twice");
        frames_written.push_back(t.rows[0][t.column("frames")]);
      });
  run.results.shrink_to_fit();
  // No more rows than meta.json's configs: rows beyond them (another suite's, appended) are no
  // config this run measured. Fewer are a run stopped early, or rows a user took out.
  if (const auto configs = run.meta.find("configs"); configs != run.meta.end() && configs->is_number_unsigned()) {
    const std::size_t want = configs->get<std::size_t>();
    if (run.results.size() > want)
      throw UsageError(results_path + " holds " + std::to_string(run.results.size()) + " configs where " + dir +
                       "/meta.json says the run had " + std::to_string(want) + ": not one run's files");
  }
  if (samples_wanted == Samples::skipped) return run;
  const CsvTable samples = readCsv(dir + "/samples.csv");
  for (const std::string& c : sampleColumns()) samples.column(c);
  for (std::size_t i = 0; i < samples.rows.size(); ++i) {
    const Row row(samples, i);
    const auto it = by_name.find(row.text("config"));
    if (it == by_name.end()) {
      throw UsageError(samples.path + ":" + std::to_string(samples.lines[i]) + ": config '" + row.text("config") +
                       "' is not in results.csv");
    }
    ConfigResult& r = run.results[it->second];
    r.cpu_ms.push_back(row.frameTime("cpu_ms", false));
    r.gpu_ms.push_back(row.frameTime("gpu_ms", true));
    r.repetition.push_back(static_cast<int>(row.integer("repetition", 0)));
    r.round.push_back(static_cast<int>(row.integer("round", -1, -1)));
  }
  // Rounds are all there or not at all: a config measured apart has none.
  for (ConfigResult& r : run.results)
    if (std::find(r.round.begin(), r.round.end(), -1) != r.round.end()) r.round.clear();
  for (std::size_t i = 0; i < run.results.size(); ++i) {
    const ConfigResult& r = run.results[i];
    if (std::to_string(r.cpu_ms.size()) != frames_written[i]) {
      throw UsageError(results_path + ": config '" + r.spec.name + "' has " + frames_written[i] +
                       " frames but samples.csv holds " + std::to_string(r.cpu_ms.size()));
    }
    requireMedianOfSamples(r, results_path);
  }
  return run;
}

}  // namespace texbench
