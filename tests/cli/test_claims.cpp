// `texbench claims` on a real run: every claim listed with a verdict, the text, markdown and
// JSON forms, a run that lacks what a claim needs, and the inputs it refuses.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <map>

#include "run_command.hpp"
#include "support/scratch_dir.hpp"

namespace texbench::testing {

using ClaimsCli = ScratchDir;

TEST_F(ClaimsCli, JudgesARunAndSaysWhatItCannotTell) {
  // Normal against texture and the loop forms; no fidelity, no displacement.
  const std::string suite =
      write("c.suite", "texture:view=45\nnormal:view=45\nsteep:steps=8:form=unrolled|uniform:view=45\n");
  const CommandResult run = runTexbench({"run", "--suite", suite, "--out", path("r"), "--size", "32x32",
                                         "--min-time", "0.1", "--max-time", "0.3", "--quiet"},
                                        {}, 120);
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const CommandResult text = runTexbench({"claims", path("r")});
  ASSERT_EQ(text.exit_code, 0) << text.err;
  EXPECT_NE(text.out.find("1. Normal mapping costs little over plain texture mapping"), std::string::npos)
      << text.out;
  EXPECT_NE(text.out.find("normal/texture"), std::string::npos) << text.out;
  EXPECT_NE(
      text.out.find("cannot tell. not measured: displacement on the plane at two or more tessellations"),
      std::string::npos)
      << text.out;

  const CommandResult json = runTexbench({"claims", path("r"), "--format", "json"});
  ASSERT_EQ(json.exit_code, 0) << json.err;
  const nlohmann::json j = nlohmann::json::parse(json.out);
  ASSERT_EQ(j["claims"].size(), 7u);
  ASSERT_EQ(j["runs"].size(), 1u);
  EXPECT_EQ(j["runs"][0]["label"].get<std::string>().find("llvmpipe"), 0u);
  for (const auto& c : j["claims"]) {
    ASSERT_EQ(c["runs"].size(), 1u);
    const std::string v = c["runs"][0]["verdict"];
    EXPECT_TRUE(v == "holds" || v == "does not hold" || v == "cannot tell") << v;
  }
  EXPECT_TRUE(j["claims"][0]["runs"][0].contains("estimate")) << "normal and texture were measured";
  EXPECT_TRUE(j["claims"][3]["runs"][0].contains("missing"));

  const CommandResult md = runTexbench({"claims", path("r"), path("r"), "--format", "markdown"});
  ASSERT_EQ(md.exit_code, 0) << md.err;
  EXPECT_EQ(md.out.find("| claim |"), 0u) << md.out;
}

TEST_F(ClaimsCli, RefusesWhatItCannotRead) {
  expectUsageError(runTexbench({"claims"}), "claims needs one or more run directories");
  expectUsageError(runTexbench({"claims", path("nowhere")}), "no run directory");
  expectUsageError(runTexbench({"claims", dir_.string(), "--format", "yaml"}), "--format 'yaml'");
}

}  // namespace texbench::testing

namespace texbench::testing {

TEST(ClaimsBaselines, TheCommittedRunsGiveTheReadmesVerdicts) {
  // reports/baselines/*/claims-256x256 are the runs behind the README's table: its verdicts
  // must stay what they say.
  const std::string base = std::string(TEXBENCH_SOURCE_DIR) + "/reports/baselines/";
  const CommandResult r =
      runTexbench({"claims", base + "llvmpipe-egl/claims-256x256", base + "llvmpipe-osmesa/claims-256x256",
                   base + "softpipe-osmesa/claims-256x256", "--format", "json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  const std::map<std::string, std::vector<std::string>> expected = {
      {"normal-over-texture", {"cannot tell", "does not hold", "does not hold"}},
      {"relief-over-per-pixel", {"holds", "holds", "holds"}},
      {"relief-vs-displacement", {"holds", "holds", "does not hold"}},
      {"displacement-needs-dense-mesh", {"holds", "holds", "holds"}},
      {"uniform-loops-cost-more", {"does not hold", "does not hold", "holds"}},
      {"parallax-error-grazing", {"cannot tell", "cannot tell", "cannot tell"}},
      {"emboss-cheap-bump", {"holds", "holds", "holds"}}};
  ASSERT_EQ(j["claims"].size(), expected.size());
  for (const auto& c : j["claims"]) {
    std::vector<std::string> got;
    for (const auto& run : c["runs"]) got.push_back(run["verdict"]);
    EXPECT_EQ(got, expected.at(c["id"].get<std::string>())) << c["id"];
  }
}

}  // namespace texbench::testing
