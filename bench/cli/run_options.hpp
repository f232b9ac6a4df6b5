#pragma once
// What `texbench run` and `texbench ab` share: the measurement flags, the selection they make,
// the settings and child command lines built from them, the measuring context opened once by
// the parent, and the meta.json a run directory starts with. Strings become typed values here.
#include <CLI/CLI.hpp>

#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "cli/context_options.hpp"
#include "gl/capabilities.hpp"
#include "gl/context.hpp"
#include "runner/runner.hpp"
#include "core/clock.hpp"
#include "timing/timer_trust.hpp"

namespace texbench {

// The bounds of the time flags (docs/commands/run.md): an hour of sampling per config, a day
// before a config's process is killed.
inline constexpr double kMaxSampleSeconds = 3600;
// --max-time's default where `run` interleaves run-wide (cli/run_command.cpp): every member
// draws in every round until all may stop, so this bounds the whole run.
inline constexpr double kRunWideMaxTime = 0.8;
inline constexpr double kMaxConfigTimeout = 86400;

struct RunOptions {
  ContextOptions context;
  std::string suite = "quick";
  // --techniques: a user's technique folders; after loadCatalog, the folders it read (the
  // environment's included), so that children are told them.
  std::vector<std::string> techniques;
  std::string shaders;  // --shaders: a shaders/ tree in place of the embedded one ("": embedded)
  std::string size = "512x512";
  std::string out;
  double min_time = 0.5;
  double max_time = 3.0;  // kRunWideMaxTime where `run` interleaves run-wide and none is given
  double target_ci = 0.01;
  std::uint64_t seed = 1;
  int repetitions = 1;
  bool isolate = false;
  double config_timeout = 120;
  std::string gpu_queries = "auto";
  bool save_images = false;
  bool plots = false;
  bool fidelity = false;
  bool count_steps = false;
  bool keep_disturbed = false;
  // "" is the default: run for `texbench run`, group for a child of ab (its pairs of launches
  // are paired unit by unit), so that a base executable that predates the flag is never given it.
  std::string interleave;
  bool in_ab = false;  // the options of texbench ab or one of its sides (not a flag)
  std::string memory_budget;  // "" is 2 GiB
  std::string reference;      // a config of the run: rel_cost against it rather than the run's mean
  std::string lp_threads;  // "" leaves LP_NUM_THREADS as the environment has it
  std::string cpus = "auto";  // "auto" (placeAutomatically), "all" or "" (the affinity as it is), or a list
  bool quiet = false;
  bool list = false;
  std::string filter;
  std::string shard;
  // Set only on the children of a launched run (hidden flags).
  std::string worker_configs;
  int worker_repetition = 0;
  std::string timing_source;
  std::string worker_turns;  // "READ_FD,WRITE_FD": the child of texbench ab works in turns
  bool worker_brief = false;  // a launch of batched ab: the brief pace (runSettings)
  std::string worker_input_cache;  // a launched child: its side's cone maps (RunSettings::input_cache_dir)
  std::vector<std::string> argv;
};

inline bool isWorker(const RunOptions& o) {
  return !o.worker_configs.empty();
}

// The flags both commands take: context, suite and selection, size, sampling times, seed,
// repetitions, per-config timeout, GPU queries, images, quiet.
void addMeasurementOptions(CLI::App& cmd, RunOptions& o);

// The flags one side of `texbench ab` may change (--base-args/--current-args): how it is
// measured, never what (the selection must be the same on both sides).
void addSideOptions(CLI::App& cmd, RunOptions& o);

// `run`'s flags that its children inherit beyond the measurement ones (--fidelity, and the
// hidden --timing-source a parent passes down).
void addRunOnlyOptions(CLI::App& cmd, RunOptions& o);

std::string defaultOutDir(const std::string& under = "reports/runs");  // UNDER/<UTC timestamp>

// The suite, filtered and sharded, or a worker's part of it; throws UsageError when empty.
std::vector<ConfigSpec> selectConfigs(const RunOptions& o, const TechniqueCatalog& catalog);

// With --count-steps: one note on stderr naming the selected techniques that march no ray (a
// note, not a failure: their steps columns stay empty).
void noteUncountedTechniques(const TechniqueCatalog& catalog, const std::vector<ConfigSpec>& configs);

// Every flag checked; throws UsageError naming the bad one.
RunSettings runSettings(const RunOptions& o);

// Loads the image module now when the run will need it (--save-images, a config whose texture is
// an image file), so that a missing or broken one is refused before anything is measured (exit 1,
// one line: textures/image_module.hpp), not found config by config once each has been measured.
void requireImagesIfNeeded(bool save_images, const std::vector<ConfigSpec>& configs);

// --cpus auto, before the first config and before the driver loads: looks at the machine for a
// quarter of a second and, where other processes are busy, keeps the run to the CPUs they leave
// (core/cpu_placement.hpp's choosePlacement), an --lp-threads given by hand kept. Returns the
// line to say on stderr ("" where nothing is pinned). `what`: the command ("run", "ab").
std::string placeAutomatically(RunSettings& s, const std::string& what);

// The --cpus and --lp-threads a launched run's children get: the parent's decision, so that
// no child looks for itself (no --cpus where the parent did not pin: a worker never looks).
void placementFlags(RunOptions& o, const RunSettings& s);

// The `texbench run` arguments every child of a launched run shares: the same selection and
// settings, the parent's timing source (so no child repeats the calibration) and its resolved
// --gpu-queries. Written from the same flag lists the commands register.
std::vector<std::string> childArgs(const RunOptions& o, TimingSource source, bool gpu_queries);

// Every RunSettings field, for meta.json's "settings" (and "child_settings": what the first
// child of a launched run measured with, which must be the same).
nlohmann::ordered_json settingsJson(const RunSettings& s);

// Whether frames are timed by GL_TIME_ELAPSED too on this driver; throws EnvironmentError for
// `on` where the driver has no timer queries.
bool resolveGpuQueries(GpuQueryMode mode, const GlCapabilities& caps);

// The parent's context: checked against the size and --gpu-queries, the timing source judged
// (or taken from the parent when this is a worker).
struct MeasuringContext {
  std::unique_ptr<Context> context;
  GlCapabilities caps;
  TimerTrust trust;
  bool gpu_queries = false;
};
MeasuringContext openMeasuringContext(const RunOptions& o, const RunSettings& s);

// meta.json's first content: the machine, the driver, the timing source and the run's settings.
nlohmann::ordered_json runMeta(const RunOptions& o, const MeasuringContext& m, const RunSettings& s,
                               std::size_t configs, bool launched);

// Creates the run directory (and images/ when asked); throws UsageError if it cannot.
// `fresh`: the directory must be new or empty (a user's --out; a worker's directory is its
// parent's to manage), and it is claimed (DIR/.texbench-run, created exclusively) so that a
// second run started into it at the same moment is refused.
void makeRunDir(const std::string& dir, bool images, bool fresh);

// One progress line on stderr: "[done/total] elapsed, ~left  current".
void printProgress(std::size_t done, std::size_t total, const std::string& current, Clock::time_point start);

}  // namespace texbench
