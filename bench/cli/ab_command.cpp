#include "cli/ab_command.hpp"
#include "cli/technique_options.hpp"

#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>

#include "runner/launched_run.hpp"
#include "cli/run_options.hpp"
#include "core/child_process.hpp"
#include "core/errors.hpp"
#include "core/cpu_placement.hpp"
#include "core/machine_load.hpp"
#include "core/parse.hpp"
#include "core/stop_signal.hpp"
#include "gate/sequential.hpp"
#include "gl/offscreen_target.hpp"
#include "report/json_report.hpp"
#include "report/run_writer.hpp"

namespace texbench {
namespace {

namespace fs = std::filesystem;

struct AbOptions {
  RunOptions run;  // the shared measurement flags; repetitions = the least pairs of launches
  std::string base_exe, current_exe, base_args, current_args;
  // --base-techniques/--current-techniques: one side's own technique folders, beside the shared
  // --techniques (two versions of one folder, measured by one executable).
  std::vector<std::string> base_techniques, current_techniques;
  int max_repetitions = -1;     // 32 under the verdict rule, 12 under the width rule
  double target_ratio_ci = -1;  // given: the width rule (stop on the interval's width); else the verdict rule
  double threshold_pct = kDefaultPairThreshold * 100;  // the verdict rule's (and compare's default for these runs)
  std::string budget;           // the verdict rule's time budget ("" auto, "0" none)
  bool duet = false;            // both sides at the same time, a CPU each (else they take turns)
  bool launch_per_unit = false;  // a pair of launches per unit and repetition (before: the only way)
  bool no_input_cache = false;   // every launch derives its cone maps (before: the only way)
};

struct Side {
  std::string name, executable, dir;
  RunOptions options;  // the shared flags with this side's --*-args applied
};

// What a side's child said about itself replaces what the parent assumed: the executable may be
// another texbench build, and its args another backend or size.
constexpr const char* kChildKeys[] = {"renderer", "vendor", "version", "glsl_version", "backend", "device", "context_notes",
                                      "stack", "width", "height", "size", "git_commit", "git_dirty", "git_commit_time", "build_type",
                                      "texbench_version", "executable"};

RunOptions applySideArgs(const RunOptions& shared, const std::string& flag, const std::string& args) {
  RunOptions side = shared;
  if (args.empty()) return side;
  CLI::App parser{"side"};
  addSideOptions(parser, side);
  // Split by our rules (CLI11's own splitting let an unclosed quote pass: "--size '64x64"
  // measured 64x64); CLI11 takes the words last first.
  std::vector<std::string> words = splitArguments(flag, args);
  std::reverse(words.begin(), words.end());
  try {
    parser.parse(words);
  } catch (const CLI::ParseError& e) {
    throw UsageError(flag + " " + quoteValue(args, 120) + ": " + oneLine(e.what()) +
                     "; a side may set only --backend, --device, --driver, --api, --size, --min-time, --max-time, --target-ci, "
                     "--gpu-queries, --count-steps, --shaders");
  }
  return side;
}

// The executable must be a texbench that has `ab` (and so the turn-taking its children need):
// anything else, an older texbench included, would fail every launch with a less clear reason.
// Says what its children can do, each known by the `ab` flag that came with it.
struct Capabilities {
  bool batches = false;       // measure several units a launch (--launch-per-unit): else one a launch
  bool shares_inputs = false;  // take --worker-input-cache (--no-input-cache): else derive their own
  bool pins = false;           // take --cpus and --lp-threads (--duet needs them)
};
Capabilities checkExecutable(const std::string& flag, const std::string& path) {
  if (path.empty() || access(path.c_str(), X_OK) != 0 || fs::is_directory(path))
    throw UsageError(flag + " '" + path + "' is not an executable file; give the path of a texbench build");
  const std::string log =
      (fs::temp_directory_path() / ("texbench-probe-" + std::to_string(getpid()) + ".log")).string();
  const ChildOutcome o = runChild({path, "ab", "--help"}, log, 30, nullptr);
  std::ifstream in(log);
  bool names_the_flag = false;  // the help lists --base-exe: the flag is part of ab's contract
  Capabilities can;
  for (std::string line; std::getline(in, line);) {
    names_the_flag = names_the_flag || line.find("--base-exe") != std::string::npos;
    can.batches = can.batches || line.find("--launch-per-unit") != std::string::npos;
    can.shares_inputs = can.shares_inputs || line.find("--no-input-cache") != std::string::npos;
    can.pins = can.pins || line.find("--lp-threads") != std::string::npos;
  }
  std::error_code ec;
  fs::remove(log, ec);
  if (!o.ok() || !names_the_flag)
    throw UsageError(flag + " '" + path + "' is not a texbench that has `ab` ('ab --help' " +
                     (o.ok() ? std::string("does not list --base-exe") : o.describe()) +
                     "); build the baseline from this version or later");
  return can;
}

// --budget: seconds ("180", "90s") or minutes ("3m"); 0 is none. The default, 3 minutes for up
// to 27 configs (the quick suite) and as long again a config beyond, keeps a bigger suite's
// pairs in proportion.
double budgetSeconds(const std::string& text, std::size_t configs) {
  if (text.empty()) return 180.0 * std::max(1.0, static_cast<double>(configs) / 27.0);
  std::string number = text;
  double unit = 1;
  if (!number.empty() && (number.back() == 's' || number.back() == 'm')) {
    unit = number.back() == 'm' ? 60 : 1;
    number.pop_back();
  }
  double v = -1;
  try {
    v = parseNumber("--budget", number) * unit;
  } catch (const UsageError&) {
  }
  if (!(v >= 0) || v > 86400)
    throw UsageError("--budget " + quoteValue(text) + " is not a time up to a day, e.g. 180, 90s or 3m (0: no budget)");
  return v;
}

// --duet: the two CPUs, or why the sides take turns instead (said, and kept in meta.json).
DuetCpus placeDuet(const RunSettings& shared, const Capabilities& base, const Capabilities& current) {
  DuetCpus d;
  if (!base.pins || !current.pins) {
    d.refused = std::string(!base.pins ? "--base-exe" : "--current-exe") + " predates --cpus and --lp-threads";
    return d;
  }
  // Given CPUs are the ones to choose from; else those this process may use.
  const std::vector<int> allowed = shared.cpus.empty() ? allowedCpus() : shared.cpus;
  const LoadLook look = lookAtLoad(0.25);
  return chooseDuetCpus(allowed, look.busy, look.other_cpu);
}

std::string pairId() {
  const auto now = std::chrono::system_clock::now().time_since_epoch().count();
  char buf[48];
  std::snprintf(buf, sizeof buf, "%llx-%x", static_cast<unsigned long long>(now), static_cast<unsigned>(getpid()));
  return buf;
}

int abCommand(AbOptions& a) {
  RunOptions& o = a.run;
  if (o.repetitions < 2)
    throw UsageError("--repetitions " + std::to_string(o.repetitions) +
                     ": ab needs at least 2 pairs of launches (their scatter is the interval)");
  const bool width_rule = a.target_ratio_ci != -1;
  if (a.max_repetitions == -1) a.max_repetitions = std::max(o.repetitions, width_rule ? 12 : 32);
  if (a.max_repetitions < o.repetitions || a.max_repetitions > 1000)
    throw UsageError("--max-repetitions " + std::to_string(a.max_repetitions) + " is not in --repetitions (" +
                     std::to_string(o.repetitions) + ") .. 1000");
  if (width_rule && !(a.target_ratio_ci >= 0 && a.target_ratio_ci < 1))
    throw UsageError("--target-ratio-ci is a fraction in [0, 1), e.g. 0.025 (0: always --repetitions pairs)");
  if (!(a.threshold_pct > 0 && a.threshold_pct < 100))
    throw UsageError("--threshold is a percentage in (0, 100), e.g. 2: the change the pairs must decide");
  o.techniques = techniqueFolders(o.techniques);  // the environment's too, told to both sides' children
  // A folder given for one side is that side's alone, even where --techniques or
  // TEXBENCH_TECHNIQUES names it for both.
  std::erase_if(o.techniques, [&](const std::string& f) {
    const auto same = [&](const std::string& g) {
      return std::filesystem::absolute(f).lexically_normal() == std::filesystem::absolute(g).lexically_normal();
    };
    return std::any_of(a.base_techniques.begin(), a.base_techniques.end(), same) ||
           std::any_of(a.current_techniques.begin(), a.current_techniques.end(), same);
  });
  std::vector<Side> sides{{"base", a.base_exe, "", applySideArgs(o, "--base-args", a.base_args)},
                          {"current", a.current_exe.empty() ? selfExecutable() : a.current_exe, "",
                           applySideArgs(o, "--current-args", a.current_args)}};
  // Two versions of the GLSL (technique folders, or a side's --shaders tree): one executable may
  // measure both.
  const bool folders_differ = !a.base_techniques.empty() || !a.current_techniques.empty() ||
                              sides[0].options.shaders != sides[1].options.shaders;
  if (a.base_exe.empty() && !folders_differ)
    throw UsageError("--base-exe is required: the baseline texbench build (or --base-techniques and "
                     "--current-techniques: two versions of a technique folder, measured by this one)");
  if (sides[0].executable.empty()) sides[0].executable = selfExecutable();
  const std::vector<std::string>* own[] = {&a.base_techniques, &a.current_techniques};
  std::vector<TechniqueCatalog> catalogs;
  for (std::size_t k = 0; k < sides.size(); ++k) {
    std::vector<std::string>& folders = sides[k].options.techniques;
    folders.insert(folders.end(), own[k]->begin(), own[k]->end());
    catalogs.emplace_back(folders, sides[k].options.shaders);
  }
  const std::vector<ConfigSpec> configs = selectConfigs(o, catalogs[0]);
  if (folders_differ) {
    // The two versions must make the same suite: the pairs are matched by config name.
    const std::vector<ConfigSpec> other = selectConfigs(o, catalogs[1]);
    for (std::size_t i = 0; i < std::max(configs.size(), other.size()); ++i) {
      const std::string b = i < configs.size() ? configs[i].name : "(none)";
      const std::string c = i < other.size() ? other[i].name : "(none)";
      if (b != c)
        throw UsageError("the base and current technique folders make different suites (config " +
                         std::to_string(i + 1) + ": " + b + " against " + c +
                         "); keep the technique's name, forms and steps alike in both");
    }
  }
  RunSettings shared = runSettings(o);
  std::vector<RunSettings> side_settings;
  for (const Side& s : sides) {
    try {
      side_settings.push_back(runSettings(s.options));
    } catch (const UsageError& e) {
      throw UsageError("--" + s.name + "-args: " + e.what());
    }
  }
  const Capabilities base_can = checkExecutable("--base-exe", sides[0].executable);
  const Capabilities current_can = checkExecutable("--current-exe", sides[1].executable);
  const bool base_batches = base_can.batches;
  const bool batched = !a.launch_per_unit && base_batches && current_can.batches;
  const std::vector<bool> shares_inputs{!a.no_input_cache && base_can.shares_inputs,
                                        !a.no_input_cache && current_can.shares_inputs};
  if (batched) {
    // Its children measure at the brief pace (runSettings, --worker-brief): what each side's
    // meta.json says it was measured with says so too.
    for (std::size_t k = 0; k < sides.size(); ++k) {
      sides[k].options.worker_brief = true;
      side_settings[k] = runSettings(sides[k].options);
    }
  }
  if (!a.launch_per_unit && !batched && !o.quiet)
    std::cerr << "texbench: ab: " << (base_batches ? "--current-exe" : "--base-exe")
              << " predates launches of several units (no --launch-per-unit in its `ab --help`): every unit gets "
                 "a pair of launches of its own, which is slower\n";
  // --duet: both sides at once, each on a CPU of its own with llvmpipe in its calling thread
  // (another rasteriser thread would be a third process on the two CPUs), or turns where that
  // cannot hold.
  DuetCpus duet;
  if (a.duet) {
    if (shared.lp_threads > 0)
      throw UsageError("--duet draws in each side's calling thread (--lp-threads 0); leave --lp-threads " +
                       std::to_string(shared.lp_threads) + " out, or take turns without --duet");
    duet = placeDuet(shared, base_can, current_can);
    if (!duet.cpus.empty()) {
      shared.cpus_auto = false;
      for (RunSettings& s : side_settings) {
        s.cpus_auto = false;
        s.cpus.clear();  // each launch is given its CPU (launched_run.hpp)
        s.lp_threads = 0;
      }
    }
  }
  // --cpus auto: one look for both sides before either starts, since a pair shares its
  // placement; a side that names its own --cpus keeps it.
  const std::string placed = placeAutomatically(shared, "ab");
  for (std::size_t k = 0; k < sides.size(); ++k) {
    RunSettings& s = side_settings[k];
    if (s.cpus_auto) {
      s.auto_other_cpu = shared.auto_other_cpu;
      s.cpus = shared.cpus;
      if (s.lp_threads < 0) s.lp_threads = shared.lp_threads;
    }
    // The children get the placement as decided ("all" as no flag, which a baseline that
    // predates it takes too).
    placementFlags(sides[k].options, s);
  }
  const double budget_s = budgetSeconds(a.budget, configs.size());
  requireImagesIfNeeded(o.save_images, configs);  // before any launch: its children write the images
  MeasuringContext m = openMeasuringContext(o, side_settings[0]);
  for (const RunSettings& s : side_settings) { const OffscreenTarget probe({s.width, s.height, 0}, m.caps); }
  for (std::size_t k = 0; k < catalogs.size(); ++k)
    checkFolderPrograms(catalogs[k], configs, sides[k].options.count_steps);
  // Only now, with every input checked, does anything reach the disk.
  const std::string dir = o.out.empty() ? defaultOutDir("reports/ab") : o.out;
  makeRunDir(dir, false, true);
  // Said once every input has passed (as run says it); a duet refused is said --quiet or not.
  if (!placed.empty() && !o.quiet) std::cerr << "texbench: " << placed << '\n';
  if (!duet.refused.empty()) std::cerr << "texbench: ab: --duet: " << duet.refused << "; the sides take turns instead\n";
  const std::string id = pairId();
  std::vector<std::unique_ptr<RunWriter>> writers;
  LaunchPlan plan;
  plan.repetitions = o.repetitions;
  plan.max_repetitions = a.max_repetitions;
  plan.pair_half_width = width_rule ? std::log1p(a.target_ratio_ci) : 0;
  if (!width_rule) plan.looks = lookSchedule(o.repetitions, a.max_repetitions);
  plan.threshold = a.threshold_pct / 100;
  // compare's default false discovery rate over this suite's configs.
  plan.past_p = GateSettings{}.alpha / static_cast<double>(std::max<std::size_t>(1, configs.size()));
  plan.budget_s = budget_s;
  plan.design = {.cpu_swapped = !duet.cpus.empty(), .looks = std::max<int>(1, static_cast<int>(plan.looks.size()))};
  plan.duet_cpus = duet.cpus;
  for (std::size_t k = 0; k < sides.size(); ++k) {
    Side& s = sides[k];
    RunSettings& settings = side_settings[k];
    settings.source = m.trust.source;
    // Each side's own --gpu-queries (a side may turn them off), against the one driver.
    settings.gpu_queries = resolveGpuQueries(settings.gpu_query_mode, m.caps);
    s.dir = dir + "/" + s.name;
    makeRunDir(s.dir, o.save_images, false);  // inside the directory just claimed
    nlohmann::ordered_json meta = runMeta(s.options, m, settings, configs.size(), true);
    meta["techniques"] = techniquesMeta(catalogs[k], configs);
    meta["gpu_queries"] = settings.gpu_queries;
    meta["executable"] = s.executable;
    // A side's configs are measured a unit at a time across launches: its rounds name no moment
    // the configs share, so its rel_cost comes from their levels (suite/relative_cost.hpp).
    meta["interleave"] = {{"mode", interleaveName(settings.interleave)},
                          {"rounds_shared", false},
                          {"memory_budget_bytes", settings.memory_budget_bytes}};
    if (!s.options.reference.empty()) meta["reference"] = s.options.reference;
    nlohmann::ordered_json schedule = {{"mode", duet.cpus.empty() ? "turns" : "duet"}};
    if (!duet.cpus.empty()) {
      schedule["cpus"] = duet.cpus;
      schedule["swap"] = "pair r: base on cpus[r % 2], current on cpus[(r + 1) % 2]; llvmpipe in the calling thread";
    }
    if (a.duet && duet.cpus.empty()) schedule["duet_refused"] = duet.refused;
    nlohmann::ordered_json stopping = {{"rule", width_rule ? (a.target_ratio_ci > 0 ? "width" : "fixed") : "verdict"}};
    if (!width_rule) {
      stopping["looks"] = plan.looks;
      stopping["threshold"] = a.threshold_pct / 100;
      stopping["budget_s"] = budget_s;
      stopping["correction"] = "Bonferroni over the looks: p-values times the looks, intervals at 1 - 0.05 / looks";
    }
    meta["ab"] = {{"pair_id", id},
                  {"side", s.name},
                  {"schedule", schedule},
                  {"stopping", stopping},
                  {"order", !duet.cpus.empty() ? "each repetition one pair of launches measures every unit still short of "
                                      "pairs, the two at the same time on a CPU each, a block of frames each turn "
                                      "and the next turn once both have ended theirs, starting each unit together; "
                                      "the CPUs swap by repetition"
                            : batched ? "each repetition one pair of launches measures every unit still short of "
                                      "pairs, the two at once, taking turns a block of frames each (ABBA) and "
                                      "starting each unit together; the side that goes first alternates by "
                                      "repetition and unit"
                                    : "each pair's two launches at once, taking turns a block of frames each "
                                      "(ABBA); the side that goes first alternates by repetition"},
                  {"launches", batched ? "per-repetition" : "per-unit"},
                  {"input_cache", bool(shares_inputs[k])},
                  {"min_pairs", o.repetitions},
                  {"max_pairs", a.max_repetitions},
                  {"target_ratio_ci", width_rule ? a.target_ratio_ci : 0.0},
                  {"base_executable", sides[0].executable},
                  {"current_executable", sides[1].executable},
                  {"base_args", a.base_args},
                  {"current_args", a.current_args},
                  {"base_techniques", a.base_techniques},
                  {"current_techniques", a.current_techniques}};
    writers.push_back(std::make_unique<RunWriter>(s.dir, std::move(meta)));
    plan.sides.push_back({s.name, s.executable, childArgs(s.options, m.trust.source, settings.gpu_queries),
                          s.dir + "/logs", s.dir + "/images", shares_inputs[k]});
  }
  m.context.reset();  // the children make their own
  plan.config_timeout_s = o.config_timeout;
  plan.seed = o.seed;
  plan.work_dir = dir + "/.launches";
  plan.save_images = o.save_images;
  plan.batched = batched;

  const StopOnSignal stop;
  const auto start = Clock::now();
  RunHooks hooks;
  hooks.stop = stop.flag();
  if (!o.quiet) {
    hooks.progress = [&](std::size_t done, std::size_t total, const std::string& current) {
      printProgress(done, total, current, start);
    };
  }
  std::vector<GroupSink> sinks;
  BusyTally busy;  // over both sides' results
  for (auto& w : writers) {
    RunWriter* writer = w.get();
    sinks.push_back([writer, &busy](const std::vector<ConfigResult>& group) {
      for (const ConfigResult& r : group) {
        writer->add(r);
        busy.add(r.other_cpu, r.other_cpu_own);
      }
    });
  }
  const std::vector<SideOutcome> outcomes = runLaunched(configs, plan, hooks, sinks);
  const double wall = secondsSince(start);
  for (std::size_t k = 0; k < sides.size(); ++k) {
    nlohmann::ordered_json extra;
    for (const char* key : kChildKeys)
      if (outcomes[k].child_meta.is_object() && outcomes[k].child_meta.contains(key))
        extra[key] = outcomes[k].child_meta[key];
    if (outcomes[k].child_meta.is_object() && outcomes[k].child_meta.contains("settings"))
      extra["child_settings"] = outcomes[k].child_meta["settings"];
    extra["totals"] = totalsJson(outcomes[k].totals);
    if (!outcomes[k].stops.empty()) extra["ab_stops"] = outcomes[k].stops;
    extra["wall_s"] = wall;
    writers[k]->finish(stop.stopped() ? "interrupted" : "complete", extra);
  }
  if (!o.quiet) {
    std::cerr << "texbench: ab: " << writers[0]->done() << " of " << configs.size() << " configs, "
              << outcomes[0].totals.launches << " pairs of launches, in " << dir << "/base and " << dir << "/current ("
              << writers[0]->failed() + writers[1]->failed() << " failed); judge with: texbench compare " << dir
              << "/base " << dir << "/current\n";
  }
  // Never silent, --quiet or not (counted over both directories' configs).
  if (busy.busy > 0) std::cerr << "texbench: ab: " << busy.warning(static_cast<int>(2 * configs.size())) << '\n';
  if (!placed.empty() && o.quiet) std::cerr << "texbench: " << placed << '\n';
  return stop.stopped() ? 130 : 0;
}

}  // namespace

std::function<int()> addAbCommand(CLI::App& app, std::vector<std::string> argv) {
  CLI::App* cmd = app.add_subcommand(
      "ab", "Measure a suite with two executables (or settings) side by side, taking turns or at once (--duet), for compare");
  auto a = std::make_shared<AbOptions>();
  a->run.argv = std::move(argv);
  a->run.repetitions = 4;
  // A launch is one of several pairs whose scatter is the interval: a short one each suffices
  // (docs/gate.md, "What it costs").
  a->run.min_time = 0.1;
  a->run.in_ab = true;
  a->run.max_time = 0.2;
  addMeasurementOptions(*cmd, a->run);
  cmd->add_option("--base-exe", a->base_exe,
                  "The baseline texbench executable (default with --base-techniques/--current-techniques: this one)");
  cmd->add_option("--current-exe", a->current_exe, "The texbench to judge (default: this one)");
  cmd->add_option("--base-args", a->base_args, "Flags for the base side only, e.g. '--backend osmesa'");
  cmd->add_option("--current-args", a->current_args, "Flags for the current side only, e.g. '--size 512x563'");
  cmd->add_option("--base-techniques", a->base_techniques,
                  "A technique folder for the base side only (repeatable): with --current-techniques, two versions "
                  "of one technique measured as a pair");
  cmd->add_option("--current-techniques", a->current_techniques,
                  "A technique folder for the current side only (repeatable)");
  cmd->add_option("--out", a->run.out, "Directory for DIR/base and DIR/current (default reports/ab/<UTC timestamp>)");
  cmd->add_option("--repetitions", a->run.repetitions,
                  "Pairs of launches per config at least (default 4, at least 2): the gate's sampling unit");
  cmd->add_option("--max-repetitions", a->max_repetitions,
                  "Pairs of launches per config at most (default 32; 12 with --target-ratio-ci)");
  cmd->add_option("--target-ratio-ci", a->target_ratio_ci,
                  "Stop on width instead: add pairs until each ratio's 95% interval is +- this fraction, e.g. 0.025 "
                  "(0: exactly --repetitions pairs)");
  cmd->add_option("--threshold", a->threshold_pct,
                  "Pairs are added to a unit until each config's ratio is clearly within 1 +- this percentage or "
                  "clearly past it (default 1; compare judges these runs at it)");
  cmd->add_option("--budget", a->budget,
                  "Time for the pairs, e.g. 180, 90s, 3m (default 3m for up to 27 configs, longer in proportion; "
                  "0: none): open units get more pairs while it lasts");
  cmd->add_flag("--duet,!--no-duet", a->duet,
                "Launch both sides at the same moment, each pinned to its own CPU drawing in its calling thread, "
                "the CPUs swapped between pairs (needs two quiet CPUs; else the sides take turns, said)");
  cmd->add_flag("--launch-per-unit", a->launch_per_unit,
                "A fresh pair of launches for every unit and repetition, not one a repetition for all units "
                "(slower; a crash then costs only the unit's launch)");
  cmd->add_flag("--no-input-cache", a->no_input_cache,
                "Derive the cone maps in every launch, not once a side (slower; the maps are the same)");
  return [cmd, a]() -> int {
    if (!cmd->parsed()) return -1;
    return abCommand(*a);
  };
}

}  // namespace texbench
