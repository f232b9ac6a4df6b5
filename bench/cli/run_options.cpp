#include "cli/run_options.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <filesystem>
#include <iostream>
#include <algorithm>

#include "core/cpu_placement.hpp"
#include "core/atomic_file.hpp"
#include "core/errors.hpp"
#include "core/frame_size.hpp"
#include "core/memory_budget.hpp"
#include "core/machine_load.hpp"
#include "core/parse.hpp"
#include "gl/offscreen_target.hpp"
#include "report/machine.hpp"
#include "report/stack.hpp"
#include "suite/suites.hpp"
#include "techniques/registry.hpp"
#include "textures/image_module.hpp"
#include "textures/texture_source.hpp"
#include "timing/timer_calibration.hpp"
#include "cli/option_checks.hpp"

namespace texbench {
namespace {

// A worker measures the configs its parent names by position in the same selection.
std::vector<ConfigSpec> workerConfigs(const std::vector<ConfigSpec>& all, const std::string& list) {
  std::vector<ConfigSpec> out;
  std::size_t pos = 0;
  while (pos <= list.size()) {
    const std::size_t comma = std::min(list.find(',', pos), list.size());
    const double index = parseNumber("--worker-configs", list.substr(pos, comma - pos));
    if (index < 0 || index >= static_cast<double>(all.size()) || index != static_cast<int>(index))
      throw UsageError("--worker-configs " + list + ": no config " + list.substr(pos, comma - pos));
    out.push_back(all[static_cast<std::size_t>(index)]);
    pos = comma + 1;
  }
  return out;
}

std::string exact(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

// The flags a child of a launched run inherits, in three lists: registering them on a command
// and writing them on a child's command line walk the same lists, so a flag cannot reach a
// command without reaching its children (cli test Run.AChildMeasuresWithItsParentsSettings).
// The context flags travel as contextArgs (the typed ContextRequest written back).
//
// One side of `texbench ab` may change these (--base-args/--current-args): how it is measured.
template <class Visit>
void sideFlags(RunOptions& o, Visit& v) {
  v.option("--size", o.size, "Frame size WIDTHxHEIGHT (default 512x512)");
  v.option("--min-time", o.min_time, "Seconds each config is sampled at least (default 0.5; ab: 0.1 a launch)");
  v.option("--max-time", o.max_time, "Seconds each config is sampled at most (default 3; 0.8, and 16 rounds, run-wide; ab: 0.2 a launch)");
  v.option("--target-ci", o.target_ci,
           "Stop once the median's (and a group's ratios') 95% CI half-width is this fraction (0.01)");
  v.option("--gpu-queries", o.gpu_queries,
           "Record GL_TIME_ELAPSED beside wall time: auto (when the driver has them), on, off");
  v.flag("--count-steps", o.count_steps,
         "After the timed frames, count each ray march's steps per pixel (steps_* columns)");
  v.option("--lp-threads", o.lp_threads,
           "llvmpipe's rasteriser threads (sets LP_NUM_THREADS; 0: none, the calling thread draws)");
  v.option("--shaders", o.shaders,
           "Read the built-in techniques' GLSL and common/ from this shaders/ tree, not the built-in copy "
           "(another version's shaders, measured without building it)");
  v.option("--cpus", o.cpus,
           "Pin the run (and its children) to these CPUs, e.g. 0 or 0-1,3; auto (default): only where other "
           "processes are busy before the first config, to the CPUs they leave; all: never");
}
// What is measured, the same on both sides of `ab`.
template <class Visit>
void selectionFlags(RunOptions& o, Visit& v) {
  v.option("--suite", o.suite, "quick (default), default, full, fidelity, claims, steps, frontier, or a suite file");
  v.option("--techniques", o.techniques,
           "A folder holding a technique of your own (technique.toml and its GLSL); repeatable. "
           "Default: TEXBENCH_TECHNIQUES, folders separated by ':'");
  v.option("--seed", o.seed, "Seed of the interleaving order and the bootstrap (default 1)");
  v.option("--filter", o.filter, "Only configs whose name matches this regex (groups kept whole)");
  v.option("--shard", o.shard, "I/N: only the I-th of N deterministic parts of the suite");
  // How rounds are kept: one method on both sides of ab, so no pair mixes two.
  v.option("--interleave", o.interleave,
           "run (run's default): every config of the run measured in the same rounds; group (ab's default): "
           "each paired group alone; none: each config alone");
  v.option("--memory-budget", o.memory_budget,
           "Most GPU-side input one interleaved chunk holds prepared, e.g. 2GiB (default) or 512MiB; a run "
           "that needs more is interleaved in chunks that fit");
  v.option("--reference", o.reference,
           "A config of the run: rel_cost is each config's block over this config's block of the same round "
           "(default: over the round's geometric mean of all configs)");
  v.flag("--keep-disturbed", o.keep_disturbed,
         "Keep the rounds in which another process took the drawing thread's CPU (default: measure them "
         "again; only where the driver draws in the calling thread, e.g. --lp-threads 0)");
}
// `run`'s own: what else each config measures, and the clock the parent judged (hidden).
template <class Visit>
void runFlags(RunOptions& o, Visit& v) {
  v.flag("--fidelity", o.fidelity,
         "psnr_db and ssim of each height-field config on a built-in shape against the height field as geometry");
  v.hidden("--timing-source", o.timing_source);
}

struct Registrar {
  CLI::App& cmd;
  template <class T>
  void option(const char* name, T& value, const char* help) {
    cmd.add_option(name, value, help);
  }
  void option(const char* name, std::uint64_t& value, const char* help) {  // the seed
    seedOption(cmd.add_option(name, value, help));
  }
  void flag(const char* name, bool& value, const char* help) { cmd.add_flag(name, value, help); }
  void hidden(const char* name, std::string& value) { cmd.add_option(name, value)->group(""); }
};

// Every option with a value (an empty string has none), every flag that is set; numbers exact,
// so a child parses the very double its parent holds.
struct ArgWriter {
  std::vector<std::string>& out;
  void option(const char* name, const std::string& value, const char*) {
    if (!value.empty()) out.insert(out.end(), {name, value});
  }
  void option(const char* name, double value, const char*) { out.insert(out.end(), {name, exact(value)}); }
  void option(const char* name, std::uint64_t value, const char*) {
    out.insert(out.end(), {name, std::to_string(value)});
  }
  void option(const char* name, const std::vector<std::string>& values, const char*) {
    for (const std::string& v : values) out.insert(out.end(), {name, v});
  }
  void flag(const char* name, bool value, const char*) {
    if (value) out.emplace_back(name);
  }
  void hidden(const char* name, const std::string& value) { option(name, value, nullptr); }
};

}  // namespace

void addSideOptions(CLI::App& cmd, RunOptions& o) {
  addContextOptions(cmd, o.context);
  Registrar r{cmd};
  sideFlags(o, r);
}

void addMeasurementOptions(CLI::App& cmd, RunOptions& o) {
  addSideOptions(cmd, o);
  Registrar r{cmd};
  selectionFlags(o, r);
  cmd.add_option("--config-timeout", o.config_timeout,
                 "With child processes: seconds a config may take before it is killed (120)");
  cmd.add_flag("--save-images", o.save_images, "Write each config's final frame as DIR/images/NAME.png");
  cmd.add_flag("--quiet", o.quiet, "No progress on stderr");
}

void addRunOnlyOptions(CLI::App& cmd, RunOptions& o) {
  Registrar r{cmd};
  runFlags(o, r);
}

std::string defaultOutDir(const std::string& under) {
  char stamp[32];
  const std::time_t now = std::time(nullptr);
  std::strftime(stamp, sizeof stamp, "%Y%m%d-%H%M%S", std::gmtime(&now));
  return under + "/" + stamp;
}

void requireImagesIfNeeded(bool save_images, const std::vector<ConfigSpec>& configs) {
  const bool reads_images = std::any_of(configs.begin(), configs.end(), [](const ConfigSpec& c) {
    return std::holds_alternative<std::string>(parseTextureSpec(c.texture).source);
  });
  if (save_images || reads_images) requireImageModule();
}

void noteUncountedTechniques(const TechniqueCatalog& catalog, const std::vector<ConfigSpec>& configs) {
  std::vector<std::string> names;
  for (const ConfigSpec& c : configs) {
    if (!catalog.find(c.technique).steps.linear && std::find(names.begin(), names.end(), c.technique) == names.end())
      names.push_back(c.technique);
  }
  if (names.empty()) return;
  std::string list;
  for (const std::string& n : names) list += (list.empty() ? "" : ", ") + n;
  std::cerr << "texbench: note: --count-steps: " << list << " march no ray; their steps_* columns stay empty\n";
}

std::vector<ConfigSpec> selectConfigs(const RunOptions& o, const TechniqueCatalog& catalog) {
  std::vector<ConfigSpec> configs = loadSuite(catalog, o.suite);
  if (!o.filter.empty()) configs = filterConfigs(std::move(configs), Pattern("--filter", o.filter));
  if (!o.shard.empty()) configs = shardConfigs(configs, parseShard(o.shard));
  if (configs.empty()) throw UsageError("no configs left to run after --filter/--shard");
  if (!o.reference.empty() && std::none_of(configs.begin(), configs.end(), [&](const ConfigSpec& c) { return c.name == o.reference; }))
    throw UsageError("--reference '" + o.reference + "' is not a config of this run; `texbench run --list` with the "
                     "same --suite and --filter names them");
  if (isWorker(o)) configs = workerConfigs(configs, o.worker_configs);
  return configs;
}

RunSettings runSettings(const RunOptions& o) {
  RunSettings s;
  const auto [w, h] = parseFrameSize(o.size);
  s.width = w;
  s.height = h;
  if (!(o.min_time >= 0 && o.max_time > 0 && o.min_time <= o.max_time)) {
    throw UsageError("--min-time and --max-time need 0 <= min <= max, max > 0 (seconds)");
  }
  // Bounded, so that no flag can ask for a run that never ends (1e300 s was accepted).
  const auto shown = [](double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%g", v);
    return std::string(buf);
  };
  if (o.max_time > kMaxSampleSeconds)
    throw UsageError("--max-time " + shown(o.max_time) + " is above " + shown(kMaxSampleSeconds) +
                     " seconds, the longest texbench samples one config");
  if (!(o.config_timeout <= kMaxConfigTimeout))
    throw UsageError("--config-timeout " + shown(o.config_timeout) + " is above " + shown(kMaxConfigTimeout) +
                     " seconds (a day)");
  if (!(o.target_ci > 0 && o.target_ci < 1))
    throw UsageError("--target-ci is a fraction in (0, 1), e.g. 0.01");
  if (o.repetitions < 1 || o.repetitions > 1000)
    throw UsageError("--repetitions " + std::to_string(o.repetitions) + " is not in 1..1000");
  if (!(o.config_timeout > 0)) throw UsageError("--config-timeout is a positive number of seconds");
  s.gpu_query_mode = parseGpuQueryMode(o.gpu_queries);
  toContextRequest(o.context);  // an unknown backend is refused before anything runs
  s.min_time_s = o.min_time;
  s.max_time_s = o.max_time;
  s.target_ci = o.target_ci;
  if (o.worker_brief) {
    // One of many short pairs of batched `texbench ab` (launched_run.hpp): a warm-up that ends
    // once two frames agree (the first frame carries the shader's compilation, the second is
    // already warm: a longer window cost a fifth of ab's time in expensive configs' frames), at
    // least 8 rounds of blocks of about 20 ms (4 frames where frames take under 5 ms, as run's
    // blocks, so cheap frames still follow warm ones; one frame where they take over 13 ms, so
    // expensive configs get rounds to pair), and the work counts, which every launch would
    // repeat, from repetition 0 only.
    s.warmup_window = 2;
    s.warmup_max_s = 0.5;
    s.block_ms = 20;
    s.min_rounds = 8;
    s.statistics_frames = o.worker_repetition == 0;
  }
  // Each repetition interleaves in its own order; repetition 0 keeps the run's seed.
  s.seed = o.seed + 0x9E3779B97F4A7C15ull * static_cast<std::uint64_t>(o.worker_repetition);
  s.save_images = o.save_images;
  s.input_cache_dir = o.worker_input_cache;
  s.fidelity = o.fidelity;
  s.count_steps = o.count_steps;
  s.remeasure_disturbed = !o.keep_disturbed;
  // ab's pairs of launches are paired unit by unit (core/turns.hpp): its launches, and the
  // children that take turns, interleave by group.
  const bool in_turns = o.in_ab || !o.worker_turns.empty();
  s.interleave = o.interleave.empty() ? (in_turns ? Interleave::group : Interleave::run) : parseInterleave(o.interleave);
  if (o.in_ab && s.interleave == Interleave::run)
    throw UsageError("--interleave run is texbench run's: ab's launches take turns unit by unit; use group (its "
                     "default) or none");
  if (!o.memory_budget.empty()) s.memory_budget_bytes = parseBytes("--memory-budget", o.memory_budget);
  if (!o.lp_threads.empty()) {
    const double t = parseNumber("--lp-threads", o.lp_threads);
    if (t < 0 || t > 256 || t != static_cast<int>(t))
      throw UsageError("--lp-threads " + quoteValue(o.lp_threads) + " is not a thread count in 0..256");
    s.lp_threads = static_cast<int>(t);
  }
  // A worker never looks for itself: its parent decided and says so with a list or "all".
  if (o.cpus == "auto")
    s.cpus_auto = !isWorker(o);
  else if (!o.cpus.empty() && o.cpus != "all")
    s.cpus = parseCpuList("--cpus", o.cpus);
  return s;
}

std::string placeAutomatically(RunSettings& s, const std::string& what) {
  if (!s.cpus_auto) return "";
  const LoadLook look = lookAtLoad(0.25);
  s.auto_other_cpu = look.other_cpu;
  const std::optional<Placement> p = choosePlacement(allowedCpus(), look.busy, look.other_cpu);
  if (!p) return "";
  s.cpus = p->cpus;
  const bool threads_given = s.lp_threads >= 0;
  if (!threads_given) s.lp_threads = p->lp_threads;
  char seen[32];
  std::snprintf(seen, sizeof seen, "%.2f", look.other_cpu);
  const std::string drawing = threads_given ? "with --lp-threads " + std::to_string(s.lp_threads)
                              : s.lp_threads == 0 ? "llvmpipe drawing in the calling thread"
                                                  : "llvmpipe drawing with " + std::to_string(s.lp_threads) + " threads";
  return what + ": other processes took " + seen + " cores before the first config: keeping to CPU" +
         (p->cpus.size() > 1 ? "s " : " ") + cpuListText(p->cpus) + ", " + drawing +
         " (--cpus auto; --cpus all never pins; frame times are not comparable with an unpinned run's)";
}

void placementFlags(RunOptions& o, const RunSettings& s) {
  // Not pinned: no flag at all (a worker never looks for itself), which a baseline executable
  // that predates "auto" and "all" takes too.
  o.cpus = s.cpus.empty() ? "" : cpuListText(s.cpus);
  o.lp_threads = s.lp_threads >= 0 ? std::to_string(s.lp_threads) : "";
}

std::vector<std::string> childArgs(const RunOptions& o, TimingSource source, bool gpu_queries) {
  RunOptions c = o;
  c.gpu_queries = gpu_queries ? "on" : "off";  // as the parent resolved "auto"
  c.timing_source = std::string(timingSourceName(source));  // so no child repeats the calibration
  std::vector<std::string> a{"run"};
  ArgWriter w{a};
  sideFlags(c, w);
  selectionFlags(c, w);
  runFlags(c, w);
  const std::vector<std::string> stack = contextArgs(o.context);
  a.insert(a.end(), stack.begin(), stack.end());
  return a;
}

nlohmann::ordered_json settingsJson(const RunSettings& s) {
  return {{"width", s.width},
          {"height", s.height},
          {"min_time_s", s.min_time_s},
          {"max_time_s", s.max_time_s},
          {"target_ci", s.target_ci},
          {"block_frames", s.block_frames},
          {"warmup_window", s.warmup_window},
          {"warmup_max_s", s.warmup_max_s},
          {"block_ms", s.block_ms},
          {"min_rounds", s.min_rounds},
          {"statistics_frames", s.statistics_frames},
          {"seed", s.seed},
          {"save_images", s.save_images},
          {"timing_source", timingSourceName(s.source)},
          {"gpu_queries", s.gpu_queries},
          {"fidelity", s.fidelity},
          {"count_steps", s.count_steps},
          {"remeasure_disturbed", s.remeasure_disturbed},
          {"interleave", interleaveName(s.interleave)},
          {"memory_budget_bytes", s.memory_budget_bytes},
          {"lp_threads", s.lp_threads >= 0 ? nlohmann::ordered_json(s.lp_threads) : nlohmann::ordered_json()},
          {"cpus", s.cpus}};
}

bool resolveGpuQueries(GpuQueryMode mode, const GlCapabilities& caps) {
  if (mode == GpuQueryMode::on && caps.timer_query_bits == 0)
    throw EnvironmentError("--gpu-queries on: this driver has no timer queries; use auto or off");
  return mode != GpuQueryMode::off && caps.timer_query_bits > 0;
}

MeasuringContext openMeasuringContext(const RunOptions& o, const RunSettings& s) {
  MeasuringContext m;
  // Before the driver loads: it reads LP_NUM_THREADS once, and its threads inherit the affinity.
  if (s.lp_threads >= 0) setRasteriserThreads(s.lp_threads);
  if (!s.cpus.empty()) pinToCpus(s.cpus);
  m.context = createContext(toContextRequest(o.context));
  m.caps = queryCapabilities(*m.context);
  // A device that failed before the one that runs is said at once, not only in meta.json.
  if (!m.context->info().fallback.empty()) std::cerr << "texbench: note: " << m.context->info().fallback << '\n';
  // A size the driver refuses is bad input: refuse it before any report file exists.
  { const OffscreenTarget probe({s.width, s.height, 0}, m.caps); }
  m.gpu_queries = resolveGpuQueries(s.gpu_query_mode, m.caps);
  if (!o.timing_source.empty()) {
    m.trust.source = parseTimingSource(o.timing_source);
    m.trust.reason = "given by the parent run";
  } else {
    m.trust = judgeTimerTrust(runTimerCalibration(*m.context, m.caps), m.caps.timer_query_bits);
  }
  return m;
}

nlohmann::ordered_json runMeta(const RunOptions& o, const MeasuringContext& m, const RunSettings& s,
                               std::size_t configs, bool launched) {
  const auto [w, h] = parseFrameSize(o.size);
  nlohmann::ordered_json meta = machineInfo();
  meta["run_id"] = newRunId();
  meta["renderer"] = m.caps.renderer;
  meta["vendor"] = m.caps.vendor;
  meta["version"] = m.caps.version;
  meta["glsl_version"] = m.caps.glsl_version;
  meta["backend"] = backendName(m.context->info().backend);
  meta["device"] = m.context->info().device.name;
  meta["stack"] = stackMeta(m.context->info(), m.caps);
  meta["context_notes"] = m.context->info().notes;  // versions refused, devices fallen back from
  meta["timing_source"] = timingSourceName(m.trust.source);
  meta["timer_trust"] = m.trust.reason;
  meta["timer_trusted"] = m.trust.trusted;  // in a word: whether the GPU queries were judged to agree with wall time
  meta["gpu_queries"] = m.gpu_queries;
  meta["suite"] = o.suite;
  meta["filter"] = o.filter;
  meta["shard"] = o.shard;
  meta["configs"] = configs;
  meta["seed"] = o.seed;
  meta["size"] = o.size;
  meta["width"] = w;
  meta["height"] = h;
  meta["repetitions"] = o.repetitions;
  meta["isolate"] = launched;
  meta["fidelity"] = o.fidelity;
  meta["count_steps"] = o.count_steps;
  if (launched) meta["config_timeout_s"] = o.config_timeout;
  meta["settings"] = settingsJson(s);
  // How settings.cpus and lp_threads came about (a launched run's children are told them, so
  // their settings are the parent's and this is the parent's alone).
  meta["placement"] = {{"mode", s.cpus_auto ? "auto" : s.cpus.empty() ? "all" : "list"},
                       {"pinned", !s.cpus.empty()},
                       {"other_cpu", s.auto_other_cpu}};
  meta["shaders"] = o.shaders.empty() ? "built-in" : o.shaders;
  meta["command_line"] = o.argv;
  meta["executable"] = o.argv.empty() ? "" : o.argv.front();
  return meta;
}

void makeRunDir(const std::string& dir, bool images, bool fresh) {
  std::error_code ec;
  if (fresh) requireNewOrEmptyDir("--out", dir);
  std::filesystem::create_directories(dir, ec);
  if (ec) throw UsageError("cannot create --out directory '" + dir + "': " + ec.message());
  if (fresh) {
    // Two texbench runs started into one new directory at once would interleave their rows:
    // the first to create the claim owns it, the second is refused.
    const int fd = ::open((dir + "/.texbench-run").c_str(), O_WRONLY | O_CREAT | O_EXCL, 0644);
    if (fd < 0 && errno == EEXIST)
      throw UsageError("--out " + dir + " is being written by another texbench run; choose a new directory");
    if (fd < 0)
      throw UsageError("cannot write into --out " + dir + ": " + std::strerror(errno) + "; give a writable directory");
    ::close(fd);
  }
  if (images) std::filesystem::create_directories(dir + "/images", ec);
  if (ec) throw UsageError("cannot create '" + dir + "/images': " + ec.message());
}

void printProgress(std::size_t done, std::size_t total, const std::string& current, Clock::time_point start) {
  const double elapsed = secondsSince(start);
  char buf[96];
  // Nothing finished yet (batched ab finishes its first units only after its least pairs): no
  // estimate, rather than "~0s left".
  if (done == 0) {
    std::snprintf(buf, sizeof buf, "[0/%zu] %.0fs elapsed ", total, elapsed);
  } else {
    const double left = elapsed / static_cast<double>(done) * static_cast<double>(total - done);
    std::snprintf(buf, sizeof buf, "[%zu/%zu] %.0fs elapsed, ~%.0fs left ", done, total, elapsed, left);
  }
  std::cerr << buf << current << '\n';
}

}  // namespace texbench
