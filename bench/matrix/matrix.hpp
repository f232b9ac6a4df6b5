#pragma once
// Runs of one suite on different stacks, side by side (`texbench matrix`). Absolute frame times
// differ by orders of magnitude between renderers, so each config is also put relative to a
// reference config of its own run; the questions asked of the data are then whether the
// renderers rank the techniques alike (Kendall's tau) and which statements about the techniques
// (findings.hpp) hold on every renderer. Pure: run data in, a Matrix out.
#include <cstdint>
#include <string>
#include <vector>

#include "report/run_reader.hpp"

namespace texbench {

struct MatrixOptions {
  std::string reference;  // a config name; empty: texture's config, else phong's, else the first
  double level = 0.95;
  int resamples = 2000;
  std::uint64_t seed = 1;
};

// A value with its interval at MatrixOptions::level; `present` false where it does not apply.
struct Estimate {
  bool present = false;
  double value = 0, low = 0, high = 0;
};

struct MatrixRenderer {
  std::string label;  // "softpipe (osmesa)", unique within the matrix
  std::string dir, renderer, backend, driver, timing_source, size, suite;
};

// One config on one renderer.
struct MatrixCell {
  std::string status;  // the run's status: ok, failed, skipped
  double median_ms = 0, ci_low_ms = 0, ci_high_ms = 0;
  double rel_cost = 0, rel_ci_low = 0, rel_ci_high = 0;  // the run's own (0 in runs without one)
  // Over the reference config, same run: its rel_cost over the reference's where the run has
  // them (measured in the same rounds: the machine's moments cancel), else median over median.
  Estimate relative;
  Estimate ratio;      // loop-form ratio to the first member of its paired group (the run's own)
  int rank = 0;        // 1 = cheapest among this renderer's ranked configs; 0 = not ranked
  bool ok() const { return status == "ok" && median_ms > 0; }
};

struct MatrixRow {
  std::string name, technique, form, mesh, texture;
  double view = 0;
  int tessellation = 0;
  std::string group_first;  // the name of its paired group's first member; "" when alone
  bool ranked = false;      // a technique's representative: alone, or first of its group
  std::vector<MatrixCell> cells;  // one per renderer, in MatrixRenderer order
};

// How alike two renderers rank the configs both measured: Kendall's tau-b of their medians over
// the ranked rows, with a bootstrap interval (configs resampled, and each median drawn within
// its own interval, so both which configs were chosen and how well each was measured count).
struct Agreement {
  std::size_t a = 0, b = 0;  // renderer indices
  int configs = 0;
  Estimate tau;
};

// A statement about the techniques tested on every renderer.
struct Finding {
  std::string kind;       // "form" (a loop form against its group's first), "order" (cost order of two
                          // configs), "within" (a cost within a factor of another's)
  std::string source;     // "thesis" (a claim of the thesis, its direction fixed) or "data" (the
                          // direction the first renderer measured, asked of the others)
  std::string statement;  // "uniform is slower than unrolled for relief:view=45"
  std::string a, b;       // the configs compared: a over b
  double bound = 1;       // the statement is a/b > bound (above) or a/b < bound (!above)
  bool above = true;
  std::vector<Estimate> per_renderer;  // a/b on each renderer; absent where one of them is not ok
  std::vector<std::string> holds, opposite, unclear, untested;  // renderer labels
  std::string verdict;    // "all", "some", "none"
};

struct Matrix {
  std::vector<MatrixRenderer> renderers;
  std::string reference;
  std::vector<MatrixRow> rows;  // configs every run has, in the first run's order
  std::vector<Agreement> agreement;
  std::vector<Finding> findings;
  std::vector<std::string> notes;  // configs left out, differing sizes or suites
  double level = 0.95;
};

// Throws UsageError: fewer than two runs, one directory given twice, no config in common, a
// --reference that is not a config every run measured ok.
Matrix buildMatrix(const std::vector<RunData>& runs, const MatrixOptions& options);

// The log-scale standard error of a median from its reported interval (the runs' own bootstrap,
// clustered by repetition where there were several): (log high - log low) / (2 z); NaN for an
// interval that is missing or impossible (low <= 0, high < low).
double logStandardError(double low, double high, double level);

// Each run's stack as a label ("llvmpipe (egl)"), with its directory's name beside it where two
// runs share a stack: the columns of a matrix and of `texbench claims`.
std::vector<MatrixRenderer> renderersOf(const std::vector<RunData>& runs);

// a over b from two independently measured medians with their intervals: the log ratio's
// standard errors add in quadrature. Absent when a median is not positive or an interval unusable.
Estimate ratioOfMedians(double a, double a_low, double a_high, double b, double b_low, double b_high, double level);

}  // namespace texbench
