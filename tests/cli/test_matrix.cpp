// `texbench matrix` on real runs of one suite on two stacks (llvmpipe through EGL, softpipe
// through OSMesa): its files, what it prints, and the runs it refuses.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>

#include "run_command.hpp"
#include "support/scratch_dir.hpp"

namespace texbench::testing {
namespace {

namespace fs = std::filesystem;

const char kMatrixSuite[] = "texture:view=45\nnormal:view=45\nrelief:steps=6,2:form=unrolled|uniform:view=45\n";

class MatrixCli : public ScratchDir {
 protected:
  void measure(const std::string& out, const std::string& suite_text, std::vector<std::string> stack) {
    const std::string suite = write(fs::path(out).filename().string() + ".suite", suite_text);
    std::vector<std::string> args{"run", "--suite", suite, "--out", out, "--size", "32x32", "--min-time", "0.1",
                                  "--max-time", "0.3", "--quiet"};
    args.insert(args.end(), stack.begin(), stack.end());
    const CommandResult r = runTexbench(args, {}, 120);
    ASSERT_EQ(r.exit_code, 0) << r.err;
  }
};

}  // namespace

TEST_F(MatrixCli, TwoStacksSideBySide) {
  measure(path("llvmpipe"), kMatrixSuite, {});
  measure(path("softpipe"), kMatrixSuite, {"--backend", "osmesa", "--driver", "softpipe"});
  const CommandResult r = runTexbench({"matrix", path("llvmpipe"), path("softpipe"), "--out", path("m")}, {}, 60);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("4 configs on 2 renderers (llvmpipe (egl), softpipe (osmesa))"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("uniform is slower than unrolled for relief:steps=6,2:view=45"), std::string::npos) << r.out;
  for (const char* f : {"matrix.json", "matrix.csv", "matrix.md"}) EXPECT_TRUE(fs::exists(path("m/") + f)) << f;

  const nlohmann::json j = readJson(path("m/matrix.json"));
  EXPECT_EQ(j["reference"], "texture:view=45");
  ASSERT_EQ(j["renderers"].size(), 2u);
  EXPECT_EQ(j["renderers"][0]["timing_source"], "cpu-wall");
  EXPECT_EQ(j["renderers"][1]["timing_source"], "gpu-query");
  EXPECT_EQ(j["renderers"][1]["driver"], "softpipe");
  ASSERT_EQ(j["configs"].size(), 4u);
  for (const auto& c : j["configs"]) {
    for (const auto& cell : c["renderers"]) {
      ASSERT_EQ(cell["status"], "ok") << c.dump();
      EXPECT_LE(cell["relative"]["ci_low"].get<double>(), cell["relative"]["value"].get<double>());
      EXPECT_GE(cell["relative"]["ci_high"].get<double>(), cell["relative"]["value"].get<double>());
    }
  }
  EXPECT_EQ(j["configs"][3]["group_first"], "relief:steps=6,2:form=unrolled:view=45");
  EXPECT_TRUE(j["configs"][3]["renderers"][1]["ratio"].is_object());
  ASSERT_EQ(j["agreement"].size(), 1u);
  EXPECT_EQ(j["agreement"][0]["configs"], 3);
  ASSERT_FALSE(j["findings"].empty());
  for (const auto& f : j["findings"]) {
    const std::size_t told = f["holds"].size() + f["opposite"].size() + f["unclear"].size() + f["untested"].size();
    EXPECT_EQ(told, 2u) << f.dump();
  }

  const auto rows = readCsv(path("m/matrix.csv"));
  EXPECT_EQ(rows.size(), 1u + 4 * 2);
  EXPECT_EQ(rows[0][0], "config");
  const CommandResult md = runTexbench({"matrix", path("llvmpipe"), path("softpipe"), "--format", "markdown"}, {}, 60);
  ASSERT_EQ(md.exit_code, 0);
  std::ifstream in(path("m/matrix.md"));
  const std::string file((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_EQ(md.out, file) << "--format markdown prints what matrix.md holds";
  const CommandResult csv = runTexbench({"matrix", path("llvmpipe"), path("softpipe"), "--format", "csv",
                                         "--reference", "normal:view=45"}, {}, 60);
  ASSERT_EQ(csv.exit_code, 0) << csv.err;
  EXPECT_NE(csv.out.find("normal:view=45,normal,none,llvmpipe (egl),ok,"), std::string::npos) << csv.out;
}

TEST_F(MatrixCli, RunsOfOtherSuitesShareTheirCommonConfigsAndTheRestIsNamed) {
  measure(path("a"), "texture:view=45\nnormal:view=45\n", {});
  measure(path("b"), "texture:view=45\nbump:view=45\n", {"--backend", "osmesa"});
  const CommandResult r = runTexbench({"matrix", path("a"), path("b"), "--format", "json"}, {}, 60);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["configs"].size(), 1u);
  ASSERT_FALSE(j["notes"].empty());
  EXPECT_NE(j["notes"][0].get<std::string>().find("normal:view=45, bump:view=45"), std::string::npos) << j["notes"];

  measure(path("c"), "bump:view=45\n", {});
  expectUsageError(runTexbench({"matrix", path("a"), path("c")}), "no config in common");
  expectUsageError(runTexbench({"matrix", path("a")}), "two or more run directories");
  expectUsageError(runTexbench({"matrix"}), "two or more run directories");
  expectUsageError(runTexbench({"matrix", path("a"), path("b"), "--reference", "relief"}), "--reference 'relief'");
  expectUsageError(runTexbench({"matrix", path("a"), path("b"), "--format", "html"}), "--format 'html'");
  expectUsageError(runTexbench({"matrix", path("a"), path("nothing-here")}), "nothing-here");
  expectUsageError(runTexbench({"matrix", path("a"), path("a") + "/"}), "given twice");
  expectUsageError(runTexbench({"matrix", path("a"), path("b"), "--seed", "-1"}), "--seed");
  EXPECT_FALSE(fs::exists(path("m"))) << "no output for refused input";
}

}  // namespace texbench::testing

namespace texbench::testing {

TEST(MatrixBaselines, TheCommittedMatrixIsWhatItsRunsGive) {
  // reports/baselines holds three runs (no samples.csv) and their matrix; rebuilt with the same
  // arguments, the seeded matrix must come out the same, so the committed figures stay what the
  // committed runs say.
  const std::string base = std::string(TEXBENCH_SOURCE_DIR) + "/reports/baselines/";
  const CommandResult r = runTexbench({"matrix", base + "llvmpipe-egl/quick-128x128", base + "llvmpipe-osmesa/quick-128x128",
                                       base + "softpipe-osmesa/quick-128x128", "--format", "json"},
                                      {}, 60);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  nlohmann::json fresh = nlohmann::json::parse(r.out);
  nlohmann::json committed = readJson(base + "matrix/quick-128x128/matrix.json");
  for (const char* key : {"reference", "configs", "agreement", "findings", "notes"})
    EXPECT_EQ(fresh[key], committed[key]) << key;
  ASSERT_EQ(fresh["renderers"].size(), 3u);
  for (std::size_t i = 0; i < 3; ++i) {
    fresh["renderers"][i].erase("dir");  // committed from the repository's root: relative there
    committed["renderers"][i].erase("dir");
  }
  EXPECT_EQ(fresh["renderers"], committed["renderers"]);
  EXPECT_EQ(fresh["renderers"][2]["timing_source"], "gpu-query");
}

}  // namespace texbench::testing
