#pragma once
// results.json in Google Benchmark's JSON shape (a `context` block, then `benchmarks`), so
// its tools/compare.py and whatever else reads that format can read texbench's runs; and
// meta.json, everything known about where and how the run ran.
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "suite/result.hpp"

namespace texbench {

// Google Benchmark's context fields, filled from this machine and run.
nlohmann::ordered_json benchmarkContext(const nlohmann::ordered_json& meta);

// A result's entries: name, run_name, run_type "iteration", repetitions, repetition_index,
// threads, iterations (timed frames), real_time (median, reported clock), cpu_time (median wall
// time), time_unit "ms", `label` (texbench's strings as key=value pairs) and texbench's numbers
// as counters (numbers only; one that does not exist is absent). With several repetitions, as
// Google Benchmark does: one iteration entry per repetition with that launch's figures, then
// the aggregates NAME_mean, NAME_median, NAME_stddev, NAME_cv (run_type "aggregate") of the
// launches' times and counters. A failed or skipped config is one entry with error_occurred
// and error_message and no time at all (no real_time a reader could take for 0 ms).
nlohmann::ordered_json benchmarkEntries(const ConfigResult& r);

// meta.json's `totals` and back (absent fields read as 0), so that a parent reading its
// children and a merge reading its shards sum the same numbers the runs wrote. totalsFromJson
// throws UsageError naming the field for one that is not a figure totalsJson would write
// (negative, fractional where a count, beyond 2^53, a string).
nlohmann::ordered_json totalsJson(const RunTotals& t);
RunTotals totalsFromJson(const nlohmann::ordered_json& totals);

// Writes `doc` to `path` through a temporary and a rename: the file is always whole.
void writeJsonAtomically(const std::string& path, const nlohmann::ordered_json& doc);

}  // namespace texbench
