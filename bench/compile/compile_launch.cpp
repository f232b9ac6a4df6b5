#include "compile/compile_launch.hpp"

#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <sstream>

#include "compile/compile_files.hpp"
#include "core/child_process.hpp"
#include "core/errors.hpp"
#include "core/input_file.hpp"

namespace texbench {
namespace {

namespace fs = std::filesystem;

struct Running {
  std::size_t index;
  std::unique_ptr<Child> child;
  std::string dir, log;
};

// What a finished child left: its rows and meta, or why there are none.
void collect(TargetOutcome& out, const Running& r, const ChildOutcome& how) {
  out.seconds = how.seconds;
  if (!how.ok()) {
    std::string line = lastLine(r.log);
    constexpr std::string_view prefix = "texbench: ";
    if (line.rfind(prefix, 0) == 0) line.erase(0, prefix.size());
    out.reason = line.empty() ? "its process " + how.describe() : line + " (" + how.describe() + ")";
    return;
  }
  try {
    out.rows = readCompileCsv(r.dir + "/" + kCompileCsv);
    readCompilerStats(r.dir + "/" + kCompileJson, out.rows);
    out.meta = nlohmann::ordered_json::parse(readInputFile(r.dir + "/meta.json", kMaxJsonBytes));
    out.ok = true;
  } catch (const std::exception& e) {
    out.reason = std::string("its output could not be read: ") + e.what();
  }
}

// A signal stopped the command: a child that has already exited keeps its outcome; every other
// one is asked to stop, all at once, and given one grace together (inside the parent's own
// deadline, core/stop_signal.hpp), its reason the signal's, not the last line it logged (a
// driver's or the shim's stderr, which says nothing of why it ended); targets not yet started
// say so.
void stopTargets(const CompileLaunch& l, std::size_t next, std::vector<Running>& running,
                 std::vector<TargetOutcome>& outcomes) {
  std::vector<Child*> still;
  for (Running& r : running) {
    ChildOutcome how;
    if (r.child->finished(how)) {
      collect(outcomes[r.index], r, how);
      continue;
    }
    outcomes[r.index].seconds = r.child->seconds();
    outcomes[r.index].reason = kStoppedReason;
    outcomes[r.index].stopped = true;
    still.push_back(r.child.get());
  }
  stopChildren(still);
  running.clear();
  for (std::size_t i = next; i < l.targets.size(); ++i) {
    outcomes[i].target = std::string(l.targets[i]->name);
    outcomes[i].reason = std::string("not started: ") + kStoppedReason;
    outcomes[i].stopped = true;
  }
}

}  // namespace

std::vector<TargetOutcome> launchTargets(const CompileLaunch& l) {
  std::vector<TargetOutcome> outcomes(l.targets.size());
  std::vector<Running> running;
  std::size_t next = 0;
  while (next < l.targets.size() || !running.empty()) {
    while (next < l.targets.size() && static_cast<int>(running.size()) < std::max(1, l.jobs) &&
           !(l.stop && *l.stop)) {
      const CompileTarget& t = *l.targets[next];
      outcomes[next].target = std::string(t.name);
      Running r{next, nullptr, l.scratch + "/" + std::string(t.name), l.scratch + "/" + std::string(t.name) + ".log"};
      std::vector<std::string> argv{l.exe};
      argv.insert(argv.end(), l.child_args.begin(), l.child_args.end());
      argv.insert(argv.end(), {"--worker-target", std::string(t.name), "--out", r.dir});
      r.child = std::make_unique<Child>(argv, r.log);
      running.push_back(std::move(r));
      ++next;
    }
    if (l.stop && *l.stop) {
      stopTargets(l, next, running, outcomes);
      break;
    }
    for (auto it = running.begin(); it != running.end();) {
      ChildOutcome how;
      bool done = it->child->waitFor(0.02, how);
      if (!done && it->child->seconds() > l.timeout_s) {
        it->child->kill();
        how.kind = ChildOutcome::Kind::timed_out;
        how.seconds = it->child->seconds();
        done = true;
      }
      if (!done) {
        ++it;
        continue;
      }
      collect(outcomes[it->index], *it, how);
      it = running.erase(it);
    }
  }
  return outcomes;
}

std::vector<CompileRow> joinTargets(const std::vector<TargetOutcome>& outcomes,
                                    const std::vector<std::string>& config_order) {
  // Each target's rows by config, in the child's order.
  std::vector<std::map<std::string, std::vector<const CompileRow*>>> by_config(outcomes.size());
  for (std::size_t t = 0; t < outcomes.size(); ++t)
    for (const CompileRow& r : outcomes[t].rows) by_config[t][r.name].push_back(&r);
  std::vector<CompileRow> rows;
  for (const std::string& name : config_order)
    for (auto& target_rows : by_config)
      if (auto it = target_rows.find(name); it != target_rows.end())
        for (const CompileRow* r : it->second) rows.push_back(*r);
  return rows;
}

}  // namespace texbench
