#pragma once
// The measuring loop. Configs are prepared and warmed up together, then measured in rounds: each
// round visits every config still sampling once, in a fresh seeded random order, for a block of
// frames, so that what the machine does at any moment lands on every config alike. By default
// the whole run is interleaved so (in chunks that fit the memory budget); --interleave group
// interleaves each paired group (a form sweep) alone, none measures every config alone.
#include <csignal>
#include <cstdint>
#include <functional>
#include <string_view>
#include <vector>

#include "gl/capabilities.hpp"
#include "gl/context.hpp"
#include "suite/config_spec.hpp"
#include "suite/result.hpp"
#include "techniques/registry.hpp"
#include "timing/timer_trust.hpp"

namespace texbench {

// --gpu-queries: GL_TIME_ELAPSED beside wall time where the driver has timer queries (automatic),
// always (on: a driver without them is refused) or never.
enum class GpuQueryMode { automatic, on, off };
std::string_view gpuQueryModeName(GpuQueryMode mode);  // "auto", "on", "off"
// Throws UsageError naming the value and the three modes.
GpuQueryMode parseGpuQueryMode(std::string_view text);

// --interleave: what is measured in one round-robin: the run (in chunks that fit the memory
// budget), each paired group, or each config alone.
enum class Interleave { run, group, none };
std::string_view interleaveName(Interleave mode);  // "run", "group", "none"
// Throws UsageError naming the value and the three modes.
Interleave parseInterleave(std::string_view text);

struct RunSettings {
  int width = 512;
  int height = 512;
  double min_time_s = 0.5;  // per config: keep sampling at least this long
  double max_time_s = 3.0;  // per config: stop here whatever the interval
  double target_ci = 0.01;  // stop once the median's 95% CI half-width is within this fraction
  int block_frames = 4;     // frames per member per turn (at most, with block_ms)
  // A launch of batched `texbench ab` is one of many pairs, each short: its pace is brief so
  // that a pair costs little beyond its frames (cli/run_options.cpp's --worker-brief sets these).
  int warmup_window = 10;         // warm-up ends once this many frames are stable (split halves within 5%)
  double warmup_max_s = 2.0;      // or after this long
  double block_ms = 0;            // > 0: a block is as many frames (1..block_frames) as last about this long
  bool block_at_least = false;    // with block_ms: at least that long (rounded up, not to the nearest)
  int min_rounds = 0;             // neither time limit ends sampling before this many rounds
  bool statistics_frames = true;  // the untimed work-count (and step-count) frames after the final ones
  std::uint64_t seed = 1;
  Interleave interleave = Interleave::run;
  // The most GPU-side input (vertex and index buffers, textures) one interleaved chunk may hold
  // prepared at once (--memory-budget); a run whose configs need more is measured in chunks.
  std::uint64_t memory_budget_bytes = std::uint64_t{2} << 30;
  // Blocks of an interleaved run: as many frames (1..block_frames_run) as last about
  // block_ms_run, so that every config gets about the same time in every round.
  // The cap is high so that a cheap config's block (null draws in 0.17 ms) is still ~50 ms of
  // warm frames: its first frames after another config's block pay for the switch, and a short
  // block's median would carry that neighbour.
  int block_frames_run = 256;
  // 50 ms: a cheap config reaches --min-time's 0.5 s in 10 rounds, and --max-time's 0.8 s run-wide
  // in 16, which bounds the run: every config draws in every round.
  double block_ms_run = 50;
  int min_rounds_run = 10;  // a config in a run-wide round-robin stops after this many rounds at least
  int warm_rounds_run = 2;  // untimed rounds of the run-wide round-robin before the first kept one
  bool save_images = false;
  std::string image_dir;  // with save_images
  TimingSource source = TimingSource::cpu_wall;
  GpuQueryMode gpu_query_mode = GpuQueryMode::automatic;  // as asked
  bool gpu_queries = false;  // as resolved against the driver: record GL_TIME_ELAPSED too
  bool fidelity = false;     // measure each height-field config's frame against real geometry
  bool count_steps = false;  // after the timed frames, one counting frame per ray-march config
  // Where the driver draws in the calling thread: a round in which another process took that
  // thread's CPU is measured again (runner.cpp, RoundWatch); false keeps every round.
  bool remeasure_disturbed = true;
  int lp_threads = -1;       // LP_NUM_THREADS set for the driver (-1: the environment's)
  std::vector<int> cpus;     // the CPUs the process is pinned to (empty: not pinned)
  // --cpus auto (the default): cpus and lp_threads are decided before the first config from a
  // look at the machine (cli/run_options.hpp's placeAutomatically); what the look saw (cores
  // other processes took, -1 before it or where it could not look) goes to meta.json's
  // "placement", not "settings", which a launched run's children share with it.
  bool cpus_auto = false;
  double auto_other_cpu = -1;
  // Where inputs that cost seconds to derive (cone maps) are kept for the next process of the
  // same executable: a launched run's children share one per side; "" derives them here.
  std::string input_cache_dir;
};

class TurnClient;

struct RunHooks {
  std::function<void(const std::vector<ConfigResult>&)> group_done;  // results of one finished group
  std::function<void(std::size_t done, std::size_t total, const std::string& current)> progress;
  RunLog* log = nullptr;  // when given, receives the rounds and chunks as they are measured
  // Said once when the run is measured in more than one chunk (the memory budget).
  std::function<void(const std::string&)> note;
  const volatile std::sig_atomic_t* stop = nullptr;  // set by a signal: finish the frame, then stop
  bool stopRequested() const { return stop && *stop; }
  // Set in a child of `texbench ab`: the process works only in its turns (core/turns.hpp):
  // setup and warm-up of a group is one turn, every member's block of every interleaving round
  // one, the final frames one, so that a member's block k on both sides is drawn within a turn
  // of each other; writing the group's results is the last, which ends the unit (the parent
  // starts both sides' next unit together).
  TurnClient* turns = nullptr;
};

// Runs every config; a config that cannot run is recorded (skipped/failed) and the run goes on.
// `catalog` knows every technique the configs name.
RunTotals runConfigs(Context& context, const GlCapabilities& caps, const TechniqueCatalog& catalog,
                     const std::vector<ConfigSpec>& configs, const RunSettings& settings, const RunHooks& hooks);

}  // namespace texbench
