#pragma once
// What meta.json records about the machine and the build, read from /proc, /sys and uname.
#include <string>

#include <nlohmann/json.hpp>

namespace texbench {

// cpu_model, cores, cpu_mhz, caches, os, host, load_avg, date (UTC, ISO 8601), git_commit, git_dirty and
// git_commit_time (as built: report/build_commit.hpp), build_type (as configured), texbench_version.
nlohmann::ordered_json machineInfo();

// Now, UTC, ISO 8601 to the second ("2026-12-17T18:00:00Z"): meta.json's date, a history's times.
std::string utcNowIso();

// A run's identity, 32 hex digits from the system's random source: meta.json "run_id", how a
// history database knows a run it already holds (texbench history add and merge).
std::string newRunId();

}  // namespace texbench
