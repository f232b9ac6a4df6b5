#include "runner/launched_run.hpp"

#include <cmath>
#include <filesystem>
#include <map>
#include <numeric>
#include <optional>
#include <set>

#include "core/child_process.hpp"
#include "core/errors.hpp"
#include "core/turns.hpp"
#include "core/clock.hpp"
#include "gate/comparison.hpp"
#include "gate/sequential.hpp"
#include "report/json_report.hpp"
#include "report/run_reader.hpp"
#include "suite/suites.hpp"
#include "suite/summary.hpp"

namespace texbench {
namespace {

namespace fs = std::filesystem;

std::string joinIndices(const std::vector<std::size_t>& indices) {
  std::string out;
  for (std::size_t i : indices) out += (out.empty() ? "" : ",") + std::to_string(i);
  return out;
}

// A child that measured configs its parent did not ask for runs another suite definition (an
// older texbench's built-in suite, say): its numbers would be matched to the wrong names.
std::string foreignConfig(const RunData& run, const std::vector<ConfigSpec>& configs,
                          const std::vector<std::size_t>& indices) {
  std::set<std::string> asked;
  for (std::size_t i : indices) asked.insert(configs[i].name);
  for (const ConfigResult& r : run.results)
    if (!asked.count(r.spec.name)) return r.spec.name;
  return "";
}

// One launch on one side: the configs it measures (by position), where its run directory and log
// go, its command line.
struct Launch {
  std::string tag, out, log;
  std::vector<std::size_t> indices;
  std::vector<std::string> argv;
  bool images = false;
};

// One child's command line and files for `indices` (one unit, or a batch of them) in a
// repetition on one side; `tag` names its files (and the log kept if it fails).
Launch planLaunch(std::vector<std::size_t> indices, const std::string& tag, int repetition, std::size_t side_index,
                  const LaunchPlan& p) {
  const LaunchSide& side = p.sides[side_index];
  Launch l;
  l.tag = (side.name.empty() ? "" : side.name + "-") + tag;
  l.out = p.work_dir + "/" + l.tag;
  l.log = p.work_dir + "/" + l.tag + ".log";
  l.indices = std::move(indices);
  fs::create_directories(l.out);
  l.argv = {side.executable};
  l.argv.insert(l.argv.end(), side.child_args.begin(), side.child_args.end());
  l.argv.insert(l.argv.end(), {"--worker-configs", joinIndices(l.indices), "--worker-repetition",
                               std::to_string(repetition), "--out", l.out, "--quiet"});
  l.images = p.save_images && repetition == 0;
  if (l.images) l.argv.push_back("--save-images");
  if (p.batched) l.argv.push_back("--worker-brief");
  // --duet: each side a CPU of its own, swapped repetition by repetition.
  if (p.duet_cpus.size() == 2)
    l.argv.insert(l.argv.end(), {"--cpus", std::to_string(p.duet_cpus[(side_index + static_cast<std::size_t>(repetition)) % 2])});
  // The side's launches share its cone maps: the first derives them, the rest read them.
  if (side.shares_inputs)
    l.argv.insert(l.argv.end(),
                  {"--worker-input-cache", p.work_dir + "/inputs" + (side.name.empty() ? "" : "-" + side.name)});
  return l;
}

// What a finished launch reported: its results by name, and why it failed ("" when it did not).
// Nothing when it was stopped. `own_s`: the child's own working time (its totals), 0 without.
// `whole`: the failure is the launch's as a whole (its output unreadable, another suite), not
// one unit's (a crash, a time limit): no unit of it counts, and measuring again would not help.
struct Reported {
  std::map<std::string, ConfigResult> by_name;
  std::string error;
  bool whole = false;
  double own_s = 0;
};

Reported collect(const Launch& l, const ChildOutcome& outcome, const std::vector<ConfigSpec>& configs,
                 const LaunchSide& side, SideOutcome& outcome_of_side) {
  Reported rep;
  ++outcome_of_side.totals.launches;
  if (outcome.kind == ChildOutcome::Kind::stopped) return rep;
  // A child that failed still leaves the units it finished: the writer keeps its files valid.
  try {
    RunData run = readRun(l.out);
    if (const std::string other = foreignConfig(run, configs, l.indices); !other.empty()) {
      rep.error = "measured '" + other + "', not what this texbench's suite has at those positions: " +
                  "the executables' suites differ; give both the same suite file";
      rep.whole = true;
    } else {
      for (ConfigResult& r : run.results) rep.by_name.emplace(r.spec.name, std::move(r));
      if (outcome_of_side.child_meta.is_null() && outcome.ok()) outcome_of_side.child_meta = run.meta;
    }
    const RunTotals child = totalsFromJson(run.meta.value("totals", nlohmann::ordered_json()));
    outcome_of_side.totals += child;
    rep.own_s = child.ownSeconds();
  } catch (const std::exception& e) {
    if (outcome.ok()) {
      rep.error = std::string("its output could not be read: ") + oneLine(e.what());
      rep.whole = true;
    }
  }
  if (!outcome.ok() && !rep.whole) {
    rep.error = outcome.describe();
    const std::string last = lastLine(l.log);
    if (outcome.kind == ChildOutcome::Kind::exited && !last.empty()) rep.error += ": " + last;
  }
  if (!rep.error.empty()) {
    // Keep what the child said for the user; its name says which side and repetition.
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
  return rep;
}

ConfigResult failedResult(const ConfigSpec& spec, const std::string& error) {
  ConfigResult failed;
  failed.spec = spec;
  failed.status = Status::failed;
  failed.error = error.empty() ? "the measuring process did not report it" : "measuring process " + error;
  return failed;
}

// Whether every config of `unit` is in what the launch reported.
bool reportedWhole(const Reported& rep, const std::vector<ConfigSpec>& configs, const std::vector<std::size_t>& unit) {
  for (std::size_t i : unit)
    if (!rep.by_name.count(configs[i].name)) return false;
  return true;
}

// Which of a launch's units (in its order) a failed launch is charged to: the first it did not
// report whole, or, when it failed after reporting every one (at exit, say), the last. The
// units before it stand; those after it were not measured. units.size() when it did not fail.
std::size_t chargedUnit(const Reported& rep, const std::vector<ConfigSpec>& configs,
                        const std::vector<const std::vector<std::size_t>*>& units) {
  if (rep.error.empty()) return units.size();
  if (rep.whole) return 0;
  for (std::size_t k = 0; k < units.size(); ++k)
    if (!reportedWhole(rep, configs, *units[k])) return k;
  return units.size() - 1;
}

// A unit's launches so far: per_config[side][k], the k-th config's launches on that side.
struct UnitLaunches {
  std::vector<std::size_t> indices;
  std::vector<std::vector<std::vector<ConfigResult>>> per_config;
  bool finished = false, emitted = false;
  UnitLaunches(std::vector<std::size_t> unit, std::size_t sides)
      : indices(std::move(unit)), per_config(sides, std::vector<std::vector<ConfigResult>>(indices.size())) {}
  // The repetitions every side has measured: a repetition one side has and another not (a stop
  // in its middle) is dropped, so that each launch has its pair.
  std::size_t keepPairs() {
    std::size_t n = per_config.front().front().size();
    for (const auto& side : per_config) n = std::min(n, side.front().size());
    for (auto& side : per_config)
      for (auto& launches : side) launches.resize(n);
    return n;
  }
  // Files the unit's launch on `side`: the child's results, or `error` where it reported none.
  void add(std::size_t side, Reported& rep, const std::vector<ConfigSpec>& configs, const std::string& error) {
    for (std::size_t k = 0; k < indices.size(); ++k) {
      const ConfigSpec& spec = configs[indices[k]];
      auto it = rep.by_name.find(spec.name);
      per_config[side][k].push_back(it != rep.by_name.end() ? std::move(it->second) : failedResult(spec, error));
    }
  }
};

// Each config's pair log ratios so far (the gate's own: round by round where the launches drew
// together); none where a launch failed or reported no frames (the config is failed whatever
// follows).
std::optional<std::vector<std::vector<double>>> pairRatiosSoFar(const UnitLaunches& u) {
  const auto& launches = u.per_config;
  std::vector<std::vector<double>> out;
  for (std::size_t k = 0; k < launches[0].size(); ++k) {
    std::vector<double>& d = out.emplace_back();
    for (std::size_t r = 0; r < launches[0][k].size() && r < launches[1][k].size(); ++r) {
      const ConfigResult &b = launches[0][k][r], &c = launches[1][k][r];
      if (b.status != Status::ok || c.status != Status::ok || b.cpu_ms.empty() || c.cpu_ms.empty()) return std::nullopt;
      const RepetitionSplit sb = splitByRepetition(b), sc = splitByRepetition(c);
      d.push_back(pairLogRatio(launchesOf(sb).front(), launchesOf(sc).front()));
    }
  }
  return out;
}

// Whether a unit has pairs enough after `pairs` of them, and why ("" under the width rule or
// a fixed number). The width rule: every config's paired interval within the target. The
// verdict rule (plan.looks): at a look, every config settled, or the last look reached; between
// looks never (the budget is the caller's, at a look).
bool pairsEnough(const UnitLaunches& u, const LaunchPlan& plan, int pairs, std::string& why) {
  why.clear();
  if (plan.sides.size() != 2 || pairs < plan.repetitions) return pairs >= plan.repetitions;
  const auto d = pairRatiosSoFar(u);
  if (!d) return true;
  if (!plan.looks.empty()) {
    if (!isLook(plan.looks, pairs)) return false;
    bool settled = true;
    PairDesign plain = plan.design;
    plain.looks = 1;
    for (const std::vector<double>& x : *d)
      settled = settled && x.size() >= 2 &&
                standing(pairedEstimate(x, plan.design, plan.level), pairedEstimate(x, plain, plan.level), plan.threshold,
                         plan.past_p) != Standing::open;
    why = settled ? "settled" : nextLook(plan.looks, pairs) == 0 ? "most pairs" : "";
    return !why.empty();
  }
  if (plan.pair_half_width <= 0) return true;
  for (const std::vector<double>& x : *d)
    if (x.size() >= 2 && pairedInterval(x, plan.level, plan.design.cpu_swapped).half > plan.pair_half_width) return false;
  return true;
}

// The frame time a unit's configs drew in their last pair, on either side (the larger).
double lastDrawnMs(const UnitLaunches& u) {
  double most = 0;
  for (const auto& side : u.per_config) {
    double ms = 0;
    for (const auto& launches : side)
      if (!launches.empty())
        for (double f : launches.back().cpu_ms) ms += f;
    most = std::max(most, ms);
  }
  return most;
}

// The verdict rule's budget, at a look: whether the pairs to the next look, `per_pair_s` each,
// fit what is left of it.
bool nextLookFits(const LaunchPlan& plan, int pairs, double elapsed_s, double per_pair_s) {
  if (plan.looks.empty() || plan.budget_s <= 0) return true;
  const int next = nextLook(plan.looks, pairs);
  return elapsed_s + (next - pairs) * per_pair_s <= plan.budget_s;
}

void countStop(std::vector<SideOutcome>& outcomes, const std::string& why) {
  if (why.empty()) return;
  for (SideOutcome& o : outcomes) ++o.stops[why];
}

// The unit's repetitions combined into one result per config and side, handed to the sinks.
void emit(UnitLaunches& u, const std::vector<ConfigSpec>& configs, const LaunchPlan& plan,
          const std::vector<GroupSink>& sinks) {
  for (std::size_t s = 0; s < plan.sides.size(); ++s) {
    std::vector<ConfigResult> results;
    for (std::size_t k = 0; k < u.indices.size(); ++k) {
      ConfigResult r = combineRepetitions(std::move(u.per_config[s][k]), plan.seed);
      r.spec = configs[u.indices[k]];  // the parent's spec: group, index and request as the suite has them
      results.push_back(std::move(r));
    }
    // A unit of the whole selection holds many groups: each is paired on its own first member.
    std::vector<ConfigSpec> specs;
    for (const ConfigResult& r : results) specs.push_back(r.spec);
    for (const auto& group : measurementUnits(specs)) {
      std::vector<ConfigResult> members;
      for (std::size_t k : group) members.push_back(std::move(results[k]));
      pairRatios(members, plan.seed);
      for (std::size_t i = 0; i < group.size(); ++i) results[group[i]] = std::move(members[i]);
    }
    if (s < sinks.size() && sinks[s]) sinks[s](results);
  }
  u.emitted = true;
}

// Starts the launches (one side alone, or every side at once taking turns, `first` going first)
// and waits for them. unit_limits[l]: each of launch l's units' time limits, in its order.
std::vector<ChildOutcome> startLaunches(std::vector<Launch>& launches, const std::vector<std::vector<double>>& unit_limits,
                                        std::size_t first, const RunHooks& hooks, const UnitEnded& unit_ended,
                                        bool turns, TurnOrder order) {
  // A launch may take its units' limits together.
  const auto total = [](const std::vector<double>& limits) { return std::accumulate(limits.begin(), limits.end(), 0.0); };
  if (!turns) return {runChild(launches.front().argv, launches.front().log, total(unit_limits.front()), hooks.stop)};
  std::vector<TurnChild> children;
  for (std::size_t k = 0; k < launches.size(); ++k) {
    Launch& l = launches[k];
    l.argv.insert(l.argv.end(), {"--worker-turns", std::to_string(kTurnReadFd) + "," + std::to_string(kTurnWriteFd)});
    children.push_back({l.argv, l.log, total(unit_limits[k]), unit_limits[k]});
  }
  return runTakingTurns(children, first, hooks.stop, 10, unit_ended, order);
}

// Start-up cost: the wall time no child spent working. Children taking turns wait for each
// other, so theirs is the launches' wall time less every child's work, shared; children drawing
// together (--duet) work at once, so each one's is the wall time less its own work.
void addLaunchCost(const std::vector<ChildOutcome>& outcomes, const std::vector<double>& own,
                   const std::vector<std::size_t>& side_of, std::vector<SideOutcome>& sides, bool together) {
  double wall = 0, own_all = 0;
  for (std::size_t l = 0; l < outcomes.size(); ++l) {
    wall = std::max(wall, outcomes[l].seconds);
    own_all += own[l];
  }
  for (std::size_t l = 0; l < outcomes.size(); ++l)
    if (own[l] > 0)
      sides[side_of[l]].totals.launch_s += together ? std::max(0.0, wall - own[l])
                                                    : std::max(0.0, wall - own_all) / static_cast<double>(outcomes.size());
}

TurnOrder turnOrder(const LaunchPlan& plan) { return plan.duet_cpus.size() == 2 ? TurnOrder::together : TurnOrder::abba; }

double unitLimit(const std::vector<std::size_t>& unit, const LaunchPlan& plan) {
  // Each side waits for the other's turns too: a unit's limit covers every side's.
  return plan.config_timeout_s * static_cast<double>(unit.size() * plan.sides.size());
}

std::string repetitionNote(int rep, int most) {
  return most > 1 ? " (repetition " + std::to_string(rep + 1) + "/" + std::to_string(most) + ")" : "";
}

// Unit by unit: each repetition of a unit a fresh launch per side, round-robin.
void runUnitByUnit(std::vector<UnitLaunches>& units, const std::vector<ConfigSpec>& configs, const LaunchPlan& plan,
                   const RunHooks& hooks, const std::vector<GroupSink>& sinks, std::vector<SideOutcome>& outcomes) {
  const auto began = Clock::now();
  std::size_t done = 0;
  const int most = std::max(plan.repetitions, plan.max_repetitions);
  for (UnitLaunches& u : units) {
    if (hooks.stopRequested()) break;
    for (int rep = 0; rep < most && !hooks.stopRequested(); ++rep) {
      if (hooks.progress) hooks.progress(done, configs.size(), configs[u.indices.front()].name + repetitionNote(rep, most));
      std::vector<Launch> launches;
      std::vector<std::size_t> side_of;
      for (std::size_t s = 0; s < plan.sides.size(); ++s) {
        launches.push_back(planLaunch(u.indices, "u" + std::to_string(u.indices.front()) + "-r" + std::to_string(rep),
                                      rep, s, plan));
        side_of.push_back(s);
      }
      const std::vector<std::vector<double>> limits(launches.size(), {unitLimit(u.indices, plan)});
      const auto pair_began = Clock::now();
      const std::vector<ChildOutcome> now = startLaunches(launches, limits, static_cast<std::size_t>(rep) % launches.size(),
                                                          hooks, {}, plan.sides.size() > 1, turnOrder(plan));
      if (hooks.stopRequested()) break;
      std::vector<double> own(launches.size(), 0);
      for (std::size_t s = 0; s < launches.size(); ++s) {
        Reported r = collect(launches[s], now[s], configs, plan.sides[s], outcomes[s]);
        own[s] = r.own_s;
        if (chargedUnit(r, configs, {&u.indices}) == 0) r.by_name.clear();
        u.add(s, r, configs, r.error);
      }
      addLaunchCost(now, own, side_of, outcomes, turnOrder(plan) == TurnOrder::together);
      std::string why;
      if (pairsEnough(u, plan, rep + 1, why)) {
        countStop(outcomes, why);
        break;
      }
      if (isLook(plan.looks, rep + 1) && !nextLookFits(plan, rep + 1, secondsSince(began), secondsSince(pair_began))) {
        countStop(outcomes, "budget");
        break;
      }
    }
    if (hooks.stopRequested()) break;  // an interrupted unit is not reported half-measured
    emit(u, configs, plan, sinks);
    done += u.indices.size();
  }
  if (hooks.progress) hooks.progress(done, configs.size(), "");
}

// Repetition by repetition: one launch per side measures every unit still short of pairs.
void runBatched(std::vector<UnitLaunches>& units, const std::vector<ConfigSpec>& configs, const LaunchPlan& plan,
                const RunHooks& hooks, const std::vector<GroupSink>& sinks, std::vector<SideOutcome>& outcomes) {
  const auto began = Clock::now();
  std::size_t done = 0, next_emit = 0;
  const int most = std::max(plan.repetitions, plan.max_repetitions);
  // Results reach the sinks in suite order: a unit waits for the units before it to finish.
  const auto emitInOrder = [&](bool all_finished) {
    for (; next_emit < units.size(); ++next_emit) {
      UnitLaunches& u = units[next_emit];
      if (!u.finished) {
        if (!all_finished) return;
        continue;  // stopped: what finished is reported, what did not is not
      }
      emit(u, configs, plan, sinks);
    }
  };
  for (int rep = 0; rep < most && !hooks.stopRequested(); ++rep) {
    std::vector<std::size_t> pending;  // units (positions in `units`) this repetition measures
    for (std::size_t k = 0; k < units.size(); ++k)
      if (!units[k].finished) pending.push_back(k);
    if (pending.empty()) break;
    // left[side]: the pending units that side has still to measure in this repetition. A failed
    // launch leaves the units after the one it failed in; a launch of their own measures them.
    std::vector<std::vector<std::size_t>> left(plan.sides.size(), pending);
    const auto repetition_began = Clock::now();
    for (int attempt = 0; !hooks.stopRequested(); ++attempt) {
      std::vector<Launch> launches;
      std::vector<std::size_t> side_of;
      std::vector<std::vector<double>> limits;
      for (std::size_t s = 0; s < plan.sides.size(); ++s) {
        if (left[s].empty()) continue;
        std::vector<std::size_t> indices;
        limits.emplace_back();
        for (std::size_t k : left[s]) {
          indices.insert(indices.end(), units[k].indices.begin(), units[k].indices.end());
          limits.back().push_back(unitLimit(units[k].indices, plan));
        }
        launches.push_back(planLaunch(std::move(indices), "r" + std::to_string(rep) + "-a" + std::to_string(attempt),
                                      rep, s, plan));
        side_of.push_back(s);
      }
      if (launches.empty()) break;
      const std::vector<std::size_t> measuring = left[side_of.front()];
      const UnitEnded progress = [&](std::size_t launch, std::size_t units_done) {
        if (!hooks.progress || launch != 0 || units_done >= measuring.size()) return;
        hooks.progress(done, configs.size(), configs[units[measuring[units_done]].indices.front()].name +
                                                 repetitionNote(rep, most));
      };
      if (hooks.progress)
        hooks.progress(done, configs.size(), configs[units[measuring.front()].indices.front()].name + repetitionNote(rep, most));
      // The side that goes first alternates by repetition (and, in the children, by unit).
      const std::vector<ChildOutcome> now = startLaunches(
          launches, limits, static_cast<std::size_t>(rep) % launches.size(), hooks, progress, true, turnOrder(plan));
      if (hooks.stopRequested()) break;
      std::vector<double> own(launches.size(), 0);
      for (std::size_t l = 0; l < launches.size(); ++l) {
        const std::size_t s = side_of[l];
        Reported r = collect(launches[l], now[l], configs, plan.sides[s], outcomes[s]);
        own[l] = r.own_s;
        std::vector<const std::vector<std::size_t>*> measured;
        for (std::size_t k : left[s]) measured.push_back(&units[k].indices);
        const std::size_t charged = chargedUnit(r, configs, measured);
        std::vector<std::size_t> again;
        for (std::size_t j = 0; j < left[s].size(); ++j) {
          UnitLaunches& u = units[left[s][j]];
          if (j < charged) {
            u.add(s, r, configs, "");
          } else if (j == charged || r.whole) {
            for (std::size_t i : u.indices) r.by_name.erase(configs[i].name);
            u.add(s, r, configs, r.error);
          } else {
            again.push_back(left[s][j]);  // not reached: measured again in a launch of its own
          }
        }
        left[s] = std::move(again);
      }
      addLaunchCost(now, own, side_of, outcomes, turnOrder(plan) == TurnOrder::together);
    }
    if (hooks.stopRequested()) break;
    const double repetition_s = secondsSince(repetition_began);
    // What this repetition drew, in frame time, of every unit and of those left open: the open
    // units' share of the next repetitions (an expensive group costs more than a cheap config).
    double measured_ms = 0, open_ms = 0;
    for (std::size_t k : pending) {
      UnitLaunches& u = units[k];
      const double ms = lastDrawnMs(u);
      measured_ms += ms;
      std::string why;
      if (pairsEnough(u, plan, rep + 1, why)) {
        countStop(outcomes, why);
        u.finished = true;
        done += u.indices.size();
      } else {
        open_ms += ms;
      }
    }
    // At a look, the open units' pairs to the next look begin only where they fit the budget:
    // a repetition of them costs about a launch's start-up and their share of this one, with a
    // tenth to spare (a begun look is finished, so an estimate short of it overruns the budget).
    if (open_ms > 0 && isLook(plan.looks, rep + 1)) {
      const double launches = std::max(1.0, static_cast<double>(outcomes[0].totals.launches));
      const double start_up = std::min(repetition_s, outcomes[0].totals.launch_s / launches);
      const double per_pair = 1.1 * (start_up + (repetition_s - start_up) * open_ms / std::max(measured_ms, 1e-9));
      if (!nextLookFits(plan, rep + 1, secondsSince(began), per_pair)) {
        for (std::size_t k : pending) {
          UnitLaunches& u = units[k];
          if (u.finished) continue;
          countStop(outcomes, "budget");
          u.finished = true;
          done += u.indices.size();
        }
      }
    }
    emitInOrder(false);
  }
  // At the most pairs every unit is finished. Stopped, a unit with its least pairs is reported as
  // it stands (its interval wider than asked) and one short of them is not.
  const bool stopped = hooks.stopRequested();
  for (UnitLaunches& u : units) {
    if (u.finished) continue;
    if (stopped && u.keepPairs() < static_cast<std::size_t>(std::max(plan.repetitions, 1))) continue;
    u.finished = true;
    done += u.indices.size();
  }
  emitInOrder(true);
  if (hooks.progress) hooks.progress(done, configs.size(), "");
}

}  // namespace

std::vector<SideOutcome> runLaunched(const std::vector<ConfigSpec>& configs, const LaunchPlan& plan,
                                     const RunHooks& hooks, const std::vector<GroupSink>& sinks) {
  std::vector<SideOutcome> outcomes(plan.sides.size());
  fs::create_directories(plan.work_dir);
  std::vector<UnitLaunches> units;
  if (plan.whole_selection) {
    std::vector<std::size_t> all(configs.size());
    for (std::size_t i = 0; i < all.size(); ++i) all[i] = i;
    units.emplace_back(std::move(all), plan.sides.size());
  } else {
    for (auto& unit : measurementUnits(configs)) units.emplace_back(std::move(unit), plan.sides.size());
  }
  if (plan.batched && plan.sides.size() == 2)
    runBatched(units, configs, plan, hooks, sinks, outcomes);
  else
    runUnitByUnit(units, configs, plan, hooks, sinks, outcomes);
  std::error_code ec;
  fs::remove_all(plan.work_dir, ec);
  return outcomes;
}

}  // namespace texbench
