#include "cli/launched_run.hpp"

#include <filesystem>
#include <map>

#include "core/child_process.hpp"
#include "core/errors.hpp"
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

// One launch of one unit: the child's results by name, or every config failed with the reason.
std::map<std::string, ConfigResult> launch(const std::vector<ConfigSpec>& configs,
                                           const std::vector<std::size_t>& unit, int repetition,
                                           const LaunchPlan& plan, const RunHooks& hooks, RunTotals& totals) {
  const std::string tag = "u" + std::to_string(unit.front()) + "-r" + std::to_string(repetition);
  const std::string out = plan.work_dir + "/" + tag;
  fs::create_directories(out);
  std::vector<std::string> args{selfExecutable()};
  args.insert(args.end(), plan.child_args.begin(), plan.child_args.end());
  args.insert(args.end(), {"--worker-configs", joinIndices(unit), "--worker-repetition", std::to_string(repetition),
                           "--out", out, "--quiet"});
  if (plan.save_images && repetition == 0) args.push_back("--save-images");
  const std::string log = plan.work_dir + "/" + tag + ".log";
  const ChildOutcome outcome =
      runChild(args, log, plan.config_timeout_s * static_cast<double>(unit.size()), hooks.stop);
  ++totals.launches;
  std::map<std::string, ConfigResult> by_name;
  if (outcome.kind == ChildOutcome::Kind::stopped) return by_name;
  std::string error;
  if (outcome.ok()) {
    try {
      RunData run = readRun(out);
      for (ConfigResult& r : run.results) by_name.emplace(r.spec.name, std::move(r));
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
    fs::create_directories(plan.log_dir);
    std::error_code ec;
    fs::copy_file(log, plan.log_dir + "/" + tag + ".log", fs::copy_options::overwrite_existing, ec);
  }
  if (plan.save_images && repetition == 0) {
    std::error_code ec;
    for (const auto& entry : fs::directory_iterator(out + "/images", ec))
      fs::rename(entry.path(), fs::path(plan.image_dir) / entry.path().filename(), ec);
  }
  std::error_code ec;
  fs::remove_all(out, ec);
  fs::remove(log, ec);
  return by_name;
}

}  // namespace

RunTotals runLaunched(const std::vector<ConfigSpec>& configs, const LaunchPlan& plan, const RunHooks& hooks) {
  RunTotals totals;
  fs::create_directories(plan.work_dir);
  std::size_t done = 0;
  for (const auto& unit : measurementUnits(configs)) {
    if (hooks.stopRequested()) break;
    std::vector<std::vector<ConfigResult>> per_config(unit.size());
    for (int rep = 0; rep < plan.repetitions && !hooks.stopRequested(); ++rep) {
      if (hooks.progress) {
        std::string what = configs[unit.front()].name;
        if (plan.repetitions > 1)
          what += " (repetition " + std::to_string(rep + 1) + "/" + std::to_string(plan.repetitions) + ")";
        hooks.progress(done, configs.size(), what);
      }
      auto results = launch(configs, unit, rep, plan, hooks, totals);
      if (hooks.stopRequested()) break;
      for (std::size_t k = 0; k < unit.size(); ++k) per_config[k].push_back(std::move(results[configs[unit[k]].name]));
    }
    if (hooks.stopRequested()) break;  // an interrupted unit is not reported half-measured
    std::vector<ConfigResult> results;
    for (std::size_t k = 0; k < unit.size(); ++k) {
      ConfigResult r = combineRepetitions(std::move(per_config[k]), plan.seed);
      r.spec = configs[unit[k]];  // the parent's spec: group, index and request as the suite has them
      results.push_back(std::move(r));
    }
    pairRatios(results, plan.seed);
    done += results.size();
    if (hooks.group_done) hooks.group_done(results);
  }
  std::error_code ec;
  fs::remove_all(plan.work_dir, ec);
  if (hooks.progress) hooks.progress(done, configs.size(), "");
  return totals;
}

}  // namespace texbench
