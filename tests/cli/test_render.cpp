// `texbench render`, `texbench shaders` and `texbench list --techniques` end to end.
#include <gtest/gtest.h>

#include <cstdlib>

#include <nlohmann/json.hpp>

#include <filesystem>
#include <map>

#include "run_command.hpp"
#include "support/scratch_dir.hpp"

namespace texbench::testing {
using Render = ScratchDir;

TEST_F(Render, WritesTheFrameAndReportsTheProgram) {
  const std::string out = path("relief.png");
  const CommandResult r = runTexbench(
      {"render",   "--technique", "relief", "--steps", "12,4",      "--form",      "unrolled",
       "--shadow", "on",          "--view", "45",      "--texture", "four-shapes", "--texture-size",
       "64",       "--size",      "80x60",  "--out",   out,         "--json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["technique"], "relief");
  EXPECT_EQ(j["form"], "unrolled");
  EXPECT_EQ(j["linear_steps"], 12);
  EXPECT_EQ(j["binary_steps"], 4);
  EXPECT_EQ(j["shadow"], true);
  EXPECT_GT(j["compile_ms"].get<double>(), 0.0);
  EXPECT_EQ(j["source_hash"].get<std::string>().size(), 16u);
  ASSERT_TRUE(std::filesystem::exists(out));
  // The image is the size asked for: read its header through the inspect path.
  const CommandResult again = runTexbench({"inspect", "--texture", out, "--texture-size", "8", "--json"});
  ASSERT_EQ(again.exit_code, 0) << again.err;
  EXPECT_EQ(nlohmann::json::parse(again.out)["texture"]["width"], 80);
}

TEST_F(Render, FidelityAgainstTheHeightFieldAsGeometry) {
  const auto fidelity = [&](const std::vector<std::string>& extra) {
    std::vector<std::string> args{"render", "--texture", "four-shapes", "--texture-size", "128", "--size",
                                  "128x128", "--fidelity", "--json", "--out", path("f.png")};
    args.insert(args.end(), extra.begin(), extra.end());
    // In the sanitizer build LeakSanitizer's exit-time tracer takes a SIGSEGV after relief at a
    // view of 60 ("Tracer caught signal 11": the tracer itself, not a leak report; as in
    // Info.DefaultBackendIsEgl), since issue 47's build: the leak check is off for this test's
    // fidelity renders alone, every other render test keeps it (a release build ignores it).
    const char* asan = std::getenv("ASAN_OPTIONS");
    const CommandResult r = runTexbench(args, {{"ASAN_OPTIONS", std::string(asan ? asan : "") + ":detect_leaks=0"}});
    EXPECT_EQ(r.exit_code, 0) << r.err;
    return nlohmann::json::parse(r.out);
  };
  // Relief at the 10 linear + 5 binary steps, head-on: 35 dB or more.
  const auto relief = fidelity({"--technique", "relief", "--steps", "10,5"});
  EXPECT_GE(relief["psnr_db"].get<double>(), 35.0);
  EXPECT_GT(relief["ssim"].get<double>(), 0.8);  // 0.89 at 128x128 here: shading differs in detail
  // More steps are no worse; fewer are worse; plain parallax falls off at a grazing view.
  const auto few = fidelity({"--technique", "relief", "--steps", "2,1", "--view", "60"});
  const auto many = fidelity({"--technique", "relief", "--steps", "64,8", "--view", "60"});
  EXPECT_LT(few["psnr_db"].get<double>(), many["psnr_db"].get<double>());
  const auto flat = fidelity({"--technique", "parallax", "--view", "0"});
  const auto grazing = fidelity({"--technique", "parallax", "--view", "75"});
  EXPECT_LT(grazing["psnr_db"].get<double>(), flat["psnr_db"].get<double>());
  // On a curved shape the reference is the shape itself displaced: displacement converges to it as
  // its mesh approaches a vertex per texel (the sphere's reference: tessellation 256 here).
  const auto coarse = fidelity({"--technique", "displacement", "--mesh", "sphere", "--tess", "16", "--view", "45"});
  const auto fine = fidelity({"--technique", "displacement", "--mesh", "sphere", "--tess", "128", "--view", "45"});
  EXPECT_LT(coarse["psnr_db"].get<double>() + 5, fine["psnr_db"].get<double>());
  const auto exact = fidelity({"--technique", "displacement", "--mesh", "sphere", "--tess", "256", "--view", "45"});
  EXPECT_EQ(exact["psnr_db"], "inf") << "the reference's own mesh is the reference";
  expectUsageError(runTexbench({"render", "--technique", "phong", "--fidelity", "--out", path("p.png")}),
                   "no height field");
  expectUsageError(runTexbench({"render", "--technique", "relief", "--mesh", "bunny", "--fidelity", "--out",
                                path("p.png")}),
                   "needs a built-in shape");
}

TEST_F(Render, CountStepsAndWorkPerFrame) {
  // Relief without its binary search (steps=N,0), steps counted, work reported.
  const CommandResult r = runTexbench({"render", "--technique", "relief", "--steps", "16,0", "--view", "45",
                                       "--size", "64x64", "--count-steps", "--json", "--out", path("r.png")});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["binary_steps"], 0);
  EXPECT_EQ(j["steps_budget"], "16/0/0");
  EXPECT_GT(j["steps_linear_mean"].get<double>(), 0.0);
  EXPECT_LE(j["steps_linear_p95"].get<double>(), 16.0);
  EXPECT_EQ(j["steps_binary_mean"].get<double>(), 0.0);
  EXPECT_EQ(j["samples_passed"], j["steps_pixels"]) << "counted over the covered pixels";
  EXPECT_GE(j["fragments"].get<long>(), j["samples_passed"].get<long>());
  EXPECT_GT(j["ns_per_fragment"].get<double>(), 0.0);
  // A technique without a march: a note, not a failure, and no step keys.
  const CommandResult p = runTexbench(
      {"render", "--technique", "phong", "--size", "32x32", "--count-steps", "--json", "--out", path("p.png")});
  ASSERT_EQ(p.exit_code, 0) << p.err;
  EXPECT_NE(p.err.find("note: --count-steps: phong marches no ray"), std::string::npos) << p.err;
  EXPECT_FALSE(nlohmann::json::parse(p.out).contains("steps_linear_mean"));
}

TEST_F(Render, BadParametersExitTwoWithOneLine) {
  const auto render = [&](std::vector<std::string> args) {
    args.insert(args.begin(), "render");
    args.push_back("--out");
    args.push_back(path("x.png"));
    return runTexbench(args);
  };
  expectUsageError(render({"--technique", "relief", "--steps", "0"}), "--steps 0 must be positive");
  expectUsageError(render({"--technique", "steep", "--steps", "16,0"}), "steep takes one step count");
  expectUsageError(render({"--technique", "relief", "--steps", "16,-2"}), "--steps -2 must be 0 or more");
  expectUsageError(render({"--technique", "relief", "--steps", "-4"}), "--steps");
  expectUsageError(render({"--technique", "relief", "--steps", "300"}), "outside relief's range 1..256");
  expectUsageError(render({"--technique", "relief", "--form", "dynamic"}), "relief has no form 'dynamic'");
  expectUsageError(render({"--technique", "relief", "--form", "sideways"}), "unknown form 'sideways'");
  expectUsageError(render({"--technique", "blinn"}), "unknown technique 'blinn'");
  expectUsageError(render({"--technique", "relief", "--scale", "3"}),
                   "scale 3 is outside relief's range 0..0.5");
  expectUsageError(render({"--technique", "cone", "--shadow", "on"}), "no self-shadowing");
  expectUsageError(render({"--technique", "relief", "--shadow", "maybe"}), "neither on nor off");
  expectUsageError(render({"--technique", "relief", "--view", "95"}), "--view");
  expectUsageError(render({"--technique", "relief", "--size", "0x10"}), "--size");
  expectUsageError(render({"--technique", "relief", "--param", "depth=2"}), "has no parameter 'depth'");
  expectUsageError(render({"--technique", "phong", "--steps", "8"}), "takes no --steps");
  expectUsageError(render({"--steps", "8"}), "--technique is required");
  EXPECT_FALSE(std::filesystem::exists(path("x.png"))) << "no output on bad input";
}

TEST_F(Render, OnAGl33DriverTessellationIsRefusedWithItsReasonAndTheRestRuns) {
  const std::map<std::string, std::string> gl33{{"MESA_GL_VERSION_OVERRIDE", "3.3"}};
  expectUsageError(runTexbench({"render", "--technique", "tess-displacement", "--out", path("t.png")}, gl33),
                   "tess-displacement needs GL 4.0; the context is 3.3");
  const CommandResult relief =
      runTexbench({"render", "--technique", "relief", "--size", "32x32", "--out", path("r.png")}, gl33);
  EXPECT_EQ(relief.exit_code, 0) << relief.err;
}

TEST_F(Render, ShadersWritesEveryProgramStage) {
  const CommandResult r = runTexbench({"shaders", "--technique", "emboss", "--out", path("glsl")});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const char* f :
       {"emboss.one-pass.pass0.vert", "emboss.one-pass.pass0.frag", "emboss.multi-pass.pass2.frag"})
    EXPECT_TRUE(std::filesystem::exists(dir_ / "glsl" / f)) << f;
}

TEST(ListTechniques, HoldsEveryTechniqueWithFormsAndParameters) {
  const CommandResult r = runTexbench({"list", "--techniques", "--json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out)["techniques"];
  // One technique per golden image (each technique's recipe adds one): no count written here.
  std::size_t goldens = 0;
  for (const auto& e : std::filesystem::directory_iterator(std::string(TEXBENCH_SOURCE_DIR) + "/tests/data/golden"))
    goldens += e.path().extension() == ".png" ? 1 : 0;
  ASSERT_EQ(j.size(), goldens);
  bool found = false;
  for (const auto& t : j) {
    if (t["name"] != "pom") continue;
    found = true;
    EXPECT_EQ(t["forms"], nlohmann::json::array({"dynamic", "uniform", "const", "unrolled"}));
    EXPECT_EQ(t["linear_steps"], 32);
    EXPECT_EQ(t["shadow"], true);
  }
  EXPECT_TRUE(found);
}

}  // namespace texbench::testing
