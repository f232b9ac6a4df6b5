#include "cli/run_command.hpp"

#include <csignal>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <iostream>
#include <memory>

#include "cli/context_options.hpp"
#include "core/errors.hpp"
#include "core/parse.hpp"
#include "gl/offscreen_target.hpp"
#include "report/csv.hpp"
#include "report/json_report.hpp"
#include "report/machine.hpp"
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
  bool save_images = false;
  bool quiet = false;
  bool list = false;
  std::string filter;
  std::string shard;
  std::vector<std::string> argv;
};

std::string defaultOutDir() {
  char stamp[32];
  const std::time_t now = std::time(nullptr);
  std::strftime(stamp, sizeof stamp, "%Y%m%d-%H%M%S", std::gmtime(&now));
  return std::string("reports/runs/") + stamp;
}

std::vector<ConfigSpec> selectConfigs(const RunOptions& o) {
  std::vector<ConfigSpec> configs = loadSuite(o.suite);
  if (!o.filter.empty()) configs = filterConfigs(std::move(configs), o.filter);
  if (!o.shard.empty()) configs = shardConfigs(configs, parseShard(o.shard));
  if (configs.empty()) throw UsageError("no configs left to run after --filter/--shard");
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
  s.min_time_s = o.min_time;
  s.max_time_s = o.max_time;
  s.target_ci = o.target_ci;
  s.seed = o.seed;
  s.save_images = o.save_images;
  return s;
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
  if (o.list) {
    for (const ConfigSpec& c : configs) std::cout << c.name << '\n';
    return 0;
  }
  RunSettings s = settings(o);
  const auto context = createContext(toContextRequest(o.context));
  const GlCapabilities caps = queryCapabilities(*context);
  // A size the driver refuses is bad input: refuse it before any report file exists.
  { const OffscreenTarget probe({s.width, s.height, 0}, caps); }
  const std::string dir = o.out.empty() ? defaultOutDir() : o.out;
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw UsageError("cannot create --out directory '" + dir + "': " + ec.message());
  s.image_dir = dir + "/images";
  if (s.save_images) std::filesystem::create_directories(s.image_dir, ec);
  const TimerTrust trust = judgeTimerTrust(runTimerCalibration(*context, caps), caps.timer_query_bits);
  s.source = trust.source;
  s.gpu_queries = caps.timer_query_bits > 0;

  nlohmann::ordered_json meta = machineInfo();
  meta["renderer"] = caps.renderer;
  meta["vendor"] = caps.vendor;
  meta["version"] = caps.version;
  meta["glsl_version"] = caps.glsl_version;
  meta["backend"] = backendName(context->info().backend);
  meta["device"] = context->info().device.name;
  meta["timing_source"] = timingSourceName(trust.source);
  meta["timer_trust"] = trust.reason;
  meta["suite"] = o.suite;
  meta["configs"] = configs.size();
  meta["seed"] = o.seed;
  meta["size"] = o.size;
  meta["command_line"] = o.argv;
  meta["executable"] = o.argv.empty() ? "" : o.argv.front();
  meta["status"] = "running";
  writeJsonAtomically(dir + "/meta.json", meta);

  CsvFile results(dir + "/results.csv", resultColumns());
  CsvFile samples(dir + "/samples.csv", {"config", "frame", "cpu_ms", "gpu_ms"});
  nlohmann::ordered_json doc{{"context", benchmarkContext(meta)},
                             {"benchmarks", nlohmann::ordered_json::array()}};
  writeJsonAtomically(dir + "/results.json", doc);

  g_stop = 0;
  std::signal(SIGINT, onStopSignal);
  std::signal(SIGTERM, onStopSignal);
  const auto start = Clock::now();
  int failed = 0, skipped = 0;
  RunHooks hooks;
  hooks.stop = &g_stop;
  hooks.group_done = [&](const std::vector<ConfigResult>& group) {
    for (const ConfigResult& r : group) {
      results.row(resultFields(r));
      writeSamples(samples, r);
      doc["benchmarks"].push_back(benchmarkEntry(r));
      failed += r.status == "failed" ? 1 : 0;
      skipped += r.status == "skipped" ? 1 : 0;
    }
    writeJsonAtomically(dir + "/results.json", doc);
  };
  if (!o.quiet) {
    hooks.progress = [&](std::size_t done, std::size_t total, const std::string& current) {
      progress(done, total, current, start);
    };
  }
  runConfigs(*context, caps, configs, s, hooks);
  std::signal(SIGINT, SIG_DFL);
  std::signal(SIGTERM, SIG_DFL);

  meta["status"] = g_stop ? "interrupted" : "complete";
  meta["configs_done"] = doc["benchmarks"].size();
  meta["wall_s"] = secondsSince(start);
  writeJsonAtomically(dir + "/meta.json", meta);
  if (!o.quiet) {
    std::cerr << "texbench: " << doc["benchmarks"].size() << " of " << configs.size() << " configs in " << dir
              << "/ (" << failed << " failed, " << skipped << " skipped; timing "
              << timingSourceName(trust.source) << ")\n";
  }
  return g_stop ? 130 : 0;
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
                  "Stop once the median's 95% CI half-width is this fraction (0.01)");
  cmd->add_option("--seed", o->seed, "Seed of the interleaving order and the bootstrap (default 1)");
  cmd->add_option("--filter", o->filter, "Only configs whose name matches this regex (groups kept whole)");
  cmd->add_option("--shard", o->shard, "I/N: only the I-th of N deterministic parts of the suite");
  cmd->add_flag("--list", o->list, "Print the expanded config names and exit");
  cmd->add_flag("--save-images", o->save_images, "Write each config's final frame as DIR/images/NAME.png");
  cmd->add_flag("--quiet", o->quiet, "No progress on stderr");
  return [cmd, o]() -> int {
    if (!cmd->parsed()) return -1;
    return runSuiteCommand(*o);
  };
}

}  // namespace texbench
