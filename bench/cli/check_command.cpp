#include "cli/check_command.hpp"

#include <filesystem>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "analysis/frontier_report.hpp"
#include "compile/compile_files.hpp"
#include "core/errors.hpp"
#include "report/run_reader.hpp"

namespace texbench {
namespace {

namespace fs = std::filesystem;

struct CheckOptions {
  std::vector<std::string> dirs;
  std::string kind;  // "" or run, compile, frontier
};

// What a directory holds, by the file that names its kind (the order compare, claims and
// scripts/plot ask in): compile.csv, then frontier.json or frontier.csv, else a run.
std::string kindOf(const std::string& dir) {
  std::error_code ec;
  if (isCompileRun(dir)) return "compile";
  if (fs::exists(fs::symlink_status(fs::path(dir) / kFrontierJson, ec)) ||
      fs::exists(fs::symlink_status(fs::path(dir) / kFrontierCsv, ec)))
    return "frontier";
  return "run";
}

// The directory read whole by its kind's reader; what it holds, in a few words.
std::string check(const std::string& dir, const std::string& kind) {
  std::error_code ec;
  if (kind != "run" && !fs::is_directory(dir, ec)) throw UsageError("no " + kind + " directory '" + dir + "'");
  if (kind == "compile") {
    const CompileRun run = readCompileRun(dir);
    return "a whole compile run (" + std::to_string(run.rows.size()) + " rows, targets " + compileTargetList(run.meta) + ")";
  }
  if (kind == "frontier") {
    const FrontierReport report = readFrontierDir(dir);
    return "a whole frontier (" + std::to_string(report.rows.size()) + " rows, " + std::to_string(report.sources.size()) +
           " sources)";
  }
  // samples.csv where the run has one (and then it must agree with results.csv), as compare
  // reads it; a run kept without it (reports/baselines/: the summaries alone) as claims and the
  // page read it.
  const bool samples = fs::exists(fs::symlink_status(fs::path(dir) / "samples.csv", ec));
  const RunData run = readRun(dir, samples ? Samples::required : Samples::skipped);
  requireSchema(run);
  requireFinished(run);
  const std::string status = metaText(run.meta, "status");
  return "a " + std::string(status == "complete" ? "whole" : "stopped (" + status + ")") + " run (" +
         std::to_string(run.results.size()) + " configs)";
}

int checkAll(const CheckOptions& o) {
  if (!o.kind.empty() && o.kind != "run" && o.kind != "compile" && o.kind != "frontier")
    throw UsageError("--kind '" + o.kind + "': use run, compile or frontier");
  for (const std::string& dir : o.dirs) {
    const std::string found = kindOf(dir);
    if (!o.kind.empty() && found != o.kind)
      throw UsageError(dir + " is a " + found + " dir, not a " + o.kind + " dir");
    const std::string what = check(dir, o.kind.empty() ? found : o.kind);  // printed whole, or not at all
    std::cout << dir << ": " << what << '\n';
  }
  return 0;
}

}  // namespace

std::function<int()> addCheckCommand(CLI::App& app) {
  CLI::App* cmd = app.add_subcommand(
      "check",
      "Read each directory as every command does (a run, a compile dir, a frontier dir) and say whether it is whole: "
      "exit 0, or 2 with the reader's one line");
  auto o = std::make_shared<CheckOptions>();
  cmd->add_option("dirs", o->dirs, "Directories texbench wrote")->required();
  cmd->add_option("--kind", o->kind, "Insist on a kind: run, compile or frontier (default: by the files it holds)");
  return [cmd, o]() -> int {
    if (!cmd->parsed()) return -1;
    return checkAll(*o);
  };
}

}  // namespace texbench
