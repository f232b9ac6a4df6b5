// The frontier on hand-made points: dominance, ties, one point, all points equal, an exact image
// (+inf PSNR); the summary over views; the cheapest config per quality bar; the sources made from
// a hand-made run and compile rows; frontier.csv written and read back, and its damage refused.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>

#include "analysis/frontier.hpp"
#include "analysis/frontier_report.hpp"
#include "analysis/frontier_sources.hpp"
#include "core/atomic_file.hpp"
#include "core/errors.hpp"
#include "report/json_text.hpp"
#include "suite/config_spec.hpp"

namespace texbench {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

TEST(Pareto, DominatedPointsNameTheCheapestFrontierPointAsGood) {
  // cost: 1 2 3 4 5; PSNR: 20 30 25 35 34. 3 (25 dB at 3) is beaten by 2 (30 dB at 2); 5 (34 dB
  // at 5) by 4 (35 dB at 4). On the frontier: 1, 2, 4.
  const auto m = paretoMarks({1, 2, 3, 4, 5}, {20, 30, 25, 35, 34});
  EXPECT_TRUE(m[0].on_frontier);
  EXPECT_TRUE(m[1].on_frontier);
  EXPECT_FALSE(m[2].on_frontier);
  EXPECT_EQ(m[2].dominated_by, 1);
  EXPECT_TRUE(m[3].on_frontier);
  EXPECT_FALSE(m[4].on_frontier);
  EXPECT_EQ(m[4].dominated_by, 3);
  for (const ParetoMark& k : m) EXPECT_TRUE(k.tied_with.empty());
}

TEST(Pareto, OrderGivenDoesNotMatter) {
  const auto m = paretoMarks({5, 3, 1, 4, 2}, {34, 25, 20, 35, 30});
  EXPECT_FALSE(m[0].on_frontier);
  EXPECT_EQ(m[0].dominated_by, 3);
  EXPECT_FALSE(m[1].on_frontier);
  EXPECT_EQ(m[1].dominated_by, 4);
  EXPECT_TRUE(m[2].on_frontier && m[3].on_frontier && m[4].on_frontier);
}

TEST(Pareto, OnePointIsItsOwnFrontier) {
  const auto m = paretoMarks({7}, {12});
  ASSERT_EQ(m.size(), 1u);
  EXPECT_TRUE(m[0].on_frontier);
  EXPECT_EQ(m[0].dominated_by, -1);
}

TEST(Pareto, NoPointsNoMarks) { EXPECT_TRUE(paretoMarks({}, {}).empty()); }

TEST(Pareto, AllPointsEqualAreAllTiedOnTheFrontier) {
  const auto m = paretoMarks({2, 2, 2}, {30, 30, 30});
  for (int i = 0; i < 3; ++i) {
    EXPECT_TRUE(m[i].on_frontier) << i;
    EXPECT_EQ(m[i].tied_with.size(), 2u) << i;
  }
  EXPECT_EQ(m[0].tied_with, (std::vector<int>{1, 2}));
}

TEST(Pareto, EqualCostTheBetterWinsEqualQualityTheCheaperWins) {
  // Same cost 2: 30 dB beats 28 dB. Same quality 30 dB: cost 2 beats cost 3.
  const auto m = paretoMarks({2, 2, 3}, {28, 30, 30});
  EXPECT_FALSE(m[0].on_frontier);
  EXPECT_EQ(m[0].dominated_by, 1);
  EXPECT_TRUE(m[1].on_frontier);
  EXPECT_FALSE(m[2].on_frontier);
  EXPECT_EQ(m[2].dominated_by, 1);
}

TEST(Pareto, AnExactImageIsTheBestQuality) {
  // +inf (identical to the reference) beats every finite PSNR; two exact images at different
  // costs: the dearer is dominated.
  const auto m = paretoMarks({1, 5, 9}, {30, kInf, kInf});
  EXPECT_TRUE(m[0].on_frontier);
  EXPECT_TRUE(m[1].on_frontier);
  EXPECT_FALSE(m[2].on_frontier);
  EXPECT_EQ(m[2].dominated_by, 1);
}

TEST(Pareto, EveryFrontierPointUndominatedEveryOtherDominatedByItsNamedPoint) {
  // A brute-force oracle over a grid of ties and near-ties.
  std::vector<double> cost, quality;
  for (int i = 0; i < 60; ++i) {
    cost.push_back((i * 7) % 11);
    quality.push_back((i * 5) % 13 + (i % 3 == 0 ? 0.5 : 0));
  }
  const auto m = paretoMarks(cost, quality);
  const auto dominates = [&](std::size_t a, std::size_t b) {
    return cost[a] <= cost[b] && quality[a] >= quality[b] && (cost[a] < cost[b] || quality[a] > quality[b]);
  };
  for (std::size_t i = 0; i < cost.size(); ++i) {
    bool dominated = false;
    for (std::size_t j = 0; j < cost.size(); ++j) dominated = dominated || dominates(j, i);
    EXPECT_EQ(m[i].on_frontier, !dominated) << i;
    if (dominated) {
      ASSERT_GE(m[i].dominated_by, 0);
      EXPECT_TRUE(dominates(static_cast<std::size_t>(m[i].dominated_by), i)) << i;
      EXPECT_TRUE(m[m[i].dominated_by].on_frontier);
    }
  }
}

FrontierPoint point(const std::string& technique, const std::string& steps, double view, double cost, double psnr,
                    const std::string& source = "llvmpipe") {
  FrontierPoint p;
  p.source = source;
  p.cost_unit = "ms/frame";
  p.scene = "plane, bricks";
  p.view = std::to_string(static_cast<int>(view));
  p.technique = technique;
  p.name = technique + ":steps=" + steps + ":view=" + p.view;
  p.budget = steps;
  p.cost = cost;
  p.psnr_db = p.psnr_mean_db = p.psnr_worst_db = psnr;
  p.ssim = 0.9;
  return p;
}

const FrontierRow& rowOf(const FrontierReport& r, const std::string& name, const std::string& source = "llvmpipe") {
  for (const FrontierRow& row : r.rows)
    if (row.point.name == name && row.point.source == source) return row;
  throw std::runtime_error("no row " + name);
}

TEST(Frontier, OverViewsTheWorstViewDecidesByDefaultAndTheMeanWhenAsked) {
  // steep 8 is good head-on (40) and poor at grazing (20): worst 20, mean 30. relief 8 is 32
  // and 31: worst 31, mean 31.5. Costs: steep 1+1, relief 2+2 (mean 1 against 2).
  const std::vector<FrontierPoint> points = {point("steep", "8", 0, 1, 40), point("steep", "8", 75, 1, 20),
                                             point("relief", "8", 0, 2, 32), point("relief", "8", 75, 2, 31)};
  const FrontierReport worst = buildFrontier(points, {}, OverViews::worst);
  EXPECT_EQ(worst.views, (std::vector<std::string>{"0", "75", "all"}));
  const FrontierRow& s = rowOf(worst, "steep:steps=8");
  EXPECT_EQ(s.point.view, "all");
  EXPECT_DOUBLE_EQ(s.point.cost, 1);
  EXPECT_DOUBLE_EQ(s.point.psnr_db, 20);
  EXPECT_DOUBLE_EQ(s.point.psnr_mean_db, 30);
  EXPECT_TRUE(s.on_frontier);  // the cheapest is always on it
  EXPECT_TRUE(rowOf(worst, "relief:steps=8").on_frontier);
  // At view 0 alone steep beats relief on both.
  EXPECT_FALSE(rowOf(worst, "relief:steps=8:view=0").on_frontier);
  EXPECT_EQ(rowOf(worst, "relief:steps=8:view=0").dominated_by, "steep:steps=8:view=0");
  // By the mean (30 against 31.5) relief is still the better and dearer: both stay on it.
  const FrontierReport mean = buildFrontier(points, {}, OverViews::mean);
  EXPECT_DOUBLE_EQ(rowOf(mean, "steep:steps=8").point.psnr_db, 30);
  EXPECT_DOUBLE_EQ(rowOf(mean, "relief:steps=8").point.psnr_db, 31.5);
}

TEST(Frontier, AConfigMissingAViewIsLeftOutOfTheSummaryAndSaid) {
  const std::vector<FrontierPoint> points = {point("steep", "8", 0, 1, 40), point("steep", "8", 75, 1, 20),
                                             point("relief", "8", 0, 2, 32)};
  const FrontierReport r = buildFrontier(points, {{"llvmpipe", "cone:view=0", "failed: x"}}, OverViews::worst);
  ASSERT_EQ(r.left_out.size(), 2u);
  EXPECT_EQ(r.left_out[0].reason, "failed: x");  // the caller's, kept
  EXPECT_EQ(r.left_out[1].name, "relief:steps=8");
  EXPECT_NE(r.left_out[1].reason.find("none at view 75"), std::string::npos) << r.left_out[1].reason;
  for (const FrontierRow& row : r.rows) EXPECT_FALSE(row.point.view == "all" && row.point.technique == "relief");
}

TEST(Frontier, OneViewMakesNoSummary) {
  const FrontierReport r = buildFrontier({point("steep", "8", 45, 1, 30)}, {}, OverViews::worst);
  ASSERT_EQ(r.rows.size(), 1u);
  EXPECT_EQ(r.rows[0].point.view, "45");
  EXPECT_TRUE(r.rows[0].on_frontier);
  EXPECT_EQ(r.views, (std::vector<std::string>{"45"}));
}

TEST(Frontier, SourcesAreJudgedApartAndTiesNamed) {
  // On "gpu" the two forms cost the same and render the same image: tied, both on it.
  FrontierPoint a = point("relief", "8", 45, 3, 30, "gpu"), b = a;
  a.form = "unrolled";
  b.form = "uniform";
  b.name += ":form=uniform";
  const FrontierReport r = buildFrontier({a, b, point("relief", "8", 45, 3, 30), point("steep", "8", 45, 1, 31)}, {},
                                         OverViews::worst);
  EXPECT_EQ(r.sources, (std::vector<std::string>{"gpu", "llvmpipe"}));
  EXPECT_TRUE(rowOf(r, a.name, "gpu").on_frontier);
  EXPECT_TRUE(rowOf(r, b.name, "gpu").on_frontier);
  EXPECT_EQ(rowOf(r, a.name, "gpu").tied_with, b.name);
  EXPECT_FALSE(rowOf(r, "relief:steps=8:view=45").on_frontier);  // llvmpipe: steep is cheaper and better
}

TEST(Frontier, CheapestReachingABarAndTheNextTechnique) {
  const std::vector<FrontierPoint> points = {point("parallax", "0", 45, 1, 25), point("steep", "8", 45, 2, 33),
                                             point("steep", "16", 45, 4, 36), point("relief", "8", 45, 3, 36),
                                             point("relief", "16", 45, 5, 39)};
  const FrontierReport r = buildFrontier(points, {}, OverViews::worst);
  const auto c35 = cheapestReaching(r, "llvmpipe", "plane, bricks", "45", 35);
  ASSERT_TRUE(c35);
  EXPECT_EQ(c35->best->point.name, "relief:steps=8:view=45");
  ASSERT_NE(c35->next_technique, nullptr);
  EXPECT_EQ(c35->next_technique->point.name, "steep:steps=16:view=45");  // x1.33
  const auto c39 = cheapestReaching(r, "llvmpipe", "plane, bricks", "45", 39);
  ASSERT_TRUE(c39);
  EXPECT_EQ(c39->next_technique, nullptr);
  EXPECT_FALSE(cheapestReaching(r, "llvmpipe", "plane, bricks", "45", 40));
  EXPECT_FALSE(cheapestReaching(r, "other", "plane, bricks", "45", 20));
}

TEST(ConfigName, FieldsTakenOutAndRead) {
  EXPECT_EQ(nameWithoutField("relief:mesh=plane:steps=16,5:view=45:form=uniform", "view"),
            "relief:mesh=plane:steps=16,5:form=uniform");
  EXPECT_EQ(nameWithoutField("relief:view=45", "view"), "relief");
  EXPECT_EQ(nameWithoutField("relief:mesh=plane", "view"), "relief:mesh=plane");
  EXPECT_EQ(nameWithoutField("view:viewer=1", "view"), "view:viewer=1");  // a technique named view is kept
  EXPECT_EQ(nameField("relief:steps=16,5:view=45", "steps"), "16,5");
  EXPECT_EQ(nameField("relief:steps=16,5:view=45", "view"), "45");
  EXPECT_EQ(nameField("relief:steps=16,5", "tess"), "");
  EXPECT_EQ(nameField("steps:x=1", "steps"), "");
}

ConfigResult result(const std::string& name, const std::string& technique, double ms, double psnr, int linear = 0,
                    int binary = 0) {
  ConfigResult r;
  r.spec.name = name;
  r.spec.technique = technique;
  r.spec.mesh = "plane";
  r.spec.texture = "bricks";
  r.spec.view = 45;
  r.form = linear > 0 ? "unrolled" : "";
  r.linear_steps = linear;
  r.binary_steps = binary;
  r.median_ms = ms;
  r.ci_low_ms = ms * 0.99;
  r.ci_high_ms = ms * 1.01;
  r.has_fidelity = psnr > 0;
  r.psnr_db = psnr;
  r.ssim = 0.9;
  r.fragments = 1000;
  r.vertices_shaded = 100;
  return r;
}

TEST(FrontierSources, TheRunPricesEveryConfigWithAPsnrAndSaysWhyOthersAreLeftOut) {
  RunData run;
  ConfigResult failed = result("pom:view=45", "pom", 1, 0);
  failed.status = Status::failed;
  failed.error = "no program";
  run.results = {result("parallax:view=45", "parallax", 1.5, 25), result("phong:view=45", "phong", 1, 0), failed,
                 result("relief:steps=16,0:view=45", "relief", 3, 33, 16, 0)};
  const FrontierInputs in = runSource(run, "llvmpipe (egl)");
  ASSERT_EQ(in.points.size(), 2u);
  EXPECT_EQ(in.points[0].cost_unit, "ms/frame");
  EXPECT_DOUBLE_EQ(in.points[0].cost_low, 1.485);
  EXPECT_EQ(in.points[1].budget, "16+0");  // a binary search of 0 steps is still a binary budget
  ASSERT_EQ(in.left_out.size(), 2u);
  EXPECT_NE(in.left_out[0].reason.find("no PSNR"), std::string::npos);
  EXPECT_EQ(in.left_out[1].reason, "failed: no program");
}

CompileRow program(const std::string& name, const std::string& technique, const std::string& stage, int cycles,
                   const std::string& simd = "8") {
  CompileRow c;
  c.name = name;
  c.technique = technique;
  c.target = "tgl";
  c.vendor = "intel";
  c.stage = stage;
  c.simd = simd;
  c.has_stats = true;
  c.stats.simd = std::stoi(simd);
  c.stats.set(Stat::cycles, cycles);
  c.stats.set(Stat::instructions, cycles / 10);
  return c;
}

TEST(FrontierSources, ATargetPricesPerPixelFromTheEstimateAndItsOtherStagesPerFragment) {
  RunData run;
  run.results = {result("parallax:view=45", "parallax", 1.5, 25), result("relief:steps=16,5:view=45", "relief", 3, 33, 16, 5),
                 result("steep:steps=8:view=45", "steep", 2, 30, 8)};
  // parallax: fragment 800 cycles over SIMD8 = 100 a pixel (SIMD16's 1200 is not the primary),
  // vertex 80 over 8 = 10 a vertex, 100 vertices over 1000 fragments: + 1. relief: the estimate's
  // 500 a pixel, plus its vertex stage's 1. steep: no estimate, left out.
  const std::vector<CompileRow> rows = {
      program("parallax:view=45", "parallax", "vertex", 80),   program("parallax:view=45", "parallax", "fragment", 800),
      program("parallax:view=45", "parallax", "fragment", 1200, "16"),
      program("relief:steps=16,5:view=45", "relief", "vertex", 80),
      program("relief:steps=16,5:view=45", "relief", "fragment", 99999),
      program("steep:steps=8:view=45", "steep", "fragment", 999)};
  PixelEstimate e;
  e.name = "relief:steps=16,5:view=45";
  e.technique = "relief";
  e.target = "tgl";
  e.simd = "8";
  e.vendor = "intel";
  e.cost_unit = "cycles";
  e.cost_per_pixel = 500;
  PixelEstimate wide = e;
  wide.simd = "16";
  wide.cost_per_pixel = 400;  // a wider program's figure: not the one priced
  const FrontierInputs in = compileSources(run, {"tgl"}, rows, {wide, e});
  ASSERT_EQ(in.points.size(), 2u);
  EXPECT_EQ(in.points[0].source, "tgl");
  EXPECT_EQ(in.points[0].cost_unit, "cycles/pixel");
  EXPECT_DOUBLE_EQ(in.points[0].cost, 101);
  EXPECT_DOUBLE_EQ(in.points[1].cost, 501);
  EXPECT_DOUBLE_EQ(in.points[1].psnr_db, 33);  // the run's fidelity
  ASSERT_EQ(in.left_out.size(), 1u);
  EXPECT_NE(in.left_out[0].reason.find("no estimate per pixel"), std::string::npos);
}

class FrontierFiles : public ::testing::Test {
 protected:
  std::string dir = ::testing::TempDir() + "/frontier_files_" + std::to_string(::getpid());
  void SetUp() override { std::filesystem::create_directories(dir); }
  void TearDown() override { std::filesystem::remove_all(dir); }
  FrontierReport write() {
    const std::vector<FrontierPoint> points = {point("steep", "8", 0, 1, 40), point("steep", "8", 75, 1, 20),
                                               point("relief", "8", 0, 2, 32), point("relief", "8", 75, 2, kInf)};
    const FrontierReport r = buildFrontier(points, {}, OverViews::worst);
    const std::string csv = frontierCsv(r);
    writeFileAtomically(dir + "/frontier.csv", csv);
    // Unsealed (no fingerprint: a frontier from before it), so that each cell's check is what
    // refuses the edits below.
    writeFileAtomically(dir + "/frontier.json", frontierJsonText(r, {{"run", "x"}}, 35, ""));
    return r;
  }
  void replaceInCsv(const std::string& from, const std::string& to) {
    std::ifstream in(dir + "/frontier.csv");
    std::string text((std::istreambuf_iterator<char>(in)), {});
    const std::size_t at = text.find(from);
    ASSERT_NE(at, std::string::npos) << from;
    text.replace(at, from.size(), to);
    std::ofstream(dir + "/frontier.csv") << text;
  }
  std::string refusal() {
    try {
      readFrontierDir(dir);
    } catch (const UsageError& e) {
      return e.what();
    }
    return "";
  }
};

TEST_F(FrontierFiles, WrittenAndReadBackTheSame) {
  const FrontierReport written = write();
  const FrontierReport read = readFrontierDir(dir);
  ASSERT_EQ(read.rows.size(), written.rows.size());
  for (std::size_t i = 0; i < read.rows.size(); ++i) {
    EXPECT_EQ(read.rows[i].point.name, written.rows[i].point.name);
    EXPECT_EQ(read.rows[i].on_frontier, written.rows[i].on_frontier);
    EXPECT_EQ(read.rows[i].dominated_by, written.rows[i].dominated_by);
    EXPECT_EQ(read.rows[i].point.psnr_db, written.rows[i].point.psnr_db);  // inf too
  }
  EXPECT_EQ(read.views, written.views);
}

TEST_F(FrontierFiles, DamageIsRefusedNamingTheFileAndColumn) {
  write();
  replaceInCsv(",ms/frame,", ",ms/frame,nan");  // psnr_db "nan32.0000" and the like
  EXPECT_NE(refusal().find("column 'psnr_db'"), std::string::npos) << refusal();
  write();
  replaceInCsv(",1,,\"plane", ",2,,\"plane");
  EXPECT_NE(refusal().find("on_frontier"), std::string::npos) << refusal();
  write();
  replaceInCsv("steep:steps=8:view=0,steep,", "relief:steps=8:view=0,relief,");  // a row twice in its group
  EXPECT_NE(refusal().find("twice"), std::string::npos) << refusal();
  write();
  std::ofstream(dir + "/frontier.json") << "{\"kind\": \"run\", \"schema_version\": 1}";
  EXPECT_NE(refusal().find("is not a frontier"), std::string::npos) << refusal();
}

TEST_F(FrontierFiles, ADominatedByThatDoesNotDominateIsRefused) {
  write();
  // relief at view 0 (32 dB at 2) is dominated by steep (40 dB at 1); naming itself is wrong.
  replaceInCsv(",0,steep:steps=8:view=0,\"plane", ",0,relief:steps=8:view=0,\"plane");
  EXPECT_NE(refusal().find("does not dominate"), std::string::npos) << refusal();
}

}  // namespace
}  // namespace texbench
