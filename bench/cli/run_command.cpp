#include "cli/run_command.hpp"

#include <iostream>
#include <memory>
#include <optional>

#include "runner/launched_run.hpp"
#include "cli/frontier_command.hpp"
#include "cli/plot_step.hpp"
#include "cli/run_options.hpp"
#include "cli/technique_options.hpp"
#include "core/child_process.hpp"
#include "core/errors.hpp"
#include "core/machine_load.hpp"
#include "core/parse.hpp"
#include "core/stop_signal.hpp"
#include "core/turns.hpp"
#include "report/json_report.hpp"
#include "report/run_writer.hpp"
#include "runner/runner.hpp"
#include "suite/relative_cost.hpp"

#include <algorithm>
#include <cstdio>

namespace texbench {
namespace {

// --repetitions with the run-wide interleave: every launch measures every config, in its rounds.
bool wholeSelection(const RunOptions& o, const RunSettings& s) {
  return s.interleave == Interleave::run && o.repetitions > 1 && !o.isolate;
}

// Whether a round names a moment every config of its launch shared.
bool roundsShared(const RunOptions& o, const RunSettings& s, bool launched) {
  return s.interleave == Interleave::run && (!launched || wholeSelection(o, s));
}

// meta.json's interleave, as the run ended: the mode, whether rounds were shared, the budget and
// the chunks it was measured in (this process's; a launched run's are its children's).
nlohmann::ordered_json interleaveMeta(const RunOptions& o, const RunSettings& s, bool launched,
                                      const nlohmann::ordered_json& chunks, const std::vector<std::string>& notes) {
  return {{"mode", interleaveName(s.interleave)},
          {"rounds_shared", roundsShared(o, s, launched)},
          {"memory_budget_bytes", s.memory_budget_bytes},
          {"chunks", chunks},
          {"notes", notes}};
}

int runSuiteCommand(RunOptions o) {
  const TechniqueCatalog catalog = loadCatalog(o.techniques, o.shaders);
  o.techniques = catalog.folders();  // the environment's too: a launched run's children are told them
  const std::vector<ConfigSpec> configs = selectConfigs(o, catalog);
  RunSettings s = runSettings(o);  // bad flags are refused even with --list
  if (o.list) {
    for (const ConfigSpec& c : configs) std::cout << c.name << '\n';
    return 0;
  }
  requireImagesIfNeeded(s.save_images, configs);
  // A child of texbench ab works only in its turns, starting up included.
  std::optional<TurnClient> turns;
  if (!o.worker_turns.empty()) {
    const std::size_t comma = o.worker_turns.find(',');
    if (comma == std::string::npos) throw UsageError("--worker-turns " + o.worker_turns + ": READ_FD,WRITE_FD");
    turns.emplace(static_cast<int>(parseNumber("--worker-turns", o.worker_turns.substr(0, comma))),
                  static_cast<int>(parseNumber("--worker-turns", o.worker_turns.substr(comma + 1))));
    turns->take();
  }
  if (o.count_steps && !isWorker(o)) noteUncountedTechniques(catalog, configs);
  const std::string placed = placeAutomatically(s, "run");
  MeasuringContext m = openMeasuringContext(o, s);
  if (!isWorker(o)) checkFolderPrograms(catalog, configs, o.count_steps);
  if (turns) turns->give();
  const std::string dir = o.out.empty() ? defaultOutDir() : o.out;
  makeRunDir(dir, s.save_images, !isWorker(o));
  s.image_dir = dir + "/images";
  s.source = m.trust.source;
  s.gpu_queries = m.gpu_queries;
  const bool launched = !isWorker(o) && (o.isolate || o.repetitions > 1);
  nlohmann::ordered_json meta = runMeta(o, m, s, configs.size(), launched);
  meta["techniques"] = techniquesMeta(catalog, configs);
  // Whether a round names a moment every config shared (one process, run-wide rounds): the
  // writer's relative costs divide by the round's level only then (suite/relative_cost.hpp).
  meta["interleave"] = {{"mode", interleaveName(s.interleave)},
                        {"rounds_shared", roundsShared(o, s, launched)},
                        {"memory_budget_bytes", s.memory_budget_bytes}};
  if (!o.reference.empty()) meta["reference"] = o.reference;
  RunWriter writer(dir, std::move(meta));
  // Said once every input has passed (a refusal stays one line): here, or with --quiet after the
  // run, beside the busy warning, since it changes what the frame times mean.
  if (!placed.empty() && !o.quiet) std::cerr << "texbench: " << placed << '\n';

  const StopOnSignal stop;
  const auto start = Clock::now();
  RunHooks hooks;
  hooks.stop = stop.flag();
  hooks.turns = turns ? &*turns : nullptr;
  BusyTally busy;
  const GroupSink write = [&](const std::vector<ConfigResult>& group) {
    for (const ConfigResult& r : group) {
      writer.add(r);
      busy.add(r.other_cpu, r.other_cpu_own);
    }
  };
  hooks.group_done = write;
  RunLog log;
  hooks.log = &log;
  std::vector<std::string> notes;
  hooks.note = [&](const std::string& note) {
    notes.push_back(note);
    if (!o.quiet) std::cerr << "texbench: note: " << note << '\n';
  };
  if (!o.quiet) {
    hooks.progress = [&](std::size_t done, std::size_t total, const std::string& current) {
      printProgress(done, total, current, start);
    };
  }
  nlohmann::ordered_json extra;
  if (launched) {
    m.context.reset();  // the children make their own; this one is not needed while they run
    LaunchPlan plan;
    RunOptions child = o;
    placementFlags(child, s);  // the children keep to where this run was placed, without a look of their own
    plan.sides.push_back({"", selfExecutable(), childArgs(child, m.trust.source, m.gpu_queries), dir + "/logs", s.image_dir});
    plan.repetitions = o.repetitions;
    plan.config_timeout_s = o.config_timeout;
    plan.seed = o.seed;
    plan.work_dir = dir + "/.launches";
    plan.save_images = s.save_images;
    plan.whole_selection = wholeSelection(o, s);
    const SideOutcome outcome = runLaunched(configs, plan, hooks, {write}).front();
    extra["totals"] = totalsJson(outcome.totals);
    if (outcome.child_meta.is_object() && outcome.child_meta.contains("settings"))
      extra["child_settings"] = outcome.child_meta["settings"];
  } else {
    extra["totals"] = totalsJson(runConfigs(*m.context, m.caps, catalog, configs, s, hooks));
    // A child taking turns writes its files in a turn, never kept: it exits, which hands it back
    // and leaves the other side's last frames undisturbed.
    try {
      if (turns) turns->take();
    } catch (const std::exception&) {
      // The parent has stopped giving turns (it was stopped): write what was measured anyway.
    }
  }
  extra["wall_s"] = secondsSince(start);
  {
    nlohmann::ordered_json chunks = nlohmann::ordered_json::array();
    for (const ChunkLog& c : log.chunks) chunks.push_back({{"configs", c.configs}, {"bytes", c.bytes}, {"rounds", c.rounds}});
    extra["interleave"] = interleaveMeta(o, s, launched, chunks, notes);
  }
  writer.finish(stop.stopped() ? "interrupted" : "complete", extra, log);
  if (!o.quiet) {
    std::cerr << "texbench: " << writer.done() << " of " << configs.size() << " configs in " << dir << "/ ("
              << writer.failed() << " failed, " << writer.skipped() << " skipped; timing "
              << timingSourceName(m.trust.source) << ")\n";
  }
  // Never silent, --quiet or not: a busy machine moves every number the run wrote.
  if (!isWorker(o) && busy.busy > 0) std::cerr << "texbench: " << busy.warning(static_cast<int>(configs.size())) << '\n';
  // Never silent either: absolute milliseconds of such a run hold the machine's moments.
  if (!isWorker(o) && writer.speedSpread() > kSpeedMovedWarning) {
    char line[320];
    std::snprintf(line, sizeof line,
                  "texbench: warning: the machine's speed moved by %.1f%% over the run (speed index, 5th to 95th "
                  "percentile of %d rounds: rounds.csv, meta.json speed): median_ms carries it, rel_cost does not\n",
                  writer.speedSpread() * 100, writer.speedRounds());
    std::cerr << line;
  }
  if (!placed.empty() && o.quiet) std::cerr << "texbench: " << placed << '\n';
  if (stop.stopped()) return 130;
  // A run with fidelity answers "which is cheapest for its quality" on its own renderer at once:
  // RUN/frontier, which its page links (compile targets are added by texbench frontier).
  if (s.fidelity && !isWorker(o)) {
    const std::string said = writeRunFrontier(dir);
    if (!o.quiet) std::cerr << "texbench: " << said << '\n';
  }
  if (o.plots && !isWorker(o)) {
    const PlotOutcome plots = drawPlots(dir, stop.flag());
    if (!o.quiet || plots.failed || plots.stopped) std::cerr << "texbench: " << plots.message << '\n';
    if (plots.stopped) return kStoppedExitCode;
    if (plots.failed) return static_cast<int>(ExitCode::failure);
  }
  return 0;
}

}  // namespace

std::function<int()> addRunCommand(CLI::App& app, std::vector<std::string> argv) {
  CLI::App* cmd = app.add_subcommand("run", "Measure a suite's configs into CSV and JSON reports");
  auto o = std::make_shared<RunOptions>();
  o->argv = std::move(argv);
  addMeasurementOptions(*cmd, *o);
  cmd->add_option("--out", o->out, "Directory for the reports (default reports/runs/<UTC timestamp>)");
  cmd->add_option("--repetitions", o->repetitions,
                  "Measure each config R times, each time in a fresh process (default 1)");
  cmd->add_flag("--isolate", o->isolate, "Measure each config (paired group) in a child process");
  cmd->add_flag("--list", o->list, "Print the expanded config names and exit");
  addRunOnlyOptions(*cmd, *o);
  cmd->add_flag("--plots", o->plots, "Draw DIR/plots/ with scripts/plot at the end (needs matplotlib)");
  // The parent of a launched run talks to its children through these.
  cmd->add_option("--worker-configs", o->worker_configs)->group("");
  cmd->add_option("--worker-repetition", o->worker_repetition)->group("");
  cmd->add_option("--worker-turns", o->worker_turns)->group("");
  cmd->add_flag("--worker-brief", o->worker_brief)->group("");
  cmd->add_option("--worker-input-cache", o->worker_input_cache)->group("");
  return [cmd, o]() -> int {
    if (!cmd->parsed()) return -1;
    // Run-wide, every member draws in every round until every member may stop, so the slowest
    // sets the run's length: 1 s of a member's own blocks (50 rounds of 20 ms) unless given.
    const bool run_wide = (o->interleave.empty() && o->worker_turns.empty()) || o->interleave == "run";
    if (run_wide && cmd->count("--max-time") == 0) o->max_time = std::max(kRunWideMaxTime, o->min_time);
    return runSuiteCommand(*o);
  };
}

}  // namespace texbench
