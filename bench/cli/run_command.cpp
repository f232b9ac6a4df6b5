#include "cli/run_command.hpp"

#include <csignal>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <iostream>
#include <memory>

#include "cli/context_options.hpp"
#include "cli/launched_run.hpp"
#include "cli/plot_step.hpp"
#include "core/errors.hpp"
#include "core/parse.hpp"
#include "gl/offscreen_target.hpp"
#include "report/json_report.hpp"
#include "report/machine.hpp"
#include "report/run_writer.hpp"
#include "suite/runner.hpp"
#include "suite/suites.hpp"
#include "timing/clock.hpp"
#include "timing/timer_calibration.hpp"

namespace texbench {
namespace {

// The one global: a signal handler can reach nothing else. Set on SIGINT/SIGTERM; the frame loop
// stops after the current frame and every file is left whole.
volatile std::sig_atomic_t g_stop = 0;
extern "C" void onStopSignal(int) {
  g_stop = 1;
}

struct RunOptions {
  ContextOptions context;
  std::string suite = "quick";
  std::string size = "512x512";
  std::string out;
  double min_time = 0.5;
  double max_time = 3.0;
  double target_ci = 0.01;
  std::uint64_t seed = 1;
  int repetitions = 1;
  bool isolate = false;
  double config_timeout = 120;
  std::string gpu_queries = "auto";
  bool save_images = false;
  bool plots = false;
  bool fidelity = false;
  bool quiet = false;
  bool list = false;
  std::string filter;
  std::string shard;
  // Set only on the children of --isolate/--repetitions (hidden flags).
  std::string worker_configs;
  int worker_repetition = 0;
  std::string timing_source;
  std::vector<std::string> argv;
};

bool isWorker(const RunOptions& o) {
  return !o.worker_configs.empty();
}

std::string defaultOutDir() {
  char stamp[32];
  const std::time_t now = std::time(nullptr);
  std::strftime(stamp, sizeof stamp, "%Y%m%d-%H%M%S", std::gmtime(&now));
  return std::string("reports/runs/") + stamp;
}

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

std::vector<ConfigSpec> selectConfigs(const RunOptions& o) {
  std::vector<ConfigSpec> configs = loadSuite(o.suite);
  if (!o.filter.empty()) configs = filterConfigs(std::move(configs), o.filter);
  if (!o.shard.empty()) configs = shardConfigs(configs, parseShard(o.shard));
  if (configs.empty()) throw UsageError("no configs left to run after --filter/--shard");
  if (isWorker(o)) configs = workerConfigs(configs, o.worker_configs);
  return configs;
}

RunSettings settings(const RunOptions& o) {
  RunSettings s;
  const auto [w, h] = parseSize(o.size);
  s.width = w;
  s.height = h;
  if (!(o.min_time >= 0 && o.max_time > 0 && o.min_time <= o.max_time)) {
    throw UsageError("--min-time and --max-time need 0 <= min <= max, max > 0 (seconds)");
  }
  if (!(o.target_ci > 0 && o.target_ci < 1))
    throw UsageError("--target-ci is a fraction in (0, 1), e.g. 0.01");
  if (o.repetitions < 1 || o.repetitions > 1000)
    throw UsageError("--repetitions " + std::to_string(o.repetitions) + " is not in 1..1000");
  if (!(o.config_timeout > 0)) throw UsageError("--config-timeout is a positive number of seconds");
  if (o.gpu_queries != "auto" && o.gpu_queries != "on" && o.gpu_queries != "off")
    throw UsageError("--gpu-queries '" + o.gpu_queries + "': use auto, on or off");
  s.min_time_s = o.min_time;
  s.max_time_s = o.max_time;
  s.target_ci = o.target_ci;
  // Each repetition interleaves in its own order; repetition 0 keeps the run's seed.
  s.seed = o.seed + 0x9E3779B97F4A7C15ull * static_cast<std::uint64_t>(o.worker_repetition);
  s.save_images = o.save_images;
  s.fidelity = o.fidelity;
  return s;
}

std::string exact(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

// What every child of a launched run is told: the same selection and settings, the parent's
// timing source (so no child repeats the calibration).
std::vector<std::string> childArgs(const RunOptions& o, TimingSource source, bool gpu_queries) {
  std::vector<std::string> a{"run", "--suite", o.suite, "--size", o.size, "--min-time", exact(o.min_time),
                             "--max-time", exact(o.max_time), "--target-ci", exact(o.target_ci),
                             "--seed", std::to_string(o.seed), "--backend", o.context.backend,
                             "--timing-source", std::string(timingSourceName(source)),
                             "--gpu-queries", gpu_queries ? "on" : "off"};
  if (o.context.device >= 0) a.insert(a.end(), {"--device", std::to_string(o.context.device)});
  if (!o.filter.empty()) a.insert(a.end(), {"--filter", o.filter});
  if (!o.shard.empty()) a.insert(a.end(), {"--shard", o.shard});
  if (o.fidelity) a.push_back("--fidelity");
  return a;
}

void progress(std::size_t done, std::size_t total, const std::string& current, Clock::time_point start) {
  const double elapsed = secondsSince(start);
  const double left = done > 0 ? elapsed / static_cast<double>(done) * static_cast<double>(total - done) : 0;
  char buf[96];
  std::snprintf(buf, sizeof buf, "[%zu/%zu] %.0fs elapsed, ~%.0fs left ", done, total, elapsed, left);
  std::cerr << buf << current << '\n';
}

int runSuiteCommand(const RunOptions& o) {
  const std::vector<ConfigSpec> configs = selectConfigs(o);
  RunSettings s = settings(o);  // bad flags are refused even with --list
  if (o.list) {
    for (const ConfigSpec& c : configs) std::cout << c.name << '\n';
    return 0;
  }
  std::unique_ptr<Context> context = createContext(toContextRequest(o.context));
  const GlCapabilities caps = queryCapabilities(*context);
  // A size the driver refuses is bad input: refuse it before any report file exists.
  { const OffscreenTarget probe({s.width, s.height, 0}, caps); }
  if (o.gpu_queries == "on" && caps.timer_query_bits == 0)
    throw EnvironmentError("--gpu-queries on: this driver has no timer queries; use auto or off");
  const std::string dir = o.out.empty() ? defaultOutDir() : o.out;
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw UsageError("cannot create --out directory '" + dir + "': " + ec.message());
  s.image_dir = dir + "/images";
  if (s.save_images) std::filesystem::create_directories(s.image_dir, ec);
  TimerTrust trust;
  if (!o.timing_source.empty()) {
    trust.source = parseTimingSource(o.timing_source);
    trust.reason = "given by the parent run";
  } else {
    trust = judgeTimerTrust(runTimerCalibration(*context, caps), caps.timer_query_bits);
  }
  s.source = trust.source;
  s.gpu_queries = caps.timer_query_bits > 0 && o.gpu_queries != "off";
  const bool launched = !isWorker(o) && (o.isolate || o.repetitions > 1);

  nlohmann::ordered_json meta = machineInfo();
  meta["renderer"] = caps.renderer;
  meta["vendor"] = caps.vendor;
  meta["version"] = caps.version;
  meta["glsl_version"] = caps.glsl_version;
  meta["backend"] = backendName(context->info().backend);
  meta["device"] = context->info().device.name;
  meta["timing_source"] = timingSourceName(trust.source);
  meta["timer_trust"] = trust.reason;
  meta["gpu_queries"] = s.gpu_queries;
  meta["suite"] = o.suite;
  meta["filter"] = o.filter;
  meta["shard"] = o.shard;
  meta["configs"] = configs.size();
  meta["seed"] = o.seed;
  meta["size"] = o.size;
  meta["width"] = s.width;
  meta["height"] = s.height;
  meta["repetitions"] = o.repetitions;
  meta["isolate"] = launched;
  meta["fidelity"] = o.fidelity;
  if (launched) meta["config_timeout_s"] = o.config_timeout;
  meta["command_line"] = o.argv;
  meta["executable"] = o.argv.empty() ? "" : o.argv.front();
  RunWriter writer(dir, std::move(meta));

  g_stop = 0;
  std::signal(SIGINT, onStopSignal);
  std::signal(SIGTERM, onStopSignal);
  const auto start = Clock::now();
  RunHooks hooks;
  hooks.stop = &g_stop;
  hooks.group_done = [&](const std::vector<ConfigResult>& group) {
    for (const ConfigResult& r : group) writer.add(r);
  };
  if (!o.quiet) {
    hooks.progress = [&](std::size_t done, std::size_t total, const std::string& current) {
      progress(done, total, current, start);
    };
  }
  nlohmann::ordered_json extra;
  if (launched) {
    context.reset();  // the children make their own; this one is not needed while they run
    LaunchPlan plan;
    plan.child_args = childArgs(o, trust.source, s.gpu_queries);
    plan.repetitions = o.repetitions;
    plan.config_timeout_s = o.config_timeout;
    plan.seed = o.seed;
    plan.work_dir = dir + "/.launches";
    plan.log_dir = dir + "/logs";
    plan.image_dir = s.image_dir;
    plan.save_images = s.save_images;
    extra["totals"] = totalsJson(runLaunched(configs, plan, hooks));
  } else {
    extra["totals"] = totalsJson(runConfigs(*context, caps, configs, s, hooks));
  }
  std::signal(SIGINT, SIG_DFL);
  std::signal(SIGTERM, SIG_DFL);
  extra["wall_s"] = secondsSince(start);
  writer.finish(g_stop ? "interrupted" : "complete", extra);
  if (!o.quiet) {
    std::cerr << "texbench: " << writer.done() << " of " << configs.size() << " configs in " << dir << "/ ("
              << writer.failed() << " failed, " << writer.skipped() << " skipped; timing "
              << timingSourceName(trust.source) << ")\n";
  }
  if (g_stop) return 130;
  if (o.plots && !isWorker(o)) {
    const PlotOutcome plots = drawPlots(dir);
    if (!o.quiet || plots.failed) std::cerr << "texbench: " << plots.message << '\n';
    if (plots.failed) return static_cast<int>(ExitCode::failure);
  }
  return 0;
}

}  // namespace

std::function<int()> addRunCommand(CLI::App& app, std::vector<std::string> argv) {
  CLI::App* cmd = app.add_subcommand("run", "Measure a suite's configs into CSV and JSON reports");
  auto o = std::make_shared<RunOptions>();
  o->argv = std::move(argv);
  addContextOptions(*cmd, o->context);
  cmd->add_option("--suite", o->suite, "quick (default), default, full, or a suite file");
  cmd->add_option("--size", o->size, "Frame size WIDTHxHEIGHT (default 512x512)");
  cmd->add_option("--out", o->out, "Directory for the reports (default reports/runs/<UTC timestamp>)");
  cmd->add_option("--min-time", o->min_time, "Seconds each config is sampled at least (default 0.5)");
  cmd->add_option("--max-time", o->max_time, "Seconds each config is sampled at most (default 3)");
  cmd->add_option("--target-ci", o->target_ci,
                  "Stop once the median's (and a group's ratios') 95% CI half-width is this fraction (0.01)");
  cmd->add_option("--seed", o->seed, "Seed of the interleaving order and the bootstrap (default 1)");
  cmd->add_option("--repetitions", o->repetitions,
                  "Measure each config R times, each time in a fresh process (default 1)");
  cmd->add_flag("--isolate", o->isolate, "Measure each config (paired group) in a child process");
  cmd->add_option("--config-timeout", o->config_timeout,
                  "With --isolate/--repetitions: seconds a config may take before it is killed (120)");
  cmd->add_option("--gpu-queries", o->gpu_queries,
                  "Record GL_TIME_ELAPSED beside wall time: auto (when the driver has them), on, off");
  cmd->add_option("--filter", o->filter, "Only configs whose name matches this regex (groups kept whole)");
  cmd->add_option("--shard", o->shard, "I/N: only the I-th of N deterministic parts of the suite");
  cmd->add_flag("--list", o->list, "Print the expanded config names and exit");
  cmd->add_flag("--save-images", o->save_images, "Write each config's final frame as DIR/images/NAME.png");
  cmd->add_flag("--fidelity", o->fidelity,
                "psnr_db and ssim of each height-field config on the plane against the height field as geometry");
  cmd->add_flag("--plots", o->plots, "Draw DIR/plots/ with scripts/plot at the end (needs matplotlib)");
  cmd->add_flag("--quiet", o->quiet, "No progress on stderr");
  // The parent of --isolate/--repetitions talks to its children through these.
  cmd->add_option("--worker-configs", o->worker_configs)->group("");
  cmd->add_option("--worker-repetition", o->worker_repetition)->group("");
  cmd->add_option("--timing-source", o->timing_source)->group("");
  return [cmd, o]() -> int {
    if (!cmd->parsed()) return -1;
    return runSuiteCommand(*o);
  };
}

}  // namespace texbench
