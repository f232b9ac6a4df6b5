#include "cli/matrix_command.hpp"
#include "cli/technique_options.hpp"

#include <filesystem>
#include <iostream>
#include <memory>

#include "core/atomic_file.hpp"
#include "core/errors.hpp"
#include "core/stop_signal.hpp"
#include "matrix/matrix.hpp"
#include "matrix/matrix_report.hpp"
#include "report/run_reader.hpp"
#include "cli/option_checks.hpp"
#include "report/json_text.hpp"

namespace texbench {
namespace {

namespace fs = std::filesystem;

struct MatrixCommandOptions {
  std::vector<std::string> runs;
  std::vector<std::string> folders;  // --techniques: the versions the runs must have measured
  std::string out;
  std::string reference;
  std::string format = "text";
  std::uint64_t seed = 1;
};

// Labels and paths come from the runs' own files: bytes that are not UTF-8 are replaced, not
// an exception half-way through the output.
std::string matrixJsonText(const Matrix& m) {
  return jsonText(matrixJson(m)) + "\n";
}

std::string render(const Matrix& m, const std::string& format) {
  if (format == "json") return matrixJsonText(m);
  if (format == "csv") return matrixCsv(m);
  if (format == "markdown") return matrixMarkdown(m);
  return matrixText(m);
}

int matrix(const MatrixCommandOptions& o) {
  // Caught, so that a signal never ends it between two of its three files: one before them
  // writes none, one while they are written waits for the last (its deadline bounds the wait).
  const StopOnSignal stop;
  if (o.format != "text" && o.format != "markdown" && o.format != "json" && o.format != "csv")
    throw UsageError("--format '" + o.format + "': use text, markdown, json or csv");
  if (o.runs.size() < 2)
    throw UsageError("matrix needs two or more run directories (runs of one suite on different stacks)");
  std::vector<RunData> runs;
  for (const std::string& dir : o.runs) {
    runs.push_back(readRun(dir, Samples::skipped));
    requireFinished(runs.back());
  }
  requireOneVersion(loadCatalog(o.folders), runs);
  MatrixOptions options;
  options.reference = o.reference;
  options.seed = o.seed;
  const Matrix m = buildMatrix(runs, options);
  // Every text is made before anything is written, so a failure leaves no partial directory.
  const std::string printed = render(m, o.format);
  if (stop.stopped()) {
    std::cerr << "texbench: matrix stopped by a signal; nothing written\n";
    return kStoppedExitCode;
  }
  if (!o.out.empty()) {
    const std::string json = matrixJsonText(m), csv = matrixCsv(m), markdown = matrixMarkdown(m);
    std::error_code ec;
    fs::create_directories(o.out, ec);
    if (ec) throw UsageError("cannot create --out directory '" + o.out + "': " + ec.message());
    writeFileAtomically(o.out + "/matrix.json", json);
    writeFileAtomically(o.out + "/matrix.csv", csv);
    writeFileAtomically(o.out + "/matrix.md", markdown);
  }
  std::cout << printed;
  return stop.stopped() ? kStoppedExitCode : 0;  // one that came while they were written: all three are whole
}

}  // namespace

std::function<int()> addMatrixCommand(CLI::App& app) {
  CLI::App* cmd = app.add_subcommand("matrix",
                                     "Runs of one suite on different stacks side by side: costs relative to a "
                                     "reference config, loop-form ratios, rank agreement, findings that hold where");
  auto o = std::make_shared<MatrixCommandOptions>();
  // Not required() for CLI11: the command says what it needs in its own words.
  cmd->add_option("runs", o->runs, "Run directories (two or more), one per stack");
  cmd->add_option("--out", o->out, "Also write matrix.json, matrix.csv and matrix.md into this directory");
  cmd->add_option("--reference", o->reference,
                  "Config every cost is relative to (default: the texture config, else phong's, else the first)");
  cmd->add_option("--techniques", o->folders,
                  "A technique folder (repeatable; default TEXBENCH_TECHNIQUES): the runs must have measured its "
                  "version of its technique");
  cmd->add_option("--format", o->format, "What to print: text (default), markdown, json or csv");
  seedOption(cmd->add_option("--seed", o->seed, "Seed of the rank-agreement bootstrap (default 1)"));
  return [cmd, o]() -> int {
    if (!cmd->parsed()) return -1;
    return matrix(*o);
  };
}

}  // namespace texbench
