#pragma once
// A frontier dir (`texbench frontier --out DIR`): frontier.csv (one row per config, source and
// view, with its place on the frontier), frontier.json (the same with the inputs, the configs
// left out and the cheapest configs per quality bar), and what the command prints. The reader
// takes frontier.csv back (the plots, `texbench claims`), every field checked.
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "analysis/frontier.hpp"

namespace texbench {

inline constexpr const char* kFrontierCsv = "frontier.csv";
inline constexpr const char* kFrontierJson = "frontier.json";
inline constexpr int kFrontierSchemaVersion = 1;

// The quality bars the page's table and frontier.json's `cheapest` answer (dB).
inline constexpr double kFrontierBars[] = {30, 35, 40};

std::string frontierCsv(const FrontierReport& report);
// frontier.csv's fingerprint, which frontier.json carries as "frontier_csv_fnv1a": the reader
// refuses a pair whose rows are not the ones the JSON was written with.
std::string frontierCsvHash(std::string_view csv);
// frontier.json's text: {schema_version, kind: "frontier", meta, over_views, sources, views, rows,
// left_out, cheapest, frontier_csv_fnv1a (frontierCsvHash of the frontier.csv beside it)}, each
// list an entry a line, written without building the document whole.
std::string frontierJsonText(const FrontierReport& report, const nlohmann::ordered_json& meta,
                             std::optional<double> min_psnr, const std::string& csv_hash);
// Per source and scene, the frontier in order of cost (the summary over the views where there
// is one, else each view's), the configs left out counted by reason, and with `min_psnr` the
// cheapest config reaching it and its lead over the next technique's cheapest.
std::string frontierText(const FrontierReport& report, std::optional<double> min_psnr);

// DIR/frontier.csv and DIR/frontier.json read back and checked: UsageError naming the file,
// line and column (or the key) for anything texbench would not have written: a missing column,
// a cost that is not positive and finite, a PSNR that is NaN, on_frontier not 0 or 1, a row
// twice, a dominated_by or tied_with that names no config of its group, frontier.json of
// another kind or a newer schema.
FrontierReport readFrontierDir(const std::string& dir);

}  // namespace texbench
