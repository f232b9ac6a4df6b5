#include "cli/compare_command.hpp"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <iostream>
#include <memory>

#include "compile/compile_files.hpp"
#include "compile/compile_gate.hpp"
#include "compile/compile_gate_report.hpp"
#include "core/errors.hpp"
#include "core/input_file.hpp"
#include "gate/comparison.hpp"
#include "gate/compare_report.hpp"
#include "report/run_files.hpp"
#include "report/run_reader.hpp"
#include "textures/image_diff.hpp"
#include "textures/image_io.hpp"
#include "cli/option_checks.hpp"
#include "report/json_text.hpp"

namespace texbench {
namespace {

namespace fs = std::filesystem;

struct CompareOptions {
  std::string base, current;
  double threshold_pct = 5;
  double alpha = 0.05;
  double image_tolerance = 40;
  bool allow_mismatch = false;
  std::string normalize_to;
  std::string format = "text";
  std::uint64_t seed = 1;
  double drift_pct = kDriftCv * 100;
  bool threshold_given = false;  // compile runs default to 1%, timing runs to 5%
  std::string fail_on;           // "" (regressed only) or a comma list of timing verdicts
};

// A run directory, or its results.json (or any file in it).
std::string runDir(const std::string& arg) {
  std::error_code ec;
  if (fs::is_regular_file(arg, ec)) return fs::path(arg).parent_path().empty() ? "." : fs::path(arg).parent_path().string();
  return arg;
}

// PSNR of each config whose final frame both runs hashed: infinite where the hashes agree, measured
// from the saved images where they differ and both runs saved them.
std::map<std::string, double> imageDifferences(const RunData& base, const RunData& current) {
  std::map<std::string, double> out;
  const auto base_index = resultsByName(base);
  for (const ConfigResult& c : current.results) {
    const auto it = base_index.find(c.spec.name);
    if (it == base_index.end()) continue;
    const ConfigResult& b = *it->second;
    if (b.image_hash.empty() || c.image_hash.empty()) continue;
    if (b.image_hash == c.image_hash) {
      out[c.spec.name] = std::numeric_limits<double>::infinity();
      continue;
    }
    const std::string pb = base.dir + "/images/" + imageFileName(b.spec.name);
    const std::string pc = current.dir + "/images/" + imageFileName(c.spec.name);
    std::error_code ec;
    if (fs::exists(pb, ec) && fs::exists(pc, ec)) out[c.spec.name] = compareImages(readImage(pb), readImage(pc)).psnr;
  }
  return out;
}

// Two compile runs (compile.csv): the compile gate. Refused where the runs differ in what
// compiled them (Mesa, targets) unless --allow-mismatch, and where only one is a compile run.
int compareCompile(const CompareOptions& o, const std::string& base_dir, const std::string& current_dir) {
  const bool b = isCompileRun(base_dir), c = isCompileRun(current_dir);
  if (b != c) {
    const std::string& other = b ? current_dir : base_dir;
    std::error_code ec;
    const fs::file_status st = fs::status(other, ec);
    if (!fs::exists(st)) throw UsageError("no run directory " + quoteValue(other, 200) + " (" + (b ? "current" : "base") + ")");
    if (!fs::is_directory(st))
      throw UsageError(quoteValue(other, 200) + " is a " + std::string(fileKind(st.type())) + ", not a run directory");
    if (!fs::exists(fs::symlink_status(fs::path(other) / "results.csv", ec)))
      throw UsageError((b ? base_dir : current_dir) + " is a compile run (compile.csv) and " + other +
                       " holds neither compile.csv nor results.csv: give two compile runs' directories");
    throw UsageError((b ? base_dir : current_dir) + " is a compile run (compile.csv) and " + other +
                     " a timing run (results.csv): compare two compile runs or two timing runs");
  }
  // Either side of no rows judges nothing: refused alike (exit 2), whichever side it is.
  const CompileRun base = readCompileRun(base_dir), current = readCompileRun(current_dir);
  const nlohmann::json &bm = base.meta, &cm = current.meta;
  const std::string bmesa = bm.value("mesa_version", std::string()), cmesa = cm.value("mesa_version", std::string());
  const std::string bt = compileTargetList(bm), ct = compileTargetList(cm);
  if (!o.allow_mismatch && bmesa != cmesa)
    throw UsageError("the runs were compiled by different Mesa versions (" + bmesa + " and " + cmesa +
                     "): the change would be the compiler's; --allow-mismatch to compare anyway");
  if (!o.allow_mismatch && bt != ct)
    throw UsageError("the runs have different targets ('" + bt + "' and '" + ct + "'); compile both with the same "
                     "--targets, or --allow-mismatch");
  CompileGateOptions go;
  go.threshold = (o.threshold_given ? o.threshold_pct : 1.0) / 100;
  const CompileComparison cmp =
      compareCompileRuns(base.rows, current.rows, go);
  const CompileGateContext ctx{base_dir, current_dir, cmesa, ct, go.threshold};
  if (o.format == "json")
    std::cout << jsonText(compileGateJson(cmp, ctx)) << '\n';
  else
    std::cout << compileGateText(cmp, ctx, o.format == "markdown");
  if (cmp.failed()) std::cerr << "texbench: compare: compile gate: " << compileGateSummary(cmp) << '\n';
  return cmp.failed() ? static_cast<int>(ExitCode::failure) : 0;
}

int compare(const CompareOptions& o) {
  if (!(o.threshold_pct >= 0 && o.threshold_pct < 100))
    throw UsageError("--threshold is a percentage in [0, 100), e.g. 5");
  if (!(o.alpha > 0 && o.alpha < 1)) throw UsageError("--alpha is a probability in (0, 1), e.g. 0.05");
  if (!(o.image_tolerance > 0)) throw UsageError("--image-tolerance is a PSNR in dB above 0, e.g. 40");
  if (!(o.drift_pct >= 0 && o.drift_pct < 100))
    throw UsageError("--drift-allowance is a percentage in [0, 100), e.g. 6.8 (0: none)");
  if (o.format != "text" && o.format != "markdown" && o.format != "json")
    throw UsageError("--format '" + o.format + "': use text, markdown or json");
  const std::vector<Verdict> fail_on = o.fail_on.empty() ? std::vector<Verdict>{} : parseFailOn(o.fail_on);
  if (isCompileRun(runDir(o.base)) || isCompileRun(runDir(o.current))) {
    if (!o.fail_on.empty())
      throw UsageError("--fail-on names timing verdicts; the compile gate fails on its own rule (docs/compile.md)");
    return compareCompile(o, runDir(o.base), runDir(o.current));
  }
  const RunData base = readRun(runDir(o.base));
  const RunData current = readRun(runDir(o.current));
  requireFinished(base);  // a crashed build's run must not pass the gate as "missing"
  requireFinished(current);
  ComparisonOptions co;
  co.gate.threshold = o.threshold_pct / 100;
  // The two sides of one ab are judged where its pairs were spent, unless told otherwise.
  if (const std::optional<double> t = pairThreshold(base, current); t && !o.threshold_given) co.gate.threshold = *t;
  co.gate.alpha = o.alpha;
  co.gate.seed = o.seed;
  co.allow_mismatch = o.allow_mismatch;
  co.normalize_to = o.normalize_to;
  co.image_tolerance_db = o.image_tolerance;
  co.drift_cv = o.drift_pct / 100;
  co.fail_on = fail_on;
  const Comparison c = compareRuns(base, current, co, imageDifferences(base, current));
  if (o.format == "json")
    std::cout << jsonText(compareJson(c, co)) << '\n';
  else
    std::cout << compareText(c, co, o.format == "markdown");
  if (c.failed()) {
    std::cerr << "texbench: compare: " << compareSummary(c) << '\n';
    return static_cast<int>(ExitCode::failure);
  }
  // No config measured on both sides: nothing was judged, which a gate must not read as a pass.
  if (std::none_of(c.configs.begin(), c.configs.end(), [](const ConfigComparison& k) { return k.estimate.has_value(); })) {
    std::cerr << "texbench: compare: nothing was judged: no config was measured (ok) in both runs (of "
              << c.configs.size() << " in the current run); exit 3\n";
    return static_cast<int>(ExitCode::nothing_judged);
  }
  return 0;
}

}  // namespace

std::function<int()> addCompareCommand(CLI::App& app) {
  CLI::App* cmd = app.add_subcommand("compare", "Gate a run against a baseline: exit 1 if a config regressed");
  auto o = std::make_shared<CompareOptions>();
  cmd->add_option("base", o->base, "The baseline: a run directory or its results.json")->required();
  cmd->add_option("current", o->current, "The run to judge: a run directory or its results.json")->required();
  cmd->add_option("--threshold", o->threshold_pct,
                  "Percent change below which nothing changed (default 5; the two sides of one texbench ab that "
                  "spent its pairs on a threshold: that one, 1 by default; compile runs: a cycle estimate rising "
                  "by more than this hurts, default 1)");
  cmd->add_option("--alpha", o->alpha, "False discovery rate over the configs compared, Benjamini-Hochberg (0.05; with nothing changed, the chance anything is flagged)");
  cmd->add_option("--image-tolerance", o->image_tolerance,
                  "PSNR in dB below which a saved frame counts as changed (default 40)");
  cmd->add_flag("--allow-mismatch", o->allow_mismatch,
                "Compare runs of different renderer, driver, backend or size (said in the report)");
  cmd->add_option("--normalize-to", o->normalize_to,
                  "Divide every ratio by this config's ratio (a reference measured in both runs)");
  cmd->add_option("--format", o->format, "text (default), markdown or json");
  seedOption(cmd->add_option("--seed", o->seed, "Seed of the bootstrap (default 1)"));
  cmd->add_option("--drift-allowance", o->drift_pct,
                  "Percent a config's median moves between runs, added where the runs cannot show it: "
                  "single launches, fewer than 8 configs, no --normalize-to (default 6.8; 0: none)");
  cmd->add_option("--fail-on", o->fail_on,
                  "Timing verdicts that fail besides regressed: slower, inconclusive, or both as a comma list");
  return [cmd, o]() -> int {
    if (!cmd->parsed()) return -1;
    o->threshold_given = cmd->count("--threshold") > 0;
    return compare(*o);
  };
}

}  // namespace texbench
