// judgeClaims on hand-made runs: each claim's verdict follows its rule (holds, does not hold,
// cannot tell), and a run without the configs a claim needs says what is missing.
#include <gtest/gtest.h>

#include <cmath>

#include "analysis/claims.hpp"

namespace texbench {
namespace {

ConfigResult config(const std::string& name, double median, double half_width = 0.01) {
  ConfigResult r;
  r.spec.name = name;
  r.spec.technique = name.substr(0, name.find(':'));
  r.spec.mesh = "plane";
  r.spec.texture = "bricks";
  r.spec.view = 45;
  r.median_ms = median;
  r.ci_low_ms = median * (1 - half_width);
  r.ci_high_ms = median * (1 + half_width);
  return r;
}

ConfigResult tessellated(const std::string& technique, int tess, double median, double psnr = -1) {
  ConfigResult r = config(technique + ":mesh=plane:tess=" + std::to_string(tess) + ":view=45", median);
  r.triangles = static_cast<std::uint64_t>(2 * tess * tess);
  if (psnr >= 0) r.has_fidelity = true, r.psnr_db = psnr;
  return r;
}

ConfigResult withForm(ConfigResult r, const std::string& form) {
  r.form = form;
  return r;
}

RunData runOf(std::vector<ConfigResult> results) {
  RunData run;
  run.dir = "run";
  run.results = std::move(results);
  return run;
}

const Claim& claim(const std::vector<Claim>& all, const std::string& id) {
  for (const Claim& c : all)
    if (c.id == id) return c;
  throw std::runtime_error("no claim " + id);
}

}  // namespace

TEST(Claims, CostRatiosAgainstTheirBounds) {
  const RunData run =
      runOf({tessellated("texture", 64, 10), tessellated("normal", 64, 11),  // 1.1: little
             tessellated("bump", 64, 10), tessellated("relief", 64, 40),     // 4x bump
             tessellated("relief", 8, 38), tessellated("displacement", 8, 5),
             tessellated("displacement", 256, 60),  // relief at 8 / displacement at 256
             withForm(config("emboss:mesh=plane:tess=64:form=one-pass:view=45", 8), "one-pass"),
             withForm(config("emboss:mesh=plane:tess=64:form=multi-pass:view=45", 12), "multi-pass")});
  const std::vector<Claim> c = judgeClaims({run});
  EXPECT_EQ(claim(c, "normal-over-texture").runs[0].verdict, "holds");
  EXPECT_NEAR(claim(c, "normal-over-texture").runs[0].estimate.value, 1.1, 1e-9);
  EXPECT_EQ(claim(c, "relief-over-per-pixel").runs[0].verdict, "holds");
  const ClaimOnRun& rd = claim(c, "relief-vs-displacement").runs[0];
  EXPECT_EQ(rd.verdict, "holds");
  EXPECT_NEAR(rd.estimate.value, 38.0 / 60.0, 1e-9) << "the coarsest relief against the densest displacement";
  // Emboss: one-pass 0.8 of bump, multi-pass 1.2: judged on the cheaper form, the other named.
  const ClaimOnRun& e = claim(c, "emboss-cheap-bump").runs[0];
  EXPECT_EQ(e.verdict, "holds");
  EXPECT_NEAR(e.estimate.value, 0.8, 1e-9);
  EXPECT_NE(e.figures.find("the other form: multi-pass emboss/bump 1.2"), std::string::npos) << e.figures;
}

TEST(Claims, OppositeResultsDoNotHold) {
  const RunData run = runOf({tessellated("texture", 64, 10), tessellated("normal", 64, 20),
                             tessellated("bump", 64, 10), tessellated("relief", 64, 11)});
  const std::vector<Claim> c = judgeClaims({run});
  EXPECT_EQ(claim(c, "normal-over-texture").runs[0].verdict, "does not hold");
  EXPECT_EQ(claim(c, "relief-over-per-pixel").runs[0].verdict, "does not hold");
}

TEST(Claims, UniformLoopsFromTheRunsPairedRatios) {
  std::vector<ConfigResult> rs;
  for (int steps : {8, 16}) {
    ConfigResult u = config("steep:steps=" + std::to_string(steps) + ":form=unrolled:view=45", 10);
    u.form = "unrolled", u.spec.group = steps, u.ratio = 1, u.ratio_ci_low = 1, u.ratio_ci_high = 1;
    ConfigResult v = config("steep:steps=" + std::to_string(steps) + ":form=uniform:view=45", 7);
    v.form = "uniform", v.spec.group = steps, v.ratio = 0.7, v.ratio_ci_low = 0.68, v.ratio_ci_high = 0.72;
    rs.push_back(u);
    rs.push_back(v);
  }
  const ClaimOnRun r = claim(judgeClaims({runOf(rs)}), "uniform-loops-cost-more").runs[0];
  EXPECT_EQ(r.verdict, "does not hold") << "uniform measured faster than unrolled";
  EXPECT_NEAR(r.estimate.value, 0.7, 1e-9);
  EXPECT_LT(r.estimate.high, 0.72) << "two groups pooled: narrower than either";
}

TEST(Claims, FidelityClaimsOnPsnrDifferences) {
  std::vector<ConfigResult> rs{tessellated("displacement", 8, 1, 24.0),
                               tessellated("displacement", 64, 2, 31.0),
                               tessellated("displacement", 256, 5, 40.5)};
  for (const auto [view, psnr] : {std::pair{0.0, 38.0}, std::pair{45.0, 35.0}, std::pair{85.0, 22.0}}) {
    ConfigResult p = config("parallax:view=" + std::to_string(static_cast<int>(view)), 1);
    p.spec.view = view, p.has_fidelity = true, p.psnr_db = psnr;
    rs.push_back(p);
  }
  const std::vector<Claim> c = judgeClaims({runOf(rs)});
  const ClaimOnRun& d = claim(c, "displacement-needs-dense-mesh").runs[0];
  EXPECT_EQ(d.verdict, "holds");
  EXPECT_DOUBLE_EQ(d.estimate.value, 16.5);
  const ClaimOnRun& p = claim(c, "parallax-error-grazing").runs[0];
  EXPECT_EQ(p.verdict, "holds");
  EXPECT_DOUBLE_EQ(p.estimate.value, 16.0);
}

TEST(Claims, ARunWithoutTheConfigsCannotTellAndSaysWhatIsMissing) {
  const std::vector<Claim> c = judgeClaims({runOf({config("phong:view=45", 1)}), runOf({})});
  ASSERT_EQ(c.size(), 7u);
  for (const Claim& one : c) {
    ASSERT_EQ(one.runs.size(), 2u) << one.id;
    for (const ClaimOnRun& r : one.runs) {
      EXPECT_EQ(r.verdict, "cannot tell") << one.id;
      EXPECT_FALSE(r.missing.empty()) << one.id;
      EXPECT_FALSE(r.estimate.present) << one.id;
    }
  }
  EXPECT_NE(claim(c, "displacement-needs-dense-mesh").runs[0].missing.find("--fidelity"), std::string::npos);
}

}  // namespace texbench
