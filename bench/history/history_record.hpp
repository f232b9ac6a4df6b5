#pragma once
// What a history keeps of one run: plain data, read from a run directory (historyRunOf) or from
// another database (texbench history merge), written by HistoryDb::addRuns.
#include <string>
#include <vector>

#include "report/run_reader.hpp"

namespace texbench {

// One measured config of a run: a point of its series.
struct HistoryPoint {
  std::string config, technique;
  double median_ms = 0, ci_low_ms = 0, ci_high_ms = 0;
  long long frames = 0;
  int repetitions = 1;
  double load_avg = -1, other_cpu = -1;  // -1: unknown
  double other_cpu_own = -1;             // on the run's own CPUs; busy is judged by it where known
  bool busy = false;                      // other processes took a quarter of a core or more
  double compile_ms = 0;
  long long program_bytes = 0;
  std::string technique_hash;             // the technique's version (meta.json techniques), "" if unrecorded
  double fragments = -1, steps_linear_mean = -1;  // why it costs what it costs; -1: not measured
};

// What makes a series, beside the config: the stack and the machine class and the settings that
// move the numbers (key: canonical JSON, label: for a reader). Not the executable or the build,
// which are what a history compares.
struct HistoryStack {
  std::string key, label;
};

struct HistoryRun {
  std::string run_id;     // meta.json run_id; for a run written before it, "content-" and a hash
  std::string commit;     // what the run is filed under
  bool commit_given = false;  // --commit named it, not the build
  std::string commit_time;    // ISO 8601, "" when unknown
  std::string date, host, source, texbench_version;
  HistoryStack stack;
  int configs = 0;        // configs in the run, measured or not
  std::vector<HistoryPoint> points;
};

// The stack and settings key of a run's meta.json (historyRunOf uses it; exposed for tests).
HistoryStack historyStackOf(const nlohmann::ordered_json& meta);

// A finished run as a history's points. `commit` (texbench history add --commit) files it
// under that name; without it the run's own commit, which must be known and clean. Throws
// UsageError naming the directory for a run that cannot be filed: interrupted, a test-only
// build, no commit, a modified tree, or nothing measured.
HistoryRun historyRunOf(const RunData& run, const std::string& commit);

// Whether text can name a commit: 1 to 64 of [A-Za-z0-9._/-], not starting with '-'.
bool validCommitName(const std::string& text);

}  // namespace texbench
