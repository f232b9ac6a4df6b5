// `texbench compile` end to end on Intel's real compilers (iris, crocus) started by Mesa's
// drm-shim: relief compiled for tgl and what the compiler reported checked (the uniform form keeps
// its loops, the unrolled form has none, a const bound gives the unrolled program), the same
// compile.csv byte for byte twice, the compile gate, the compile-only stacks in `info`, and every
// refusal. Where scripts/drm-shim could not build the shim, each test is skipped with its reason.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <signal.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <thread>

#include "run_command.hpp"
#include "support/scratch_dir.hpp"

namespace texbench::testing {
namespace {

namespace fs = std::filesystem;

class Compile : public ScratchDir {
 protected:
  void SetUp() override {
    ScratchDir::SetUp();
    std::string why;
    if (shimLibrary(why).empty()) GTEST_SKIP() << "no drm-shim: " << why;
  }
  // Relief's three forms for one target into DIR.
  CommandResult compileRelief(const std::string& dir, const std::string& targets = "tgl") {
    return compileExe({"compile", "--suite", "quick", "--filter", "^relief", "--targets", targets, "--out", dir, "--quiet"},
                       {}, 120);
  }
  // compile.csv's rows as maps from column to value.
  std::vector<std::map<std::string, std::string>> rows(const std::string& dir) {
    const auto csv = readCsv(dir + "/compile.csv");
    std::vector<std::map<std::string, std::string>> out;
    for (std::size_t i = 1; i < csv.size(); ++i) {
      std::map<std::string, std::string> row;
      for (std::size_t c = 0; c < csv[0].size() && c < csv[i].size(); ++c) row[csv[0][c]] = csv[i][c];
      out.push_back(row);
    }
    return out;
  }
};

const std::map<std::string, std::string>* fragment8(const std::vector<std::map<std::string, std::string>>& rows,
                                                     const std::string& form) {
  for (const auto& r : rows)
    if (r.at("form") == form && r.at("stage") == "fragment" && r.at("simd") == "8") return &r;
  return nullptr;
}

TEST_F(Compile, ReliefForTglAsTheCompilerReportedIt) {
  const CommandResult r = compileRelief(path("a"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto all = rows(path("a"));
  ASSERT_FALSE(all.empty());
  for (const auto& row : all) {
    EXPECT_EQ(row.at("target"), "tgl");
    EXPECT_EQ(row.at("technique"), "relief");
    EXPECT_NE(row.at("status"), "failed") << row.at("note");
  }
  const auto* uniform = fragment8(all, "uniform");
  const auto* unrolled = fragment8(all, "unrolled");
  const auto* constant = fragment8(all, "const");
  ASSERT_TRUE(uniform && unrolled && constant);
  EXPECT_GE(std::stoi(uniform->at("loops")), 1) << "the uniform-bound march keeps its loops";
  EXPECT_EQ(unrolled->at("loops"), "0");
  EXPECT_GT(std::stoi(unrolled->at("instructions")), std::stoi(uniform->at("instructions")));
  // A const bound of 10+5 steps is unrolled by the compiler: the same program.
  for (const char* stat : {"instructions", "loops", "cycles", "spills", "sends"}) EXPECT_EQ(constant->at(stat), unrolled->at(stat)) << stat;
  // The vertex stage and every fragment width are there, compiled or dropped with a reason.
  int widths = 0;
  for (const auto& row : all)
    if (row.at("form") == "uniform" && row.at("stage") == "fragment") {
      ++widths;
      if (row.at("status") == "dropped") EXPECT_FALSE(row.at("note").empty());
    }
  EXPECT_EQ(widths, 3);
  const nlohmann::json meta = readJson(path("a") + "/meta.json");
  EXPECT_EQ(meta["kind"], "compile");
  ASSERT_EQ(meta["targets"].size(), 1u);
  EXPECT_EQ(meta["targets"][0]["target"], "tgl");
  EXPECT_EQ(meta["targets"][0]["pci_id"], "0x9a49");
  EXPECT_NE(meta["targets"][0]["renderer"].get<std::string>().find("TGL"), std::string::npos);
  EXPECT_FALSE(meta["mesa_version"].get<std::string>().empty());
  EXPECT_TRUE(fs::exists(path("a") + "/compile.json"));
}

// A technique from a folder goes to Intel's compilers like a built-in: the example's four forms for
// tgl, its uniform form keeping the loop the macros wrote, the unrolled one without, and the
// folder's version recorded.
TEST_F(Compile, TheExampleFolderForTgl) {
  const std::string example = std::string(TEXBENCH_SOURCE_DIR) + "/examples/pom-layers";
  const CommandResult r = compileExe({"compile", "--techniques", example, "--filter", "^pom-layers:", "--targets", "tgl",
                                      "--out", path("c"), "--quiet"},
                                     {}, 240);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto all = rows(path("c"));
  std::set<std::string> forms;
  for (const auto& row : all) {
    EXPECT_EQ(row.at("technique"), "pom-layers");
    EXPECT_NE(row.at("status"), "failed") << row.at("note");
    forms.insert(row.at("form"));
  }
  EXPECT_EQ(forms, (std::set<std::string>{"dynamic", "uniform", "const", "unrolled"}));
  const auto* uniform = fragment8(all, "uniform");
  const auto* unrolled = fragment8(all, "unrolled");
  ASSERT_TRUE(uniform && unrolled);
  EXPECT_GE(std::stoi(uniform->at("loops")), 1);
  EXPECT_EQ(unrolled->at("loops"), "0");
  const nlohmann::json meta = readJson(path("c") + "/meta.json");
  EXPECT_EQ(meta["techniques"]["pom-layers"]["folder"], example);
}

TEST_F(Compile, TheSameTreeAndArgumentsGiveTheSameBytes) {
  ASSERT_EQ(compileRelief(path("a"), "tgl,hsw").exit_code, 0);
  ASSERT_EQ(compileRelief(path("b"), "tgl,hsw").exit_code, 0);
  const std::string a = slurp(path("a") + "/compile.csv");
  EXPECT_FALSE(a.empty());
  EXPECT_EQ(a, slurp(path("b") + "/compile.csv"));
}

TEST_F(Compile, TheGatePassesIdenticalRunsAndFailsARiseInCycles) {
  ASSERT_EQ(compileRelief(path("a")).exit_code, 0);
  const CommandResult same = compileExe({"compare", path("a"), path("a")});
  EXPECT_EQ(same.exit_code, 0) << same.err;
  EXPECT_NE(same.out.find("total cycles in shared programs"), std::string::npos) << same.out;
  // The current run's uniform SIMD8 program made 2% slower by hand, as a shader change would.
  fs::copy(path("a"), path("b"), fs::copy_options::recursive);
  const auto csv = readCsv(path("b") + "/compile.csv");
  std::ostringstream edited;
  std::string text = slurp(path("b") + "/compile.csv");
  const auto base_rows = rows(path("a"));
  const auto* uniform = fragment8(base_rows, "uniform");
  ASSERT_TRUE(uniform);
  const std::string cycles = uniform->at("cycles");
  const std::string slower = std::to_string(std::stoll(cycles) * 102 / 100);
  const std::string needle = ",fragment,8," + uniform->at("instructions") + "," + uniform->at("loops") + "," + cycles + ",";
  const std::size_t at = text.find(needle);
  ASSERT_NE(at, std::string::npos);
  text.replace(at, needle.size(), ",fragment,8," + uniform->at("instructions") + "," + uniform->at("loops") + "," + slower + ",");
  write("b/compile.csv", text);
  const CommandResult hurt = compileExe({"compare", path("a"), path("b"), "--format", "json"});
  EXPECT_EQ(hurt.exit_code, 1) << hurt.err;
  const nlohmann::json j = nlohmann::json::parse(hurt.out);
  EXPECT_EQ(j["hurt"], 1);
  EXPECT_EQ(j["failed"], true);
  // Within a 3% threshold it is no longer a failure.
  EXPECT_EQ(compileExe({"compare", path("a"), path("b"), "--threshold", "3"}).exit_code, 0);
  const CommandResult md = compileExe({"compare", path("a"), path("b"), "--format", "markdown"});
  EXPECT_NE(md.out.find("### Compile gate: **failed**"), std::string::npos) << md.out;
}

TEST_F(Compile, RefusesToCompareACompileRunWithATimingRunOrOtherTargets) {
  ASSERT_EQ(compileRelief(path("a")).exit_code, 0);
  expectUsageError(compileExe({"compare", path("a"), TEXBENCH_RUN_FIXTURE}), "a compile run (compile.csv)");
  ASSERT_EQ(compileRelief(path("b"), "hsw").exit_code, 0);
  expectUsageError(compileExe({"compare", path("a"), path("b")}), "different targets");
}

TEST_F(Compile, ClaimsOnACompileRun) {
  ASSERT_EQ(compileRelief(path("a")).exit_code, 0);
  const CommandResult r = compileExe({"claims", path("a"), "--format", "json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j["claims"].size(), 4u);
  EXPECT_EQ(j["claims"][0]["verdict"], "does not hold");  // the uniform loop is the smaller program
  EXPECT_EQ(j["claims"][2]["verdict"], "holds");          // const at 10+5 is unrolled
}

TEST_F(Compile, InfoDescribesACompileOnlyStack) {
  const CommandResult r = compileExe({"info", "--target", "dg2", "--json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["target"], "dg2");
  EXPECT_EQ(j["compile_only"], true);
  EXPECT_EQ(j["driver"], "iris");
  EXPECT_NE(j["renderer"].get<std::string>().find("DG2"), std::string::npos);
  EXPECT_EQ(j["pci_id"], "0x5690");
  EXPECT_EQ(j["context_version"], "4.6");
  const CommandResult ivb = compileExe({"info", "--target", "ivb", "--json"});
  ASSERT_EQ(ivb.exit_code, 0) << ivb.err;
  EXPECT_EQ(nlohmann::json::parse(ivb.out)["context_version"], "4.2");
}

TEST_F(Compile, InfoAllListsEveryTargetAsACompileOnlyStack) {
  const CommandResult r = compileExe({"info", "--all", "--json"}, {}, 180);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::vector<std::string> targets;
  std::set<std::string> vendors;
  const nlohmann::json doc = nlohmann::json::parse(r.out);
  for (const auto& s : doc["stacks"])
    if (s.value("compile_only", false)) {
      const std::string target = s["target"];
      EXPECT_EQ(s["flags"], "--target " + target);
      // This machine has no GPU of its own: `device` is listed with the reason, every other answers.
      // The mobile targets answer where scripts/drm-shim --mobile built their drivers, and say so
      // where it did not.
      static const std::set<std::string> kMobileNames{"a307", "a420", "a530", "a618", "a630", "a660",
                                                      "t860", "g72",  "g52",  "g57",  "v3d42"};
      const bool mobile = kMobileNames.count(target) > 0;
      if (target != "device" && (!mobile || s.value("available", false))) {
        EXPECT_TRUE(s.value("available", false)) << s.dump();
        vendors.insert(s.value("gpu_vendor", ""));
      } else if (mobile) {
        EXPECT_NE(s.value("reason", "").find("--mobile"), std::string::npos) << s.dump();
      }
      targets.push_back(target);
    }
  EXPECT_EQ(targets, (std::vector<std::string>{"ivb", "hsw", "bdw", "skl", "icl", "tgl", "dg2", "g80", "gt215", "gf100",
                                               "gk104", "gk110", "gm107", "gm204", "gp104", "gv100", "tu102", "tahiti",
                                               "bonaire", "polaris10", "vega10", "navi10", "navi21", "gfx1100", "anv-hsw",
                                               "anv-skl", "anv-tgl", "anv-dg2", "a307", "a420", "a530", "a618",
                                               "a630", "a660", "t860", "g72", "g52", "g57", "v3d42", "device"}));
  for (const char* v : {"intel", "nvidia", "amd"}) EXPECT_TRUE(vendors.count(v)) << v;
  EXPECT_TRUE(vendors.size() == 3 || vendors.size() == 6) << vendors.size();  // with the mobile makers, or none of them
}

// Every maker's compiler on relief's three forms: NVIDIA's (nouveau, Tesla to Turing), AMD's (RADV,
// GCN 1 to RDNA 3), Intel's through GL and through Vulkan; the same bytes twice; the uniform-bound
// loop the smaller program on every target, and the claims saying so per vendor.
TEST_F(Compile, EveryVendorsCompilerOnReliefTheSameBytesTwice) {
  ASSERT_EQ(compileRelief(path("a"), "desktop").exit_code, 0);  // the mobile makers': test_mobile.cpp
  ASSERT_EQ(compileRelief(path("b"), "desktop").exit_code, 0);
  const std::string a = slurp(path("a") + "/compile.csv");
  EXPECT_EQ(a, slurp(path("b") + "/compile.csv"));
  std::map<std::string, std::map<std::string, int>> smallest;  // target -> form -> fragment instructions
  std::map<std::string, std::string> vendor;
  for (const auto& row : rows(path("a"))) {
    EXPECT_NE(row.at("status"), "failed") << row.at("target") << ": " << row.at("note");
    if (row.at("stage") != "fragment" || row.at("status") != "ok") continue;
    vendor[row.at("target")] = row.at("vendor");
    const int inst = std::stoi(row.at("instructions"));
    int& have = smallest[row.at("target")][row.at("form")];
    have = have == 0 ? inst : std::min(have, inst);  // the narrowest program is the smallest
    if (row.at("vendor") == "amd") {
      EXPECT_FALSE(row.at("throughput").empty());
      EXPECT_FALSE(row.at("occupancy").empty());
      EXPECT_FALSE(row.at("registers").empty());
    }
    if (row.at("vendor") == "nvidia") EXPECT_FALSE(row.at("registers").empty());
  }
  EXPECT_EQ(smallest.size(), 28u);
  for (const auto& [target, forms] : smallest) {
    ASSERT_TRUE(forms.count("uniform") && forms.count("unrolled")) << target;
    EXPECT_LT(forms.at("uniform"), forms.at("unrolled")) << target;
  }
  const nlohmann::json compiled = readJson(path("a") + "/compile.json");
  bool verbatim = false;
  for (const auto& row : compiled["rows"])
    if (row.value("vendor", "") == "amd" && row.contains("compiler_stats"))
      verbatim = verbatim || row["compiler_stats"].contains("Inverse Throughput");
  EXPECT_TRUE(verbatim) << "RADV's own statistics kept in compile.json";
  const CommandResult claims = compileExe({"claims", path("a"), "--format", "json"});
  ASSERT_EQ(claims.exit_code, 0) << claims.err;
  std::set<std::string> smaller_on;
  const nlohmann::json judged = nlohmann::json::parse(claims.out);
  for (const auto& c : judged["claims"])
    if (c["question"] == "a uniform-bound loop costs more instructions than the unrolled form") {
      EXPECT_EQ(c["verdict"], "does not hold") << c.dump();
      smaller_on.insert(c["vendor"].get<std::string>());
    }
  EXPECT_EQ(smaller_on, (std::set<std::string>{"intel", "nvidia", "amd"}));
}

// The compile gate on a real shader change, for every maker: relief's fragment shader given 48
// more sines in a --shaders copy (18 moved Intel's estimate for the uniform form by 0.99%, under
// the gate's 1%: the estimate counts the march's texture latency ten times over). Each vendor's own figure (Intel's cycles, AMD's throughput,
// NVIDIA's instructions) rises on relief's programs and on no other technique's.
TEST_F(Compile, TheGateFlagsAReliefChangeOnEveryVendorAndNothingElse) {
  EXPECT_EQ(reliefChangeHurtOn(path("gate"), {"compile", "--suite", "quick", "--filter", "^(relief|pom|steep):",
                                              "--targets", "tgl,tu102,g80,navi21,tahiti,anv-tgl", "--quiet"}),
            (std::set<std::string>{"tgl", "tu102", "g80", "navi21", "tahiti", "anv-tgl"}));
}

TEST_F(Compile, RunAbAndRenderRefuseACompileOnlyStack) {
  expectUsageError(compileExe({"run", "--target", "tgl", "--out", path("r")}), "compile-only");
  expectUsageError(compileExe({"render", "--technique", "relief", "--target", "tgl", "--out", path("x.png")}), "compile-only");
  expectUsageError(compileExe({"ab", "--base-exe", TEXBENCH_COMPILE_BINARY, "--target", "tgl", "--out", path("ab")}), "compile-only");
  EXPECT_FALSE(fs::exists(path("r")));
}

TEST_F(Compile, BadTargetsAndAMissingShimAreRefused) {
  expectUsageError(compileExe({"compile", "--targets", "tgl,xe9", "--out", path("a")}), "ivb hsw bdw skl icl tgl dg2");
  expectUsageError(compileExe({"info", "--target", "r600", "--json"}), "unknown compile target");
  expectUsageError(compileExe({"compile", "--targets", "tgl", "--out", path("b")}, {{"TEXBENCH_DRM_SHIM", path("none.so")}}),
                   "scripts/drm-shim");
  EXPECT_FALSE(fs::exists(path("b")));
  // This machine's own GPU: none here, so `device` is refused naming what Vulkan lists (on a
  // machine with a GPU it compiles).
  const CommandResult device = compileExe({"compile", "--filter", "^relief:form=uniform", "--targets", "device",
                                           "--out", path("d"), "--quiet"});
  if (device.exit_code != 0) {
    expectUsageError(device, "no Vulkan device that is a GPU");
    EXPECT_FALSE(fs::exists(path("d")));
  }
  expectUsageError(compileExe({"compile", "--targets-from", path("none"), "--out", path("e")}), "not a compile run");
}

// The gate's two sides: the current build compiles what the base compiled, read from its meta.json.
TEST_F(Compile, TargetsFromAnotherCompileRun) {
  ASSERT_EQ(compileRelief(path("a"), "tgl,tu102,navi21").exit_code, 0);
  const CommandResult r = compileExe({"compile", "--suite", "quick", "--filter", "^relief", "--targets-from", path("a"),
                                      "--out", path("b"), "--quiet"}, {}, 120);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(slurp(path("a") + "/compile.csv"), slurp(path("b") + "/compile.csv"));
  EXPECT_EQ(compileExe({"compare", path("a"), path("b")}).exit_code, 0);
}

TEST_F(Compile, ADeviceThatExecutesNothingIsAnErrorNotAHang) {
  // render with the shim preloaded by hand: its work-count query never gets a result.
  std::string why;
  const CommandResult r = compileExe({"render", "--technique", "relief", "--size", "64x64", "--out", path("x.png")},
                                      {{"LD_PRELOAD", shimLibrary(why)},
                                       {"INTEL_STUB_GPU_PLATFORM", "tgl"},
                                       {"MESA_SHADER_CACHE_DISABLE", "true"}},
                                      60);
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_NE(r.err.find("GL_SAMPLES_PASSED query had no result"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("TGL"), std::string::npos) << r.err;
}

// Issue 47: SIGINT part-way through a compile left a meta.json without `status`, taken whole by
// every reader, and the running target's reason was the shim's last stderr line ("Unknown
// drm_i915_query_item id=5 (stopped by a signal ...)"). Now: exit 130, "interrupted", the
// running target "stopped by a signal", the one not started "not started: ...", and the
// directory refused where a whole compile run is needed.
TEST_F(Compile, ASignalPartWayLeavesTheDirectoryInterruptedWithCleanReasons) {
  const std::string dir = path("k");
  const int pid = spawnTexbench({"compile", "--suite", "quick", "--targets", "dg2,tgl", "--jobs", "1", "--out", dir,
                                 "--quiet"},
                                {}, path("k.err"), TEXBENCH_COMPILE_BINARY);
  // dg2's child has started (its log is there, the shim's lines in it): stop the compile.
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (std::chrono::steady_clock::now() < deadline && slurp(dir + "/.work/dg2.log").empty())
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  ASSERT_FALSE(slurp(dir + "/.work/dg2.log").empty()) << "dg2's child never started";
  kill(pid, SIGINT);
  EXPECT_EQ(waitTexbench(pid, 60), 130) << slurp(path("k.err"));
  const nlohmann::json meta = readJson(dir + "/meta.json");
  EXPECT_EQ(meta.value("status", ""), "interrupted") << meta.dump();
  ASSERT_EQ(meta["targets"].size(), 2u);
  EXPECT_EQ(meta["targets"][0]["target"], "dg2");
  EXPECT_EQ(meta["targets"][0]["ok"], false);
  EXPECT_EQ(meta["targets"][0]["reason"], "stopped by a signal") << "not the shim's stderr";
  EXPECT_EQ(meta["targets"][1]["target"], "tgl");
  EXPECT_EQ(meta["targets"][1]["reason"], "not started: stopped by a signal");
  // Not a whole compile run to any reader.
  const CommandResult again = compileExe({"compile", "--targets-from", dir, "--out", path("again"), "--list"});
  EXPECT_EQ(again.exit_code, 2) << again.err;
  EXPECT_NE(again.err.find("interrupted"), std::string::npos) << again.err;
  EXPECT_EQ(compileExe({"claims", dir}).exit_code, 2);
}

// A size the target's driver cannot draw (below the bound every command shares): the target
// fails once, with the driver's limit, not config by config.
TEST_F(Compile, ASizeTheTargetsDriverCannotDrawFailsTheTargetOnce) {
  const CommandResult r = compileExe({"compile", "--suite", "quick", "--filter", "^phong", "--targets", "tgl",
                                      "--size", "20000x20000", "--out", path("big"), "--quiet"},
                                     {}, 120);
  EXPECT_EQ(r.exit_code, 1) << r.err;
  const nlohmann::json meta = readJson(path("big/meta.json"));
  EXPECT_EQ(meta["targets"][0]["ok"], false);
  EXPECT_NE(meta["targets"][0]["reason"].get<std::string>().find("GL_MAX_RENDERBUFFER_SIZE"), std::string::npos)
      << meta["targets"][0]["reason"];
  EXPECT_EQ(readCsv(path("big/compile.csv")).size(), 1u) << "no failed row per config";
}

// Flags refused (or taken) where they are read, before any target starts: no shim needed.
TEST(CompileFlags, AnOutOfRangeSizeIsExitTwoAndJobsZeroIsOneACore) {
  const std::string out = ::testing::TempDir() + "texbench-compile-size";
  expectUsageError(compileExe({"compile", "--targets", "tgl", "--size", "99999x99999", "--out", out}),
                   "--size '99999x99999' is above 32768 pixels a side");
  EXPECT_FALSE(fs::exists(out));
  // run and render read --size with the same parser and bound.
  expectUsageError(runTexbench({"run", "--size", "99999x99999", "--list"}), "--size '99999x99999' is above 32768");
  expectUsageError(runTexbench({"render", "--technique", "phong", "--size", "40000x16", "--out", out + ".png"}),
                   "--size '40000x16' is above 32768");
  // --jobs: 0 (one a core) and 64 taken, 65 refused, as compile.md says.
  EXPECT_EQ(compileExe({"compile", "--jobs", "0", "--list"}).exit_code, 0);
  EXPECT_EQ(compileExe({"compile", "--jobs", "64", "--list"}).exit_code, 0);
  expectUsageError(compileExe({"compile", "--jobs", "65", "--list"}), "--jobs 65 is not in 0..64");
}

}  // namespace
}  // namespace texbench::testing
