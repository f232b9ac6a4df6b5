#include "cli/launched_run.hpp"

#include <cmath>
#include <filesystem>
#include <map>
#include <set>

#include "core/child_process.hpp"
#include "core/errors.hpp"
#include "gate/rule.hpp"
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

// One launch of one unit on one side: the child's results by name, or every config failed with
// the reason.
std::map<std::string, ConfigResult> launch(const std::vector<ConfigSpec>& configs,
                                           const std::vector<std::size_t>& unit, int repetition,
                                           const LaunchSide& side, const LaunchPlan& plan, const RunHooks& hooks,
                                           SideOutcome& outcome_of_side) {
  const std::string tag = (side.name.empty() ? "" : side.name + "-") + "u" + std::to_string(unit.front()) +
                          "-r" + std::to_string(repetition);
  const std::string out = plan.work_dir + "/" + tag;
  fs::create_directories(out);
  std::vector<std::string> args{side.executable};
  args.insert(args.end(), side.child_args.begin(), side.child_args.end());
  args.insert(args.end(), {"--worker-configs", joinIndices(unit), "--worker-repetition", std::to_string(repetition),
                           "--out", out, "--quiet"});
  const bool images = plan.save_images && repetition == 0;
  if (images) args.push_back("--save-images");
  const std::string log = plan.work_dir + "/" + tag + ".log";
  const ChildOutcome outcome =
      runChild(args, log, plan.config_timeout_s * static_cast<double>(unit.size()), hooks.stop);
  RunTotals& totals = outcome_of_side.totals;
  ++totals.launches;
  std::map<std::string, ConfigResult> by_name;
  if (outcome.kind == ChildOutcome::Kind::stopped) return by_name;
  std::string error;
  if (outcome.ok()) {
    try {
      RunData run = readRun(out);
      if (const std::string other = foreignConfig(run, configs, unit); !other.empty()) {
        error = "measured '" + other + "', not what this texbench's suite has at those positions: " +
                "the executables' suites differ; give both the same suite file";
      } else {
        for (ConfigResult& r : run.results) by_name.emplace(r.spec.name, std::move(r));
        if (outcome_of_side.child_meta.is_null()) outcome_of_side.child_meta = run.meta;
      }
      const RunTotals child = totalsFromJson(run.meta.value("totals", nlohmann::ordered_json()));
      totals += child;
      totals.launch_s += std::max(0.0, outcome.seconds - child.ownSeconds());
    } catch (const std::exception& e) {
      error = std::string("its output could not be read: ") + oneLine(e.what());
    }
  } else {
    error = outcome.describe();
    const std::string last = lastLine(log);
    if (outcome.kind == ChildOutcome::Kind::exited && !last.empty()) error += ": " + last;
  }
  for (std::size_t i : unit) {
    if (error.empty() && by_name.count(configs[i].name)) continue;
    ConfigResult failed;
    failed.spec = configs[i];
    failed.status = "failed";
    failed.error = error.empty() ? "the measuring process did not report it" : "measuring process " + error;
    by_name[configs[i].name] = std::move(failed);
  }
  if (!error.empty()) {
    // Keep what the child said for the user; its name says which unit and repetition.
    fs::create_directories(side.log_dir);
    std::error_code ec;
    fs::copy_file(log, side.log_dir + "/" + tag + ".log", fs::copy_options::overwrite_existing, ec);
  }
  if (images) {
    std::error_code ec;
    for (const auto& entry : fs::directory_iterator(out + "/images", ec))
      fs::rename(entry.path(), fs::path(side.image_dir) / entry.path().filename(), ec);
  }
  std::error_code ec;
  fs::remove_all(out, ec);
  fs::remove(log, ec);
  return by_name;
}

// Which side launches first in a repetition: in turn, so that over two repetitions each side
// has been first and second once (ABBA).
std::vector<std::size_t> launchOrder(std::size_t sides, int repetition) {
  std::vector<std::size_t> order;
  for (std::size_t k = 0; k < sides; ++k) order.push_back((k + static_cast<std::size_t>(repetition)) % sides);
  return order;
}

// Whether a unit has pairs enough: every config's paired interval within the target, or a
// launch failed (the config is failed whatever follows). launches[side][k]: config k's launches.
bool pairsEnough(const std::vector<std::vector<std::vector<ConfigResult>>>& launches, const LaunchPlan& plan) {
  if (plan.sides.size() != 2 || plan.pair_half_width <= 0) return true;
  for (std::size_t k = 0; k < launches[0].size(); ++k) {
    std::vector<double> d;
    for (std::size_t r = 0; r < launches[0][k].size() && r < launches[1][k].size(); ++r) {
      const ConfigResult &b = launches[0][k][r], &c = launches[1][k][r];
      if (b.status != "ok" || c.status != "ok" || !(b.median_ms > 0) || !(c.median_ms > 0)) return true;
      d.push_back(std::log(c.median_ms / b.median_ms));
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
      for (std::size_t s : launchOrder(plan.sides.size(), rep)) {
        const LaunchSide& side = plan.sides[s];
        if (hooks.progress) {
          std::string what = configs[unit.front()].name;
          if (plan.repetitions > 1 || !side.name.empty()) {
            what += " (";
            if (most > 1) what += "repetition " + std::to_string(rep + 1) + "/" + std::to_string(most);
            if (!side.name.empty()) what += std::string(most > 1 ? ", " : "") + side.name;
            what += ")";
          }
          hooks.progress(done, configs.size(), what);
        }
        auto results = launch(configs, unit, rep, side, plan, hooks, outcomes[s]);
        if (hooks.stopRequested()) break;
        for (std::size_t k = 0; k < unit.size(); ++k)
          per_config[s][k].push_back(std::move(results[configs[unit[k]].name]));
      }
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
