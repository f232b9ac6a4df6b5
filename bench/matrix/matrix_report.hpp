#pragma once
// `texbench matrix`'s outputs: matrix.json (everything), matrix.csv (one row per config and
// renderer), matrix.md (the tables and findings for a reader), and the text printed by default.
#include <string>

#include <nlohmann/json.hpp>

#include "matrix/matrix.hpp"

namespace texbench {

inline constexpr int kMatrixSchemaVersion = 1;

nlohmann::ordered_json matrixJson(const Matrix& m);
// Columns: config, technique, form, renderer, status, median_ms, ci_low_ms, ci_high_ms,
// relative, relative_ci_low, relative_ci_high, ratio, ratio_ci_low, ratio_ci_high, rank.
std::string matrixCsv(const Matrix& m);
std::string matrixMarkdown(const Matrix& m);
std::string matrixText(const Matrix& m);

}  // namespace texbench
