#pragma once
// What meta.json records about the machine and the build, read from /proc, /sys and uname.
#include <nlohmann/json.hpp>

namespace texbench {

// cpu_model, cores, cpu_mhz, caches, os, host, load_avg, date (UTC, ISO 8601), git_commit and
// build_type (as configured), texbench_version.
nlohmann::ordered_json machineInfo();

}  // namespace texbench
