// A compile run as compare, claims and `compile --steps-from`'s readers take it: meta.json,
// compile.csv and (optionally) compile.json from one input, split at lines that are exactly "@@"
// (an input without one is all compile.csv), read with readCompileMeta, readCompileCsv and readCompileRun; then what every
// consumer of the rows does with them (the compile gate against itself and its report, the
// claims, the cost per step), since a row the reader lets through must not break any of them.
#include "compile/compile_claims.hpp"
#include "compile/compile_files.hpp"
#include "compile/compile_gate.hpp"
#include "compile/compile_gate_report.hpp"
#include "compile/step_costs.hpp"
#include "fuzz_input.hpp"
#include "report/json_text.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace texbench;
  const std::string text = fuzz::text(data, size);
  const std::size_t sep = text.find("\n@@\n");
  const std::string meta = sep == std::string::npos ? "{}" : text.substr(0, sep);
  std::string csv = sep == std::string::npos ? text : text.substr(sep + 4);
  // A third part, after a second "@@" line, is compile.json (issue 47: every reader reads it);
  // without one, the rows' own compile.json as compile writes it, so that readCompileRun reaches
  // the rows' checks whatever the JSON.
  std::string json;
  if (const std::size_t second = csv.find("\n@@\n"); second != std::string::npos) {
    json = csv.substr(second + 4);
    csv = csv.substr(0, second + 1);
  }
  const std::string dir = std::filesystem::path(fuzz::scratchFile("compile/meta.json", meta)).parent_path();
  fuzz::scratchFile("compile/compile.csv", csv);
  if (json.empty()) {
    json = "{}";
    try {
      json = jsonText(compileJson(readCompileCsv(dir + "/compile.csv"), nlohmann::ordered_json::object()));
    } catch (const std::exception&) {
    }
  }
  fuzz::scratchFile("compile/compile.json", json);
  fuzz::refusedOrAccepted([&] {
    const nlohmann::json m = readCompileMeta(dir);
    compileTargetList(m);
  });
  // The whole run as compare, claims and --targets-from read it (meta.json's kind, status and
  // schema; the rows' names, targets, duplicates and figures: issue 42). seed-interrupted is a
  // compile a SIGINT stopped (issue 47): "status": "interrupted", a target "stopped by a signal",
  // one "not started", the finished target's rows.
  fuzz::refusedOrAccepted([&] {
    const CompileRun run = readCompileRun(dir);
    compileTargetList(run.meta);
    judgeCompileClaims(run.rows);
  });
  fuzz::refusedOrAccepted([&] {
    const std::vector<CompileRow> rows = readCompileCsv(dir + "/compile.csv");
    const CompileComparison c = compareCompileRuns(rows, rows, CompileGateOptions{});
    const CompileGateContext ctx{dir, dir, "", "", 0.01};
    compileGateText(c, ctx, true);
    jsonText(compileGateJson(c, ctx));
    compileGateSummary(c);
    const std::vector<CompileClaim> claims = judgeCompileClaims(rows);
    compileClaimsText(claims, false);
    jsonText(compileClaimsJson(claims));
    stepCostsCsv(stepCosts(rows));
  });
  return 0;
}
