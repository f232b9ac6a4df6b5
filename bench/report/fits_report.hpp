#pragma once
// fits.csv and the fits' results.json entries (suite/fits.hpp): the columns users read and
// the shape Google Benchmark's tools take.
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "suite/fits.hpp"

namespace texbench {

const std::vector<std::string>& fitColumns();
std::vector<std::string> fitFields(const SweepFit& f);

// The whole file, header first (every series listed, with a note where there is no fit).
std::string fitsCsv(const std::vector<SweepFit>& fits);

// One aggregate entry per fitted series: real_time and cpu_time are the slope (ms per step or
// per triangle), named SERIES/slope_per_<variable>; the line and its intervals beside it.
nlohmann::ordered_json fitEntries(const std::vector<SweepFit>& fits);

}  // namespace texbench
