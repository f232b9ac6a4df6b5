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

// One entry per result: name, run_name, run_type "iteration", repetitions, repetition_index,
// threads, iterations (timed frames), real_time (median, reported clock), cpu_time (median wall
// time), time_unit "ms", and texbench's own fields as counters.
nlohmann::ordered_json benchmarkEntry(const ConfigResult& r);

// Writes `doc` to `path` through a temporary and a rename: the file is always whole.
void writeJsonAtomically(const std::string& path, const nlohmann::ordered_json& doc);

}  // namespace texbench
