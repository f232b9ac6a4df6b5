#pragma once
// Reads a run directory that `texbench run` wrote (meta.json, results.csv, samples.csv) back into
// the plain data the runner produced, samples attached: what `texbench merge`, the multi-process
// runner and the gate start from. The inverse of the reporters, checked against them in tests.
#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "suite/result.hpp"

namespace texbench {

struct RunData {
  std::string dir;
  nlohmann::ordered_json meta;
  std::vector<ConfigResult> results;  // in file order
};

// Throws UsageError for a run that never finished: meta.json still says "running" (its process
// was killed, or is still at work), so its results are a fragment that must not pass a gate.
// An interrupted run (SIGINT) says "interrupted" and is read: it stopped cleanly, and says so.
// The run directory format this texbench reads: meta.json's "schema" (absent before the field
// existed: 1). Throws UsageError for any other value, a string, a fraction or one too large
// for an integer included, quoting at most a readable part of it. readRun calls it.
inline constexpr int kRunSchema = 1;
void requireSchema(const RunData& run);

void requireFinished(const RunData& run);

// A meta.json value as text, for comparing two runs' keys and naming them: a string as it is,
// anything else as JSON, "" when absent.
std::string metaText(const nlohmann::ordered_json& meta, const char* key);

// The run's results by config name (pointers into run.results), for matching two runs.
std::map<std::string, const ConfigResult*> resultsByName(const RunData& run);

// Throws UsageError, one line naming the file (and line) and what is wrong: a missing
// directory or file, JSON that does not parse, a column absent, a value that does not parse,
// samples of a config results.csv does not hold, or a frame count that disagrees.
// Samples::skipped reads results.csv and meta.json alone, no frames attached, whether or not
// samples.csv is there: the matrix needs only the medians and their intervals (and reading a
// default run's 3 MB of samples would be most of its time), and committed baselines leave large
// sample files out. Everything else needs the frames.
enum class Samples { required, skipped };
RunData readRun(const std::string& dir, Samples samples = Samples::required);

}  // namespace texbench
