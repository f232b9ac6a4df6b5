#pragma once
// `texbench compare`'s output: a table sorted by ratio (text for terminals, markdown for CI
// comments, JSON for machines) and a summary line with the counts per verdict and the
// geometric mean ratio.
#include <string>

#include <nlohmann/json.hpp>

#include "gate/comparison.hpp"

namespace texbench {

std::string compareText(const Comparison& c, const ComparisonOptions& o, bool markdown);
nlohmann::ordered_json compareJson(const Comparison& c, const ComparisonOptions& o);
std::string compareSummary(const Comparison& c);  // "regressed 1, unchanged 20, ...; geomean 1.012"

}  // namespace texbench
