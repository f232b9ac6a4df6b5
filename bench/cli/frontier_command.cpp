#include "cli/frontier_command.hpp"

#include <algorithm>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <set>

#include "analysis/frontier.hpp"
#include "analysis/frontier_report.hpp"
#include "analysis/frontier_sources.hpp"
#include "cli/plot_step.hpp"
#include "compile/compile_files.hpp"
#include "compile/pixel_estimate.hpp"
#include "compile/step_costs.hpp"
#include "core/atomic_file.hpp"
#include "core/errors.hpp"
#include "core/parse.hpp"
#include "core/pattern.hpp"
#include "matrix/matrix.hpp"
#include "report/csv.hpp"
#include "report/json_text.hpp"
#include "report/run_reader.hpp"

namespace texbench {
namespace {

namespace fs = std::filesystem;

struct FrontierOptions {
  std::string run, compile, out, views, over_views = "worst", format = "text", filter, run_cost = "ms";
  std::optional<double> min_psnr;
  bool plots = false;
  std::vector<std::string> argv;
};

// The views asked for ("0,45"), each as the run writes it ("%g").
std::set<std::string> parseViews(const std::string& list) {
  std::set<std::string> out;
  for (const std::string& item : splitList(list)) {
    const double v = parseNumber("--views", item);
    if (!(v >= 0 && v <= 90)) throw UsageError("--views: " + quoteValue(item) + " is not a view in 0..90 degrees");
    // As compile's --targets: a view named twice is a slip, never a weight.
    if (!out.insert(formatNumber(v, "%g")).second)
      throw UsageError("--views names view " + formatNumber(v, "%g") + " twice; give each view once");
  }
  if (out.empty()) throw UsageError("--views '" + list + "' names no view; give a comma list such as 0,45,75");
  return out;
}

// Where the frontier goes: a new or empty directory, or one a frontier was written to before
// (its files are replaced), never another command's directory.
void requireFrontierDir(const std::string& dir) {
  std::error_code ec;
  if (fs::is_directory(dir, ec) && fs::exists(fs::path(dir) / kFrontierJson, ec)) return;
  requireNewOrEmptyDir("--out", dir);
}

// The sources' points: the run's renderer, then each compile target. Refuses (exit 2) a run
// without fidelity, a compile dir of another suite or without estimates, sources sharing nothing.
RunCost parseRunCost(const std::string& text) {
  if (text == "ms") return RunCost::median_ms;
  if (text == "rel") return RunCost::rel_cost;
  throw UsageError("--run-cost '" + text + "': use ms (median frame time) or rel (rel_cost)");
}

// estimate.csv prices the steps a run took (compile --steps-from RUN): an estimate of a config
// the run lacks is another run's, and none at all where the compile dir holds an unrolled ladder
// of a technique the run marches is a file that lost its rows (a suite without an unrolled
// ladder has none to give: its marches are left out, each said).
void requireEstimatesOfRun(const RunData& run, const CompileRun& compile, const std::vector<PixelEstimate>& estimates) {
  const std::string path = compile.dir + "/" + std::string(kEstimateCsv);
  const auto by_name = resultsByName(run);
  for (const PixelEstimate& e : estimates)
    if (!by_name.count(e.name))
      throw UsageError(path + " prices config '" + e.name + "', which " + run.dir +
                       " does not have: compile with --steps-from " + run.dir + " (these estimates are another run's)");
  if (!estimates.empty()) return;
  std::set<std::string> marched;
  for (const ConfigResult& r : run.results)
    if (r.linear_steps > 0 && r.has_fidelity && r.has_steps) marched.insert(r.spec.technique);
  // The step fits the compile made of its rows (as compile_command.cpp's estimate.csv came from).
  for (const StepCostRow& c : stepCosts(compile.rows).rows)
    if (c.form == "unrolled" && c.stage == "fragment" && marched.count(c.technique))
      throw UsageError(path + " holds no estimate, though " + compile.dir + " fitted " + c.technique +
                       "'s unrolled ladder and " + run.dir + " marches it: compile again with --steps-from " + run.dir);
}

FrontierInputs gather(const RunData& run, const std::string& compile_dir, RunCost cost, nlohmann::ordered_json& meta) {
  if (std::none_of(run.results.begin(), run.results.end(), [](const ConfigResult& r) { return r.has_fidelity; }))
    throw UsageError(run.dir + " has no PSNR: measure it with texbench run --fidelity (texbench run --suite frontier "
                     "--fidelity --count-steps)");
  // The label from the run's meta alone: a copy of the whole run for it was a second run in memory.
  RunData head;
  head.dir = run.dir;
  head.meta = run.meta;
  const std::string label = renderersOf({head}).front().label;
  if (cost == RunCost::rel_cost &&
      std::none_of(run.results.begin(), run.results.end(), [](const ConfigResult& r) { return r.rel_cost > 0; }))
    throw UsageError(run.dir + " has no rel_cost (written before relative costs): measure it again, or use --run-cost ms");
  FrontierInputs in = runSource(run, label, cost);
  meta["run"] = {{"dir", run.dir}, {"renderer", label}, {"suite", metaText(run.meta, "suite")},
                 {"cost", cost == RunCost::rel_cost ? "rel_cost" : "median_ms"}};
  if (compile_dir.empty()) return in;
  if (!isCompileRun(compile_dir))
    throw UsageError(compile_dir + " is not a compile dir (it has no compile.csv): give one texbench compile wrote");
  const CompileRun compile = readCompileRun(compile_dir);
  const std::string run_suite = metaText(run.meta, "suite"), compile_suite = metaText(compile.meta, "suite");
  if (!run_suite.empty() && !compile_suite.empty() && run_suite != compile_suite)
    throw UsageError(compile_dir + " compiled suite '" + compile_suite + "', " + run.dir + " measured '" + run_suite +
                     "': compile the run's suite (texbench compile --suite " + run_suite + " --steps-from " + run.dir + ")");
  const std::string estimates = compile_dir + "/" + kEstimateCsv;
  std::error_code ec;
  if (!fs::exists(fs::symlink_status(estimates, ec)))
    throw UsageError(compile_dir + " has no " + std::string(kEstimateCsv) + ": compile with --steps-from " + run.dir +
                     " (a run measured with --count-steps)");
  std::vector<std::string> targets;
  for (const std::string& t : splitList(compileTargetList(compile.meta), ' '))
    if (!t.empty()) targets.push_back(t);
  const std::vector<PixelEstimate> priced_steps = readEstimateCsv(estimates);
  requireEstimatesOfRun(run, compile, priced_steps);
  FrontierInputs priced = compileSources(run, targets, compile.rows, priced_steps);
  if (priced.points.empty()) {
    const std::string why = priced.left_out.empty() ? "no target" : priced.left_out.front().reason;
    throw UsageError(run.dir + " and " + compile_dir + " share no config a target could price (" + why +
                     "): give a compile dir of the run's suite, compiled with --steps-from the run");
  }
  meta["compile"] = {{"dir", compile_dir}, {"suite", compile_suite}, {"mesa_version", metaText(compile.meta, "mesa_version")},
                     {"targets", targets}};
  in.points.insert(in.points.end(), priced.points.begin(), priced.points.end());
  in.left_out.insert(in.left_out.end(), priced.left_out.begin(), priced.left_out.end());
  return in;
}

// DIR/frontier.csv and DIR/frontier.json, both written before either replaces its old file
// (core/atomic_file.hpp's FileSet); returns the JSON written, for --format json to print.
std::string writeFrontierDir(const std::string& out, const FrontierReport& report, const nlohmann::ordered_json& meta,
                             std::optional<double> min_psnr) {
  fs::create_directories(out);
  // A killed writer's temporaries, and the page of the frontier being replaced, go first.
  removeStaleTemporaries(out, {kFrontierCsv, kFrontierJson});
  const std::string csv = frontierCsv(report);
  const std::string json = frontierJsonText(report, meta, min_psnr, frontierCsvHash(csv));
  FileSet files;
  files.stage(out + "/" + kFrontierCsv, csv);
  files.stage(out + "/" + kFrontierJson, json);
  std::error_code ec;
  fs::remove_all(fs::path(out) / "plots", ec);
  files.commit();
  return json;
}

int frontier(const FrontierOptions& o) {
  if (o.format != "text" && o.format != "json") throw UsageError("--format '" + o.format + "': use text or json");
  if (o.over_views != "worst" && o.over_views != "mean")
    throw UsageError("--over-views '" + o.over_views + "': use worst (default) or mean");
  if (o.min_psnr && !(*o.min_psnr > 0 && *o.min_psnr <= 200))
    throw UsageError("--min-psnr " + formatNumber(*o.min_psnr, "%g") + " is not a PSNR in (0, 200] dB (the range a run's PSNR is read in)");
  const std::optional<Pattern> filter =
      o.filter.empty() ? std::nullopt : std::optional<Pattern>(Pattern("--filter", o.filter));  // refused before reading
  const RunCost cost = parseRunCost(o.run_cost);
  const std::set<std::string> want = o.views.empty() ? std::set<std::string>() : parseViews(o.views);
  const std::string out = o.out.empty() ? o.run + "/frontier" : o.out;
  // The order of the two operands is the usual slip: name a compile dir or a frontier dir for
  // what it is, with the call that takes it.
  if (isCompileRun(o.run))
    throw UsageError(o.run + " is a compile dir, not a run: give the run first (texbench frontier RUN " + o.run + ")");
  if (std::error_code ec; fs::exists(fs::path(o.run) / kFrontierJson, ec))
    throw UsageError(o.run + " is a frontier dir, not a run: give the run it was made of (texbench frontier RUN [COMPILE_DIR])");
  RunData run = readRun(o.run, Samples::skipped);
  requireFinished(run);
  requireFrontierDir(out);
  nlohmann::ordered_json meta = {{"texbench_version", TEXBENCH_VERSION}, {"command", o.argv}};
  FrontierInputs in = gather(run, o.compile, cost, meta);
  std::vector<ConfigResult>().swap(run.results);  // the points hold what the frontier needs
  if (!want.empty()) {
    std::set<std::string> have;
    for (const FrontierPoint& p : in.points) have.insert(p.view);
    for (const std::string& v : want)
      if (!have.count(v)) {
        std::string known;
        for (const std::string& h : have) known += (known.empty() ? "" : ", ") + h;
        throw UsageError("--views: the run has no config with a PSNR at view " + v + " (it has " + known + ")");
      }
    std::erase_if(in.points, [&](const FrontierPoint& p) { return !want.count(p.view); });
  }
  if (filter) {
    // The configs a user can ship (say, no dense mesh: '^(steep|pom|relief|cone)'): the others
    // are not compared, and said.
    for (const FrontierPoint& p : in.points)
      if (!filter->search(p.name)) in.left_out.push_back({p.source, p.name, "not matched by --filter"});
    std::erase_if(in.points, [&](const FrontierPoint& p) { return !filter->search(p.name); });
    if (in.points.empty()) throw UsageError("--filter '" + o.filter + "' keeps no config with a PSNR");
  }
  if (in.points.empty())
    throw UsageError(o.run + " has no config with both a PSNR and a cost: nothing to put on a frontier");
  const OverViews over = o.over_views == "worst" ? OverViews::worst : OverViews::mean;
  const FrontierReport report = buildFrontier(std::move(in.points), std::move(in.left_out), over);
  meta["over_views"] = o.over_views;
  const std::string doc = writeFrontierDir(out, report, meta, o.min_psnr);
  if (o.format == "json")
    std::cout << doc;
  else
    std::cout << frontierText(report, o.min_psnr) << "\nwritten: " << out << "/" << kFrontierCsv << ", " << kFrontierJson
              << '\n';
  if (o.plots) {
    const PlotOutcome plots = drawPlots(out);
    std::cerr << "texbench: " << plots.message << '\n';
    if (plots.failed) return static_cast<int>(ExitCode::failure);
  }
  return 0;
}

}  // namespace

std::string writeRunFrontier(const std::string& run_dir) {
  try {
    RunData run = readRun(run_dir, Samples::skipped);
    nlohmann::ordered_json meta = {{"texbench_version", TEXBENCH_VERSION}, {"command", "texbench run --fidelity"}};
    FrontierInputs in = gather(run, "", RunCost::median_ms, meta);
    if (in.points.empty()) return "no frontier written: no config has both a PSNR and a frame time";
    meta["over_views"] = "worst";
    const FrontierReport report = buildFrontier(std::move(in.points), std::move(in.left_out), OverViews::worst);
    const std::string out = run_dir + "/frontier";
    writeFrontierDir(out, report, meta, std::nullopt);
    std::size_t on = 0;
    for (const FrontierRow& r : report.rows) on += r.on_frontier;
    return "frontier: " + out + "/ (" + std::to_string(on) + " of " + std::to_string(report.rows.size()) +
           " rows on it; texbench frontier " + run_dir + " COMPILE_DIR adds each GPU compiler's)";
  } catch (const std::exception& e) {
    return std::string("no frontier written: ") + e.what();
  }
}

std::function<int()> addFrontierCommand(CLI::App& app, std::vector<std::string> argv) {
  CLI::App* cmd = app.add_subcommand(
      "frontier",
      "The configs no other beats on both cost and PSNR, per cost source: the run's renderer (ms per frame) "
      "and each compile target (estimated cost per pixel), per view and over the views");
  auto o = std::make_shared<FrontierOptions>();
  o->argv = std::move(argv);
  cmd->add_option("run", o->run, "A run measured with --fidelity (and --count-steps for a compile dir)")->required();
  cmd->add_option("compile", o->compile,
                  "A compile dir of the same suite, compiled with --steps-from RUN: each target a cost source");
  cmd->add_option("--out", o->out, "Where frontier.csv and frontier.json go (default RUN/frontier)");
  cmd->add_option("--min-psnr", o->min_psnr, "Also print the cheapest config reaching this PSNR (dB) per source");
  cmd->add_option("--views", o->views, "Only these views, a comma list (default: every view the run has)");
  cmd->add_option("--filter", o->filter,
                  "Only the configs whose name matches this RE2 pattern anywhere (what you can ship: "
                  "'^(steep|pom|relief|cone):' without a dense mesh)");
  cmd->add_option("--over-views", o->over_views,
                  "A config's PSNR over the views: worst (default: it must hold at grazing views too) or mean");
  cmd->add_option("--format", o->format, "text (default) or json (frontier.json's content) on stdout");
  cmd->add_option("--run-cost", o->run_cost,
                  "What prices the run's renderer: ms (median frame time, default) or rel (rel_cost: measured in "
                  "the same rounds, the machine's moments divided out)");
  cmd->add_flag("--plots", o->plots, "Draw DIR/plots/ with scripts/plot (needs matplotlib)");
  return [cmd, o]() -> int {
    if (!cmd->parsed()) return -1;
    return frontier(*o);
  };
}

}  // namespace texbench
