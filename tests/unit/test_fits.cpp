// fitSweeps: which configs make a series, the line through their medians, its bootstrap
// interval, the series over steps taken, and the note where a sweep has too few values.
#include <gtest/gtest.h>

#include "suite/fits.hpp"
#include "report/fits_report.hpp"
#include "suite/summary.hpp"
#include "timing/statistics.hpp"

namespace texbench {
namespace {

// A timed config whose frames scatter +-2% around `ms`.
ConfigResult timedAt(const std::string& name, double ms, int linear, int binary = 0) {
  ConfigResult r;
  r.spec.name = name;
  r.spec.technique = name.substr(0, name.find(':'));
  r.form = "unrolled";
  r.linear_steps = linear;
  r.binary_steps = binary;
  r.timing_source = "cpu-wall";
  SplitMix64 rng(static_cast<std::uint64_t>(ms * 100));
  for (int i = 0; i < 200; ++i)
    r.cpu_ms.push_back(ms * (0.98 + 0.04 * static_cast<double>(rng.below(1000)) / 1000));
  summarise(r, 1);
  return r;
}

}  // namespace

TEST(Fits, StepSweepsGiveTheirLineAndItsInterval) {
  // 2 ms fixed plus 0.5 ms a step, unrolled; the uniform form only at two counts.
  std::vector<ConfigResult> rs;
  for (int steps : {8, 16, 32})
    rs.push_back(timedAt("steep:mesh=plane:steps=" + std::to_string(steps) + ":form=unrolled:view=45",
                         2 + 0.5 * steps, steps));
  rs.push_back(timedAt("steep:mesh=plane:steps=8:form=uniform:view=45", 5, 8));
  rs.push_back(timedAt("steep:mesh=plane:steps=16:form=uniform:view=45", 7, 16));
  rs.push_back(timedAt("phong:view=45", 1, 0));  // no sweep at all
  const std::vector<SweepFit> fits = fitSweeps(rs, 1);
  ASSERT_EQ(fits.size(), 2u);
  const SweepFit& f = fits[0];
  EXPECT_EQ(f.series, "steep:mesh=plane:form=unrolled:view=45");
  EXPECT_EQ(f.variable, FitVariable::steps);
  ASSERT_TRUE(f.fitted);
  EXPECT_EQ(f.x, (std::vector<double>{8, 16, 32}));
  EXPECT_NEAR(f.slope_ms, 0.5, 0.02);
  EXPECT_NEAR(f.fixed_ms, 2.0, 0.4);
  EXPECT_GT(f.r2, 0.99);
  EXPECT_LE(f.slope_ci_low, f.slope_ms);
  EXPECT_GE(f.slope_ci_high, f.slope_ms);
  EXPECT_LT(f.slope_ci_high - f.slope_ci_low, 0.05);
  EXPECT_LE(f.fixed_ci_low, f.fixed_ms);
  EXPECT_GE(f.fixed_ci_high, f.fixed_ms);
  // Two counts are no line: listed, with the reason.
  EXPECT_EQ(fits[1].series, "steep:mesh=plane:form=uniform:view=45");
  EXPECT_FALSE(fits[1].fitted);
  EXPECT_NE(fits[1].note.find("fewer than three distinct steps values (2)"), std::string::npos);
  // And so in fits.csv: a row each, the unfitted one's numbers empty.
  const std::string csv = fitsCsv(fits);
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 3);
  EXPECT_NE(csv.find("8;16;32"), std::string::npos);
  EXPECT_EQ(fitEntries(fits).size(), 1u);
  EXPECT_EQ(fitEntries(fits)[0]["name"], "steep:mesh=plane:form=unrolled:view=45/slope_per_step");
}

TEST(Fits, BinaryAndShadowStepsCountInTheBudgetAndCountedStepsGiveASecondSeries) {
  std::vector<ConfigResult> rs;
  for (auto [l, b] : {std::pair{8, 4}, std::pair{16, 6}, std::pair{32, 8}}) {
    ConfigResult r = timedAt("relief:steps=" + std::to_string(l) + "," + std::to_string(b) + ":shadow=on",
                             1 + 0.1 * (2 * l + b), l, b);
    r.shadow = true;
    r.has_steps = true;
    r.steps_linear_mean = l / 4.0;  // the pixels need a quarter of the linear budget
    r.steps_binary_mean = b;
    r.steps_shadow_mean = l / 4.0;
    rs.push_back(r);
  }
  const std::vector<SweepFit> fits = fitSweeps(rs, 1);
  ASSERT_EQ(fits.size(), 2u);
  EXPECT_EQ(fits[0].x, (std::vector<double>{20, 38, 72}));  // linear + binary + linear (shadow)
  EXPECT_NEAR(fits[0].slope_ms, 0.1, 0.005);
  EXPECT_EQ(fits[1].variable, FitVariable::steps_taken);
  EXPECT_EQ(fits[1].x, (std::vector<double>{8, 14, 24}));  // 2 + 4 + 2, 4 + 6 + 4, 8 + 8 + 8
  // The same time over fewer steps: each step taken costs more than a budgeted one.
  EXPECT_GT(fits[1].slope_ms, fits[0].slope_ms);
}

TEST(Fits, TessellationSweepsFitOverTriangles) {
  std::vector<ConfigResult> rs;
  for (int tess : {8, 64, 256}) {
    ConfigResult r =
        timedAt("phong:mesh=sphere:tess=" + std::to_string(tess) + ":view=45", 1 + 1e-4 * tess * tess * 2, 0);
    r.triangles = static_cast<std::uint64_t>(tess) * tess * 2;
    rs.push_back(r);
  }
  rs.push_back(rs.back());
  rs.back().status = Status::failed;  // not a point
  const std::vector<SweepFit> fits = fitSweeps(rs, 1);
  ASSERT_EQ(fits.size(), 1u);
  EXPECT_EQ(fits[0].series, "phong:mesh=sphere:view=45");
  EXPECT_EQ(fits[0].variable, FitVariable::triangles);
  EXPECT_EQ(fits[0].x.size(), 3u);
  EXPECT_NEAR(fits[0].slope_ms, 1e-4, 5e-6);
}

}  // namespace texbench
