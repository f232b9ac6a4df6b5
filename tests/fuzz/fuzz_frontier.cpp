// A frontier dir as `texbench claims` and the page take it: frontier.json and frontier.csv from
// one input, split at the first line that is exactly "@@" (an input without one is all
// frontier.csv, beside a valid frontier.json), read with readFrontierDir; then what every consumer
// of a report does with it (the findings, the text with a quality bar, the JSON, the frontier
// rebuilt from its rows), since a row the reader lets through must not break any of them. The CSV
// part is also read as `texbench frontier` reads a compile dir's estimate.csv.
#include "analysis/frontier.hpp"
#include "analysis/frontier_claims.hpp"
#include "analysis/frontier_report.hpp"
#include "compile/pixel_estimate.hpp"
#include "fuzz_input.hpp"
#include "report/json_text.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace texbench;
  const std::string text = fuzz::text(data, size);
  const std::size_t sep = text.find("\n@@\n");
  const std::string json =
      sep == std::string::npos ? R"({"schema_version": 1, "kind": "frontier", "over_views": "worst"})" : text.substr(0, sep);
  const std::string csv = sep == std::string::npos ? text : text.substr(sep + 4);
  const std::string dir = std::filesystem::path(fuzz::scratchFile("frontier/frontier.json", json)).parent_path();
  fuzz::scratchFile("frontier/frontier.csv", csv);
  fuzz::refusedOrAccepted([&] {
    const FrontierReport report = readFrontierDir(dir);
    const std::vector<FrontierFinding> findings = frontierFindings(report);
    frontierFindingsText(findings, true);
    jsonText(frontierFindingsJson(findings));
    frontierText(report, 35.0);
    frontierJsonText(report, {}, 30.0, "");
    std::vector<FrontierPoint> points;
    for (const FrontierRow& r : report.rows)
      if (r.point.view != "all") points.push_back(r.point);
    frontierCsv(buildFrontier(points, report.left_out, OverViews::mean));
  });
  fuzz::refusedOrAccepted([&] { readEstimateCsv(dir + "/frontier.csv"); });
  return 0;
}
