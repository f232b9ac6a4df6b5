// texbench matrix on hand-made runs: the relative costs' intervals, the reference chosen, the
// rank agreement and each finding's verdict, against values worked out in the comments.
#include <gtest/gtest.h>

#include <cmath>

#include "core/errors.hpp"
#include "matrix/findings.hpp"
#include "matrix/matrix.hpp"
#include "matrix/matrix_report.hpp"

namespace texbench {
namespace {

constexpr double kZ = 1.959963984540054;  // the normal's 97.5% quantile

// A config measured with median `ms` and a 95% interval of exactly +-se on the log scale.
ConfigResult config(const std::string& name, const std::string& technique, double ms, double se = 0.01,
                    int group = -1, const std::string& form = "") {
  ConfigResult r;
  r.spec.name = name;
  r.spec.technique = technique;
  r.spec.group = group;
  r.form = form;
  r.median_ms = ms;
  r.ci_low_ms = ms * std::exp(-kZ * se);
  r.ci_high_ms = ms * std::exp(kZ * se);
  return r;
}

ConfigResult member(const std::string& name, const std::string& technique, double ms, int group,
                    const std::string& form, double ratio, double low, double high) {
  ConfigResult r = config(name, technique, ms, 0.01, group, form);
  r.ratio = ratio;
  r.ratio_ci_low = low;
  r.ratio_ci_high = high;
  return r;
}

RunData run(const std::string& renderer, std::vector<ConfigResult> results, const std::string& dir = "") {
  RunData d;
  d.dir = dir.empty() ? "/runs/" + renderer : dir;
  d.meta = {{"renderer", renderer}, {"backend", "egl"}, {"timing_source", "cpu-wall"}, {"size", "64x64"},
            {"suite", "quick"}};
  d.results = std::move(results);
  return d;
}

const MatrixRow& row(const Matrix& m, const std::string& name) {
  for (const MatrixRow& r : m.rows)
    if (r.name == name) return r;
  throw std::runtime_error("no row " + name);
}

const Finding& finding(const Matrix& m, const std::string& statement) {
  for (const Finding& f : m.findings)
    if (f.statement == statement) return f;
  throw std::runtime_error("no finding '" + statement + "'");
}

// Two renderers: fast (costs 1, 2, 4, 8 for texture, normal, relief, relief uniform) and slow
// (10x, but normal at 3x texture and relief's uniform form 0.9 of unrolled).
std::vector<RunData> twoRenderers() {
  return {run("fast", {config("texture", "texture", 1), config("normal", "normal", 1.2),
                       config("relief:form=unrolled", "relief", 4, 0.01, 0, "unrolled"),
                       member("relief:form=uniform", "relief", 5, 0, "uniform", 1.25, 1.2, 1.3)}),
          run("slow", {config("texture", "texture", 10), config("normal", "normal", 30),
                       config("relief:form=unrolled", "relief", 40, 0.01, 0, "unrolled"),
                       member("relief:form=uniform", "relief", 36, 0, "uniform", 0.9, 0.85, 0.95)})};
}

}  // namespace

TEST(MatrixStatistics, RatioOfMediansAddsLogErrorsInQuadrature) {
  // se 0.03 and 0.04 on the log scale: 0.05 for the ratio, so 2 * exp(+-1.96 * 0.05).
  const double a = 4, b = 2;
  const Estimate e = ratioOfMedians(a, a * std::exp(-kZ * 0.03), a * std::exp(kZ * 0.03), b, b * std::exp(-kZ * 0.04),
                                    b * std::exp(kZ * 0.04), 0.95);
  ASSERT_TRUE(e.present);
  EXPECT_DOUBLE_EQ(e.value, 2.0);
  EXPECT_NEAR(e.low, 2 * std::exp(-kZ * 0.05), 1e-12);
  EXPECT_NEAR(e.high, 2 * std::exp(kZ * 0.05), 1e-12);
  EXPECT_NEAR(logStandardError(std::exp(-kZ * 0.2), std::exp(kZ * 0.2), 0.95), 0.2, 1e-12);
  EXPECT_FALSE(ratioOfMedians(0, 0, 0, 1, 1, 1, 0.95).present);  // a config that took no time
}

TEST(Matrix, RelativeCostsAreOverTheTextureConfigOfTheSameRun) {
  const Matrix m = buildMatrix(twoRenderers(), {});
  EXPECT_EQ(m.reference, "texture");
  ASSERT_EQ(m.renderers.size(), 2u);
  EXPECT_EQ(m.renderers[0].label, "fast (egl)");
  const MatrixRow& normal = row(m, "normal");
  EXPECT_DOUBLE_EQ(normal.cells[0].relative.value, 1.2);
  EXPECT_DOUBLE_EQ(normal.cells[1].relative.value, 3.0);
  // se 0.01 each: the relative's interval is 3 * exp(+-1.96 * 0.01 * sqrt 2).
  EXPECT_NEAR(normal.cells[1].relative.high, 3 * std::exp(kZ * 0.01 * std::sqrt(2.0)), 1e-9);
  EXPECT_DOUBLE_EQ(row(m, "texture").cells[1].relative.value, 1.0);
  // The loop form's ratio is the run's own, and only the non-first member has one.
  EXPECT_DOUBLE_EQ(row(m, "relief:form=uniform").cells[1].ratio.value, 0.9);
  EXPECT_FALSE(row(m, "relief:form=unrolled").cells[0].ratio.present);
  EXPECT_EQ(row(m, "relief:form=uniform").group_first, "relief:form=unrolled");
  EXPECT_FALSE(row(m, "relief:form=uniform").ranked);
  // Ranks among the representatives: texture 1, normal 2, relief 3 on both.
  EXPECT_EQ(row(m, "relief:form=unrolled").cells[1].rank, 3);
  EXPECT_EQ(row(m, "relief:form=uniform").cells[1].rank, 0);
}

TEST(Matrix, FindingsSayWhereTheyHold) {
  const Matrix m = buildMatrix(twoRenderers(), {});
  // The thesis's claim, fixed in direction: held on fast (1.2..1.3), contradicted on slow.
  const Finding& uniform = finding(m, "uniform is slower than unrolled for relief");
  EXPECT_EQ(uniform.source, "thesis");
  EXPECT_EQ(uniform.verdict, "some");
  EXPECT_EQ(uniform.holds, std::vector<std::string>{"fast (egl)"});
  EXPECT_EQ(uniform.opposite, std::vector<std::string>{"slow (egl)"});
  // Normal within 25% of texture: 1.2 (interval up to about 1.23) holds; 3.0 is opposite.
  const Finding& within = finding(m, "normal costs within 25% of texture");
  EXPECT_EQ(within.kind, "within");
  EXPECT_EQ(within.holds, std::vector<std::string>{"fast (egl)"});
  EXPECT_EQ(within.opposite, std::vector<std::string>{"slow (egl)"});
  // Relief above normal: 3.33 and 1.33, both intervals above 1.
  const Finding& relief = finding(m, "relief:form=unrolled costs more than normal");
  EXPECT_EQ(relief.verdict, "all");
  // The order neighbours of the first renderer: relief > normal was a thesis claim already, so
  // only normal > texture is added (the within-25% bound is not an order); it holds on both.
  EXPECT_EQ(finding(m, "normal costs more than texture").verdict, "all");
  EXPECT_EQ(finding(m, "normal costs more than texture").source, "data");
}

TEST(Matrix, UnclearAndUntestedAreToldApart) {
  std::vector<RunData> runs = twoRenderers();
  runs[1].results[3].ratio_ci_low = 0.8;  // slow's uniform ratio now straddles 1
  runs[1].results[3].ratio_ci_high = 1.1;
  runs[0].results[1].status = Status::skipped;  // fast did not measure normal
  const Matrix m = buildMatrix(runs, {});
  const Finding& uniform = finding(m, "uniform is slower than unrolled for relief");
  EXPECT_EQ(uniform.unclear, std::vector<std::string>{"slow (egl)"});
  EXPECT_EQ(uniform.verdict, "some");
  const Finding& relief = finding(m, "relief:form=unrolled costs more than normal");
  EXPECT_EQ(relief.untested, std::vector<std::string>{"fast (egl)"});
  EXPECT_EQ(relief.holds, std::vector<std::string>{"slow (egl)"});
  EXPECT_EQ(relief.verdict, "some") << "held on the only renderer that tested it: not 'all'";
}

TEST(Matrix, RankAgreementIsKendallsTauWithAnInterval) {
  // Four representatives in the same order on both: tau 1, and every resample agrees.
  std::vector<ConfigResult> a, b;
  const char* names[] = {"texture", "bump", "normal", "parallax"};
  for (int i = 0; i < 4; ++i) {
    a.push_back(config(names[i], names[i], 1.0 + i));
    b.push_back(config(names[i], names[i], 10.0 * (1 + i * i)));
  }
  Matrix m = buildMatrix({run("x", a), run("y", b)}, {});
  ASSERT_EQ(m.agreement.size(), 1u);
  EXPECT_EQ(m.agreement[0].configs, 4);
  EXPECT_DOUBLE_EQ(m.agreement[0].tau.value, 1.0);
  EXPECT_DOUBLE_EQ(m.agreement[0].tau.high, 1.0);
  EXPECT_GT(m.agreement[0].tau.low, 0.0);
  // Reverse y's order: tau -1.
  for (int i = 0; i < 4; ++i) b[static_cast<std::size_t>(i)] = config(names[i], names[i], 10.0 * (4 - i));
  m = buildMatrix({run("x", a), run("y", b)}, {});
  EXPECT_DOUBLE_EQ(m.agreement[0].tau.value, -1.0);
  EXPECT_LT(m.agreement[0].tau.high, 0.0);
}

TEST(Matrix, ReferenceFallsBackAndIsChecked) {
  std::vector<RunData> runs = {run("x", {config("phong", "phong", 1), config("bump", "bump", 2)}),
                               run("y", {config("phong", "phong", 3), config("bump", "bump", 4)})};
  EXPECT_EQ(buildMatrix(runs, {}).reference, "phong");
  MatrixOptions o;
  o.reference = "bump";
  EXPECT_DOUBLE_EQ(row(buildMatrix(runs, o), "phong").cells[1].relative.value, 0.75);
  o.reference = "relief";
  EXPECT_THROW(buildMatrix(runs, o), UsageError);
  runs[1].results[0].status = Status::failed;
  EXPECT_EQ(buildMatrix(runs, {}).reference, "bump") << "phong did not run everywhere";
}

TEST(Matrix, OnlyConfigsInCommonAndTheRestNamed) {
  std::vector<RunData> runs = {run("x", {config("texture", "texture", 1), config("bump", "bump", 2)}),
                               run("y", {config("texture", "texture", 3), config("relief", "relief", 4)})};
  runs[1].meta["size"] = "128x128";
  const Matrix m = buildMatrix(runs, {});
  ASSERT_EQ(m.rows.size(), 1u);
  ASSERT_GE(m.notes.size(), 2u);
  EXPECT_NE(m.notes[0].find("2 config(s) not in every run left out: bump, relief"), std::string::npos) << m.notes[0];
  EXPECT_NE(m.notes[1].find("frame size"), std::string::npos) << m.notes[1];
  runs[1].results.erase(runs[1].results.begin());
  EXPECT_THROW(buildMatrix(runs, {}), UsageError);
  EXPECT_THROW(buildMatrix({runs[0]}, {}), UsageError);
}

TEST(Matrix, TwoRunsOnOneStackKeepDistinctLabels) {
  const Matrix m = buildMatrix({run("x", {config("texture", "texture", 1)}, "/a/monday"),
                                run("x", {config("texture", "texture", 1)}, "/a/tuesday")},
                               {});
  EXPECT_EQ(m.renderers[0].label, "x (egl) [monday]");
  EXPECT_EQ(m.renderers[1].label, "x (egl) [tuesday]");
}

TEST(MatrixReport, CsvHasARowPerConfigAndRenderer) {
  const Matrix m = buildMatrix(twoRenderers(), {});
  const std::string csv = matrixCsv(m);
  EXPECT_EQ(csv.substr(0, csv.find('\n')),
            "config,technique,form,renderer,status,median_ms,ci_low_ms,ci_high_ms,relative,relative_ci_low,"
            "relative_ci_high,ratio,ratio_ci_low,ratio_ci_high,rank");
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 1 + 4 * 2);
  EXPECT_NE(csv.find("relief:form=uniform,relief,uniform,slow (egl),ok,36,"), std::string::npos) << csv;
  const nlohmann::ordered_json j = matrixJson(m);
  EXPECT_EQ(j["schema_version"], kMatrixSchemaVersion);
  EXPECT_EQ(j["configs"].size(), 4u);
  EXPECT_EQ(j["findings"].size(), m.findings.size());
  EXPECT_NE(matrixMarkdown(m).find("| some | uniform is slower than unrolled for relief |"), std::string::npos);
}

}  // namespace texbench

namespace texbench {

TEST(MatrixEdges, OneDirectoryTwiceIsRefusedAndLabelsTakeWhatTellsThemApart) {
  const std::vector<ConfigResult> one = {config("texture", "texture", 1), config("bump", "bump", 2)};
  EXPECT_THROW(buildMatrix({run("x", one, "/tmp/a"), run("x", one, "/tmp/a/")}, {}), UsageError);
  const Matrix m = buildMatrix({run("x", one, "/m/mon/runs/x-0"), run("x", one, "/m/tue/runs/x-0")}, {});
  EXPECT_EQ(m.renderers[0].label, "x (egl) [mon/runs/x-0]");
  EXPECT_EQ(m.renderers[1].label, "x (egl) [tue/runs/x-0]");
}

TEST(MatrixEdges, AMedianWithoutAnIntervalHasNoKnownPrecision) {
  std::vector<RunData> runs = twoRenderers();
  runs[1].results[1].ci_low_ms = 0;  // normal on slow: interval missing
  runs[1].results[1].ci_high_ms = 0;
  const Matrix m = buildMatrix(runs, {});
  EXPECT_FALSE(row(m, "normal").cells[1].relative.present);
  EXPECT_EQ(finding(m, "relief:form=unrolled costs more than normal").untested, std::vector<std::string>{"slow (egl)"});
  EXPECT_EQ(m.agreement[0].configs, 2) << "left out of the ranking's test";
  EXPECT_FALSE(m.agreement[0].tau.present);
}

TEST(MatrixEdges, ARatioToAnotherFirstMemberIsNotTheSameStatement) {
  std::vector<RunData> runs = twoRenderers();
  // The slow run's group starts with its uniform member: its ratios are to that one.
  std::swap(runs[1].results[2], runs[1].results[3]);
  const Matrix m = buildMatrix(runs, {});
  const Finding& uniform = finding(m, "uniform is slower than unrolled for relief");
  EXPECT_EQ(uniform.untested, std::vector<std::string>{"slow (egl)"});
  EXPECT_EQ(uniform.holds, std::vector<std::string>{"fast (egl)"});
}

TEST(MatrixEdges, ARendererThatTimedEverythingAlikeHasNoRanking) {
  std::vector<ConfigResult> a, b;
  for (const char* n : {"texture", "bump", "normal"}) {
    a.push_back(config(n, n, 1 + a.size()));
    b.push_back(config(n, n, 5));
  }
  const Matrix m = buildMatrix({run("x", a), run("y", b)}, {});
  EXPECT_FALSE(m.agreement[0].tau.present);
  EXPECT_TRUE(matrixJson(m)["agreement"][0]["kendall_tau"].is_null());
}

}  // namespace texbench
