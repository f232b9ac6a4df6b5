#include "cli/claims_command.hpp"
#include "cli/technique_options.hpp"

#include <algorithm>
#include <filesystem>
#include <iostream>
#include <memory>

#include "analysis/claims.hpp"
#include "analysis/frontier_claims.hpp"
#include "analysis/frontier_report.hpp"
#include "compile/compile_claims.hpp"
#include "compile/compile_files.hpp"
#include "core/errors.hpp"
#include "analysis/claims_report.hpp"
#include "report/run_reader.hpp"
#include "report/json_text.hpp"

namespace texbench {
namespace {

struct ClaimsOptions {
  std::vector<std::string> runs;
  std::vector<std::string> folders;  // --techniques: the versions the runs must have measured
  std::string format = "text";
};

int claims(const ClaimsOptions& o) {
  if (o.format != "text" && o.format != "markdown" && o.format != "json")
    throw UsageError("--format '" + o.format + "': use text, markdown or json");
  if (o.runs.empty())
    throw UsageError("claims needs one or more run directories (texbench run --suite claims)");
  // A frontier dir states what the frontier found (analysis/frontier_claims.hpp).
  const auto is_frontier = [](const std::string& dir) {
    std::error_code ec;
    return std::filesystem::exists(std::filesystem::path(dir) / kFrontierCsv, ec);
  };
  const std::size_t frontiers = static_cast<std::size_t>(std::count_if(o.runs.begin(), o.runs.end(), is_frontier));
  if (frontiers > 0) {
    if (frontiers < o.runs.size()) throw UsageError("claims takes frontier dirs alone, not with runs beside them");
    std::vector<FrontierFinding> findings;
    for (const std::string& dir : o.runs)
      for (FrontierFinding& f : frontierFindings(readFrontierDir(dir))) findings.push_back(std::move(f));
    if (o.format == "json")
      std::cout << jsonText(frontierFindingsJson(findings)) << '\n';
    else
      std::cout << frontierFindingsText(findings, o.format == "markdown");
    return 0;
  }
  // Compile runs ask the loop-form questions of each GPU compiler instead (compile_claims.hpp).
  std::vector<CompileRow> compiled;
  std::size_t compile_runs = 0;
  for (const std::string& dir : o.runs) {
    std::error_code ec;
    if (std::filesystem::is_directory(dir, ec) && !isCompileRun(dir) &&
        !std::filesystem::exists(std::filesystem::symlink_status(dir + "/results.csv", ec)))
      throw UsageError(dir + " holds neither compile.csv nor results.csv: give timing runs, compile runs or a frontier dir");
    if (!isCompileRun(dir)) continue;
    ++compile_runs;
    for (CompileRow& r : readCompileRun(dir).rows) compiled.push_back(std::move(r));
  }
  if (compile_runs > 0 && compile_runs < o.runs.size())
    throw UsageError("claims takes timing runs or compile runs, not both at once");
  if (compile_runs > 0) {
    const std::vector<CompileClaim> judged = judgeCompileClaims(compiled);
    if (o.format == "json")
      std::cout << jsonText(compileClaimsJson(judged)) << '\n';
    else
      std::cout << compileClaimsText(judged, o.format == "markdown");
    return 0;
  }
  std::vector<RunData> runs;
  for (const std::string& dir : o.runs) {
    runs.push_back(readRun(dir, Samples::skipped));  // the claims read results.csv's medians and intervals
    requireFinished(runs.back());
  }
  requireOneVersion(loadCatalog(o.folders), runs);
  std::vector<std::string> labels, dirs;
  for (const MatrixRenderer& r : renderersOf(runs)) labels.push_back(r.label), dirs.push_back(r.dir);
  const std::vector<Claim> judged = judgeClaims(runs);
  if (o.format == "json") {
    std::cout << jsonText(claimsJson(judged, labels, dirs)) << '\n';
  } else {
    std::cout << (o.format == "markdown" ? claimsMarkdown(judged, labels) : claimsText(judged, labels));
  }
  return 0;
}

}  // namespace

std::function<int()> addClaimsCommand(CLI::App& app) {
  CLI::App* cmd = app.add_subcommand(
      "claims",
      "The thesis's claims about the techniques' costs and errors, judged on each run: holds, does not "
      "hold, cannot tell");
  auto o = std::make_shared<ClaimsOptions>();
  cmd->add_option("runs", o->runs,
                  "Run directories, one per renderer (texbench run --suite claims --fidelity); or compile dirs; or "
                  "frontier dirs (texbench frontier): what the frontier found");
  cmd->add_option("--techniques", o->folders,
                  "A technique folder (repeatable; default TEXBENCH_TECHNIQUES): the runs must have measured its "
                  "version of its technique");
  cmd->add_option("--format", o->format, "text (default), markdown or json");
  return [cmd, o]() -> int {
    if (!cmd->parsed()) return -1;
    return claims(*o);
  };
}

}  // namespace texbench
