// The phones' and boards' GPUs end to end (issue 48): the GL ES path measuring real frames on
// llvmpipe's GL ES 3.2, and `texbench compile` on the mobile drivers scripts/drm-shim --mobile
// builds (Adreno through freedreno and turnip, Mali through panfrost, VideoCore VI through v3d):
// every quick config the API level allows compiled on each target, the same bytes twice, the
// binning programs as their own stage, the gate on a relief change flagging relief alone on each,
// and turnip on the shim as the `device` target (the real-GPU path). Where the mobile drivers
// were not built, the compile tests skip naming the reason.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <map>
#include <set>

#include "run_command.hpp"
#include "support/scratch_dir.hpp"

namespace texbench::testing {
namespace {

namespace fs = std::filesystem;

using MobileRow = std::map<std::string, std::string>;

std::vector<MobileRow> mobileCsvRows(const std::string& file) {
  const auto csv = readCsv(file);
  std::vector<MobileRow> out;
  for (std::size_t i = 1; i < csv.size(); ++i) {
    MobileRow row;
    for (std::size_t c = 0; c < csv[0].size() && c < csv[i].size(); ++c) row[csv[0][c]] = csv[i][c];
    out.push_back(row);
  }
  return out;
}

class GlesRun : public ScratchDir {};

TEST_F(GlesRun, MeasuresFramesOnLlvmpipesGlEs) {
  const CommandResult r = runTexbench({"run", "--api", "gles", "--suite", "quick", "--filter", "^(phong|relief|pom):",
                                       "--min-time", "0.1", "--max-time", "0.3", "--quiet", "--out", path("es")},
                                      {}, 180);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json meta = readJson(path("es/meta.json"));
  EXPECT_EQ(meta["stack"]["api"], "gles");
  EXPECT_NE(meta["version"].get<std::string>().find("OpenGL ES 3"), std::string::npos) << meta["version"];
  EXPECT_NE(meta["stack"]["flags"].get<std::string>().find("--api gles"), std::string::npos);
  EXPECT_EQ(meta["timing_source"], "cpu-wall");  // GL ES has no GL_TIME_ELAPSED
  const std::vector<MobileRow> rows = mobileCsvRows(path("es/results.csv"));
  ASSERT_EQ(rows.size(), 8u);  // the quick suite's phong, relief's three forms and pom's four
  for (const MobileRow& row : rows) {
    EXPECT_EQ(row.at("status"), "ok") << row.at("name") << ": " << row.at("error");
    EXPECT_GT(std::stod(row.at("median_ms")), 0) << row.at("name");
    EXPECT_EQ(row.at("work_source"), "none") << row.at("name");  // GL ES counts no samples
  }
  // The same frames as desktop GL's: phong's and relief's three forms bit for bit (measured over
  // the quick suite: 21 of 27 configs identical, the others within 1 of 255 on a few pixels).
  const CommandResult d = runTexbench({"run", "--suite", "quick", "--filter", "^(phong|relief):", "--min-time", "0.1",
                                       "--max-time", "0.3", "--quiet", "--out", path("gl")},
                                      {}, 180);
  ASSERT_EQ(d.exit_code, 0) << d.err;
  std::map<std::string, std::string> desktop;
  for (const MobileRow& row : mobileCsvRows(path("gl/results.csv"))) desktop[row.at("name")] = row.at("image_hash");
  ASSERT_EQ(desktop.size(), 4u);
  for (const MobileRow& row : rows)
    if (desktop.count(row.at("name"))) EXPECT_EQ(row.at("image_hash"), desktop[row.at("name")]) << row.at("name");
}

TEST_F(GlesRun, OsmesaHasNoGlEsAndAnUnknownApiIsRefused) {
  CommandResult r = runTexbench({"run", "--api", "gles", "--backend", "osmesa", "--out", path("x")});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--api gles needs --backend egl"), std::string::npos) << r.err;
  r = runTexbench({"run", "--api", "vulkan", "--out", path("x")});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("unknown --api 'vulkan'"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(path("x/results.csv")));
}

TEST_F(GlesRun, ShadersWritesEachDialectAndRefusesAnother) {
  CommandResult r = runTexbench({"shaders", "--dialect", "es300", "--technique", "relief", "--out", path("es")});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string frag = slurp(path("es/relief.uniform.pass0.frag"));
  EXPECT_EQ(frag.rfind("#version 300 es\nprecision highp float;\n", 0), 0u) << frag.substr(0, 80);
  EXPECT_NE(frag.find("#define TEXBENCH_GLES 1"), std::string::npos);
  r = runTexbench({"shaders", "--dialect", "es310", "--technique", "tess-displacement", "--out", path("tess")});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const auto& e : fs::directory_iterator(path("tess")))  // a tessellated pass is GLSL ES 3.20, every stage
    EXPECT_EQ(slurp(e.path().string()).rfind("#version 320 es\n", 0), 0u) << e.path();
  r = runTexbench({"shaders", "--dialect", "es200", "--out", path("bad")});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("unknown --dialect 'es200'; use desktop, es310 or es300"), std::string::npos) << r.err;
}

TEST_F(GlesRun, InfoSaysTheContextIsGlEs) {
  const CommandResult r = runTexbench({"info", "--api", "gles", "--json"}, {}, 120);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["api"], "gles");
  EXPECT_EQ(j["profile"], "es");
  EXPECT_NE(j["glsl_version"].get<std::string>().find("GLSL ES"), std::string::npos);
}

// The mobile drivers' folder beside the desktop shims, or "" with the reason.
std::string mobileDir(std::string& why) {
  const std::string shim = shimLibrary(why);
  if (shim.empty()) return "";
  const fs::path dir = fs::path(shim).parent_path() / "mobile";
  if (fs::exists(dir / "mobile.json")) return dir.string();
  const fs::path reason = fs::path(shim).parent_path() / "mobile-unavailable.txt";
  why = fs::exists(reason) ? slurp(reason.string()) : "not built: scripts/drm-shim --mobile builds them";
  return "";
}

class MobileCompile : public ScratchDir {
 protected:
  void SetUp() override {
    ScratchDir::SetUp();
    std::string why;
    mobile_ = mobileDir(why);
    if (mobile_.empty()) GTEST_SKIP() << "no mobile drivers: " << why;
  }
  std::string mobile_;
};

const std::set<std::string> kMobileTargets{"a307", "a420", "a530", "a618", "a630", "a660", "t860", "g72", "g52", "g57", "v3d42"};

TEST_F(MobileCompile, TheQuickSuiteOnEveryMobileTargetTheSameBytesTwice) {
  for (const char* out : {"a", "b"}) {
    const CommandResult r = compileExe({"compile", "--suite", "quick", "--targets", "mobile", "--quiet", "--out", path(out)}, {}, 300);
    ASSERT_EQ(r.exit_code, 0) << r.err;
  }
  EXPECT_EQ(slurp(path("a/compile.csv")), slurp(path("b/compile.csv")));
  const std::vector<MobileRow> rows = mobileCsvRows(path("a/compile.csv"));
  std::map<std::string, std::set<std::string>> compiled;  // target -> configs with an ok row
  std::map<std::string, std::set<std::string>> stages;    // target -> stages reported
  for (const MobileRow& r : rows) {
    ASSERT_TRUE(kMobileTargets.count(r.at("target"))) << r.at("target");
    const std::string& t = r.at("target");
    const std::string vendor = t[0] == 'a' ? "qualcomm" : t == "v3d42" ? "broadcom" : "arm";
    EXPECT_EQ(r.at("vendor"), vendor) << t;
    if (r.at("status") == "ok") {
      compiled[t].insert(r.at("name"));
      stages[t].insert(r.at("stage"));
      EXPECT_FALSE(r.at("instructions").empty()) << t << " " << r.at("name");
    } else if (r.at("status") == "skipped") {
      // What the API level cannot run is a row that says so: tessellation below GL ES 3.2, and
      // null, which draws nothing.
      const bool tess = r.at("technique") == "tess-displacement";
      EXPECT_TRUE(tess || r.at("technique") == "null") << t << " " << r.at("name") << ": " << r.at("note");
      if (tess) EXPECT_NE(r.at("note").find("GL ES has from 3.2"), std::string::npos) << r.at("note");
    } else {
      ADD_FAILURE() << t << " " << r.at("name") << " " << r.at("stage") << ": " << r.at("status") << " " << r.at("note");
    }
  }
  ASSERT_EQ(compiled.size(), kMobileTargets.size());
  for (const auto& [t, names] : compiled) {
    // 27 quick configs less null; less tess-displacement where GL ES is below 3.2 (turnip has it).
    const bool vulkan = t == "a618" || t == "a630" || t == "a660";
    EXPECT_EQ(names.size(), vulkan ? 26u : 25u) << t;
    EXPECT_TRUE(names.count("relief:form=unrolled:view=45")) << t;
    // A tiler's binning program is a stage of its own; Midgard (t860) has no IDVS and none.
    EXPECT_EQ(stages[t].count("binning"), t == "t860" ? 0u : 1u) << t;
  }
}

// The compile gate on a real shader change on every mobile maker's compiler: relief's fragment
// shader given 16 more sines in a --shaders copy, as the desktop test does; each maker's figure
// (Arm's and Broadcom's cycles, Qualcomm's instructions) rises on relief and nowhere else.
TEST_F(MobileCompile, TheGateFlagsAReliefChangeOnEveryMobileTargetAndNothingElse) {
  EXPECT_EQ(reliefChangeHurtOn(path("gate"), {"compile", "--suite", "quick", "--filter", "^(relief|pom|steep|phong):",
                                              "--targets", "mobile", "--quiet"}),
            kMobileTargets);
}

// The `device` target reads the machine's own Vulkan driver; here turnip on the shim stands in
// for a phone's GPU: its binning program is the binning stage, not a second vertex row (which
// compile used to refuse as a row written twice), and the maker is named from its vendor id.
TEST_F(MobileCompile, TurnipOnTheShimAsTheDeviceTarget) {
  const std::map<std::string, std::string> env{{"LD_PRELOAD", mobile_ + "/libfreedreno_noop_drm_shim.so"},
                                               {"FD_GPU_ID", "630"},
                                               {"VK_ICD_FILENAMES", mobile_ + "/vulkan/freedreno_icd.json"}};
  const CommandResult r = compileExe({"compile", "--suite", "quick", "--filter", "^relief:", "--targets", "device",
                                      "--quiet", "--out", path("dev")},
                                     env, 120);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::vector<MobileRow> rows = mobileCsvRows(path("dev/compile.csv"));
  ASSERT_EQ(rows.size(), 9u);  // three forms x vertex, fragment, binning
  std::map<std::string, int> per_stage;
  for (const MobileRow& row : rows) {
    EXPECT_EQ(row.at("status"), "ok") << row.at("note");
    EXPECT_EQ(row.at("vendor"), "qualcomm");
    ++per_stage[row.at("stage")];
  }
  EXPECT_EQ(per_stage, (std::map<std::string, int>{{"binning", 3}, {"fragment", 3}, {"vertex", 3}}));
}

TEST_F(MobileCompile, VivanteIsRefusedWithWhatItsDriverOffers) {
  const CommandResult r = compileExe({"compile", "--targets", "vivante", "--out", path("v")});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("OpenGL ES 2.0 only"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(path("v/compile.csv")));
}

}  // namespace
}  // namespace texbench::testing
