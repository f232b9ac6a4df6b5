#include "runner/launched_run.hpp"

#include <cmath>
#include <filesystem>
#include <map>
#include <set>

#include "core/child_process.hpp"
#include "core/errors.hpp"
#include "core/turns.hpp"
#include "gate/comparison.hpp"
#include "report/json_report.hpp"
#include "report/run_reader.hpp"
#include "suite/suites.hpp"
#include "suite/summary.hpp"

namespace texbench {
namespace {

namespace fs = std::filesystem;

std::string joinIndices(const std::vector<std::size_t>& unit) {
  std::string out;
  for (std::size_t i : unit) out += (out.empty() ? "" : ",") + std::to_string(i);
  return out;
}

// A child that measured configs its parent did not ask for runs another suite definition (an
// older texbench's built-in suite, say): its numbers would be matched to the wrong names.
std::string foreignConfig(const RunData& run, const std::vector<ConfigSpec>& configs,
                          const std::vector<std::size_t>& unit) {
  std::set<std::string> asked;
  for (std::size_t i : unit) asked.insert(configs[i].name);
  for (const ConfigResult& r : run.results)
    if (!asked.count(r.spec.name)) return r.spec.name;
  return "";
}

// One launch of one unit on one side: where its run directory and log go, its command line.
struct Launch {
  std::string tag, out, log;
  std::vector<std::string> argv;
  bool images = false;
};

// One child's command line and files for a unit's repetition on one side.
Launch planLaunch(const std::vector<std::size_t>& unit, int repetition, const LaunchSide& side, const LaunchPlan& p) {
  Launch l;
  l.tag = (side.name.empty() ? "" : side.name + "-") + "u" + std::to_string(unit.front()) + "-r" +
          std::to_string(repetition);
  l.out = p.work_dir + "/" + l.tag;
  l.log = p.work_dir + "/" + l.tag + ".log";
  fs::create_directories(l.out);
  l.argv = {side.executable};
  l.argv.insert(l.argv.end(), side.child_args.begin(), side.child_args.end());
  l.argv.insert(l.argv.end(), {"--worker-configs", joinIndices(unit), "--worker-repetition",
                               std::to_string(repetition), "--out", l.out, "--quiet"});
  l.images = p.save_images && repetition == 0;
  if (l.images) l.argv.push_back("--save-images");
  return l;
}

// What a finished launch measured: the child's results by name, or every config of the unit
// failed with the reason. Empty when the launch was stopped. `own_s` gets the child's own
// working time (its totals), 0 when it reported none.
std::map<std::string, ConfigResult> collect(const Launch& l, const ChildOutcome& outcome,
                                            const std::vector<ConfigSpec>& configs,
                                            const std::vector<std::size_t>& unit, const LaunchSide& side,
                                            SideOutcome& outcome_of_side, double& own_s) {
  own_s = 0;
  RunTotals& totals = outcome_of_side.totals;
  ++totals.launches;
  std::map<std::string, ConfigResult> by_name;
  if (outcome.kind == ChildOutcome::Kind::stopped) return by_name;
  std::string error;
  if (outcome.ok()) {
    try {
      RunData run = readRun(l.out);
      if (const std::string other = foreignConfig(run, configs, unit); !other.empty()) {
        error = "measured '" + other + "', not what this texbench's suite has at those positions: " +
                "the executables' suites differ; give both the same suite file";
      } else {
        for (ConfigResult& r : run.results) by_name.emplace(r.spec.name, std::move(r));
        if (outcome_of_side.child_meta.is_null()) outcome_of_side.child_meta = run.meta;
      }
      const RunTotals child = totalsFromJson(run.meta.value("totals", nlohmann::ordered_json()));
      totals += child;
      own_s = child.ownSeconds();
    } catch (const std::exception& e) {
      error = std::string("its output could not be read: ") + oneLine(e.what());
    }
  } else {
    error = outcome.describe();
    const std::string last = lastLine(l.log);
    if (outcome.kind == ChildOutcome::Kind::exited && !last.empty()) error += ": " + last;
  }
  for (std::size_t i : unit) {
    if (error.empty() && by_name.count(configs[i].name)) continue;
    ConfigResult failed;
    failed.spec = configs[i];
    failed.status = Status::failed;
    failed.error = error.empty() ? "the measuring process did not report it" : "measuring process " + error;
    by_name[configs[i].name] = std::move(failed);
  }
  if (!error.empty()) {
    // Keep what the child said for the user; its name says which unit and repetition.
    fs::create_directories(side.log_dir);
    std::error_code ec;
    fs::copy_file(l.log, side.log_dir + "/" + l.tag + ".log", fs::copy_options::overwrite_existing, ec);
  }
  if (l.images) {
    std::error_code ec;
    for (const auto& entry : fs::directory_iterator(l.out + "/images", ec))
      fs::rename(entry.path(), fs::path(side.image_dir) / entry.path().filename(), ec);
  }
  std::error_code ec;
  fs::remove_all(l.out, ec);
  fs::remove(l.log, ec);
  return by_name;
}

// Whether a unit has pairs enough: every config's paired interval within the target, or a
// launch failed (the config is failed whatever follows). launches[side][k]: config k's launches.
bool pairsEnough(const std::vector<std::vector<std::vector<ConfigResult>>>& launches, const LaunchPlan& plan) {
  if (plan.sides.size() != 2 || plan.pair_half_width <= 0) return true;
  for (std::size_t k = 0; k < launches[0].size(); ++k) {
    std::vector<double> d;
    for (std::size_t r = 0; r < launches[0][k].size() && r < launches[1][k].size(); ++r) {
      const ConfigResult &b = launches[0][k][r], &c = launches[1][k][r];
      if (b.status != Status::ok || c.status != Status::ok || b.cpu_ms.empty() || c.cpu_ms.empty()) return true;
      // The gate's own pair ratio: round by round where the launches took turns.
      const RepetitionSplit sb = splitByRepetition(b), sc = splitByRepetition(c);
      d.push_back(pairLogRatio(launchesOf(sb).front(), launchesOf(sc).front()));
    }
    if (d.size() >= 2 && pairedInterval(d, plan.level).half > plan.pair_half_width) return false;
  }
  return true;
}

}  // namespace

std::vector<SideOutcome> runLaunched(const std::vector<ConfigSpec>& configs, const LaunchPlan& plan,
                                     const RunHooks& hooks, const std::vector<GroupSink>& sinks) {
  std::vector<SideOutcome> outcomes(plan.sides.size());
  fs::create_directories(plan.work_dir);
  std::size_t done = 0;
  for (const auto& unit : measurementUnits(configs)) {
    if (hooks.stopRequested()) break;
    // per_config[side][k]: the launches of the unit's k-th config on that side.
    std::vector<std::vector<std::vector<ConfigResult>>> per_config(
        plan.sides.size(), std::vector<std::vector<ConfigResult>>(unit.size()));
    const int most = std::max(plan.repetitions, plan.max_repetitions);
    for (int rep = 0; rep < most && !hooks.stopRequested(); ++rep) {
      if (hooks.progress) {
        std::string what = configs[unit.front()].name;
        if (most > 1) what += " (repetition " + std::to_string(rep + 1) + "/" + std::to_string(most) + ")";
        hooks.progress(done, configs.size(), what);
      }
      std::vector<Launch> launches;
      for (const LaunchSide& side : plan.sides) launches.push_back(planLaunch(unit, rep, side, plan));
      const double timeout = plan.config_timeout_s * static_cast<double>(unit.size());
      std::vector<ChildOutcome> outcomes_now;
      if (plan.sides.size() == 1) {
        outcomes_now.push_back(runChild(launches[0].argv, launches[0].log, timeout, hooks.stop));
      } else {
        // Both sides at once, taking turns; the side that goes first alternates by repetition.
        std::vector<TurnChild> children;
        for (Launch& l : launches) {
          l.argv.insert(l.argv.end(), {"--worker-turns", std::to_string(kTurnReadFd) + "," + std::to_string(kTurnWriteFd)});
          // Each waits for the other's turns too: its time limit covers both.
          children.push_back({l.argv, l.log, timeout * static_cast<double>(plan.sides.size())});
        }
        outcomes_now = runTakingTurns(children, static_cast<std::size_t>(rep) % plan.sides.size(), hooks.stop);
      }
      if (hooks.stopRequested()) break;
      // Start-up cost: the wall time no child spent working. Children taking turns wait for
      // each other, so theirs is the pair's wall time less both children's work, shared.
      double wall = 0, own_all = 0;
      std::vector<double> own(plan.sides.size(), 0);
      for (std::size_t s = 0; s < plan.sides.size(); ++s) {
        auto results = collect(launches[s], outcomes_now[s], configs, unit, plan.sides[s], outcomes[s], own[s]);
        for (std::size_t k = 0; k < unit.size(); ++k)
          per_config[s][k].push_back(std::move(results[configs[unit[k]].name]));
        wall = std::max(wall, outcomes_now[s].seconds);
        own_all += own[s];
      }
      for (std::size_t s = 0; s < plan.sides.size(); ++s)
        if (own[s] > 0)
          outcomes[s].totals.launch_s += std::max(0.0, wall - own_all) / static_cast<double>(plan.sides.size());
      if (rep + 1 >= plan.repetitions && pairsEnough(per_config, plan)) break;
    }
    if (hooks.stopRequested()) break;  // an interrupted unit is not reported half-measured
    for (std::size_t s = 0; s < plan.sides.size(); ++s) {
      std::vector<ConfigResult> results;
      for (std::size_t k = 0; k < unit.size(); ++k) {
        ConfigResult r = combineRepetitions(std::move(per_config[s][k]), plan.seed);
        r.spec = configs[unit[k]];  // the parent's spec: group, index and request as the suite has them
        results.push_back(std::move(r));
      }
      pairRatios(results, plan.seed);
      if (s < sinks.size() && sinks[s]) sinks[s](results);
    }
    done += unit.size();
  }
  std::error_code ec;
  fs::remove_all(plan.work_dir, ec);
  if (hooks.progress) hooks.progress(done, configs.size(), "");
  return outcomes;
}

}  // namespace texbench
