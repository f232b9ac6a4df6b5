#pragma once
// What a run learns about one configuration: plain data, handed from the runner to the
// reporters (and later to the gate).
#include <cstdint>
#include <optional>
#include <string_view>
#include <string>
#include <vector>

#include "render/work_counts.hpp"
#include "suite/config_spec.hpp"

namespace texbench {

// What became of a config: measured, failed (the error says why), or skipped (the driver cannot
// run it: a missing feature, named in the error).
enum class Status { ok, failed, skipped };
std::string_view statusName(Status s);  // "ok", "failed", "skipped": the results files' words
std::optional<Status> parseStatus(std::string_view text);

struct ConfigResult {
  ConfigSpec spec;
  Status status = Status::ok;
  std::string error;
  // As run:
  std::string form;
  int tessellation = 0;
  std::uint64_t triangles = 0, vertices = 0;
  int linear_steps = 0, binary_steps = 0;
  bool shadow = false;
  int width = 0, height = 0;
  double compile_ms = 0;
  long program_bytes = 0;
  std::string image_hash;
  int warmup_frames = 0;
  // results.csv's frame count as readRun read it (-1: not read); the writers count cpu_ms.
  std::int64_t frames_read = -1;
  // Every timed frame, in order; gpu_ms is -1 where the driver gave none. `repetition` gives each
  // frame's launch (0-based) when the config was measured by separate processes
  // (--repetitions); empty means one launch.
  std::vector<double> cpu_ms, gpu_ms;
  std::vector<int> repetition;
  // Each frame's interleaving round (frames of one round of a group were drawn together); empty
  // when unknown. Pairs a group's members round by round for their ratios.
  std::vector<int> round;
  int repetitions = 1;
  double repetition_cv = 0;  // CV of the per-repetition medians (0 with one repetition)
  // Statistics of the reported clock (timing_source).
  std::string timing_source;
  double median_ms = 0, mean_ms = 0, min_ms = 0, p5_ms = 0, p95_ms = 0, p99_ms = 0, stddev_ms = 0, cv = 0,
         mad_ms = 0;
  double ci_low_ms = 0, ci_high_ms = 0;
  double cpu_median_ms = 0, gpu_median_ms = -1;
  int outliers = 0;
  // Fidelity (--fidelity): the final frame against the height field as real geometry, over the
  // covered pixels; absent for techniques without a height field and for OBJ models (a built-in
  // shape's reference is that shape displaced: render/fidelity.hpp).
  bool has_fidelity = false;
  double psnr_db = 0, ssim = 0;
  // Steps taken (--count-steps, ray marches only): one untimed counting frame, over covered
  // pixels (render/step_count.hpp). steps_budget is "linear/binary/shadow" as configured.
  bool has_steps = false;
  std::string steps_budget;
  double steps_linear_mean = 0, steps_linear_p95 = 0, steps_binary_mean = 0, steps_shadow_mean = 0;
  // Work per frame, from one untimed frame under queries (render/work_counts.hpp); work_source
  // empty where not measured, counts -1 where unknown.
  std::string work_source;
  std::int64_t fragments = -1, vertices_shaded = -1, tess_evaluations = -1, samples_passed = -1;
  // How busy the machine was while it was measured (core/machine_load.hpp; -1: unknown); over
  // repetitions, the busiest launch's.
  double load_avg = -1, other_cpu = -1;
  double other_cpu_own = -1;  // on the CPUs the run could use (its affinity), where it was known
  // Rounds in which the drawing thread lost its CPU to another process for more than
  // kDisturbedShare of the round (runner.cpp; only where the driver draws in the calling
  // thread; -1 where rounds were not watched), and those of them measured again (their frames
  // are not among cpu_ms; none with --keep-disturbed). Over repetitions, the sums.
  int rounds_disturbed = -1, rounds_dropped = 0;

  // The median frame time per fragment shaded (render/work_counts.hpp).
  double nsPerFragment() const { return texbench::nsPerFragment(median_ms, fragments); }
  // Against the first member of its paired group (1 for that member; 0 when alone): the median
  // over rounds of the round's ratio (see summary.hpp), with its 95% interval.
  double ratio = 0, ratio_ci_low = 0, ratio_ci_high = 0;
  // What it costs relative to the run's other configs, round by round (suite/relative_cost.hpp):
  // the median over rounds of its block over the round's geometric mean (or the reference's
  // block), its interval resampled by rounds; 0 where the run has no rounds to pair.
  double rel_cost = 0, rel_ci_low = 0, rel_ci_high = 0;
};

// One round of an interleaved run: when it began (seconds since the run's first round), the
// configs that drew a block in it, and its chunk.
struct RoundLog {
  int round = 0;
  int chunk = 0;
  int configs = 0;
  double start_s = 0;
};
// One chunk of a run-wide interleave: its configs and their prepared inputs' size.
struct ChunkLog {
  int configs = 0;
  std::uint64_t bytes = 0;
  int rounds = 0;
};
struct RunLog {
  std::vector<RoundLog> rounds;
  std::vector<ChunkLog> chunks;
};

// Where a run's time went, for its meta.json and the harness's own-cost figures: setup (inputs,
// uploads, compiles), warm-up, the measuring loop, the final frame and its readback; frame_s
// sums the timed frames (warm-up included). With child processes (--isolate/--repetitions),
// the children's totals summed, and `launches` and `launch_s` (their wall time not spent in
// any of those: process start, context creation).
struct RunTotals {
  double setup_s = 0, warmup_s = 0, measure_s = 0, final_s = 0, frame_s = 0;
  double statistics_s = 0;  // the untimed work-count and step-count frames (part of final_s)
  std::size_t frames = 0;
  int launches = 0;
  double launch_s = 0;

  double ownSeconds() const { return setup_s + warmup_s + measure_s + final_s; }
  // The harness's own work per frame outside the timed region (the interleaving, the stopping
  // rule, the bookkeeping), in ms; 0 without frames.
  double overheadMsPerFrame() const {
    return frames > 0 ? (warmup_s + measure_s - frame_s) * 1000.0 / static_cast<double>(frames) : 0;
  }
  RunTotals& operator+=(const RunTotals& o) {
    setup_s += o.setup_s, warmup_s += o.warmup_s, measure_s += o.measure_s, final_s += o.final_s;
    frame_s += o.frame_s, frames += o.frames, launches += o.launches, launch_s += o.launch_s;
    statistics_s += o.statistics_s;
    return *this;
  }
};

}  // namespace texbench
