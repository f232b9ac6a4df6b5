// Issue 47's findings of an independent probe of the frontier and its readers, compile dirs and
// compile.json, and the flags, each as it was found and the class around it: before the issue
// each of these was read as whole, exited 0, or answered in a library's words. Each test names its
// finding's number (the history's are in test_history.cpp, the gate's in tests/scripts/test_gate.sh,
// scripts/plot's in tests/plots/test_plot.py, the signals' and the image module's in
// test_image_module.cpp and test_run_processes.cpp).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>

#include "run_command.hpp"
#include "support/scratch_dir.hpp"

namespace texbench::testing {
namespace {

namespace fs = std::filesystem;

const std::string kQuickCompileRun = std::string(TEXBENCH_SOURCE_DIR) + "/reports/baselines/compile/quick";

// A march over two budgets in its unrolled form (the step fit's ladder), parallax, and phong (no
// height field): small enough for the sanitizer build, every source of a frontier present.
constexpr const char* kProbeSuite =
    "steep:steps=4|8|16|32:form=unrolled:view=0\n"
    "parallax:view=0|30\n"
    "phong:view=0\n";

using ProbeTable = std::vector<std::vector<std::string>>;

std::string probeCell(const std::string& v) {
  if (v.find_first_of(",\"\n") == std::string::npos) return v;
  std::string q = "\"";
  for (const char c : v) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

void writeProbeTable(const std::string& path, const ProbeTable& t) {
  std::ofstream out(path, std::ios::binary);
  for (const auto& row : t) {
    for (std::size_t i = 0; i < row.size(); ++i) out << (i ? "," : "") << probeCell(row[i]);
    out << "\n";
  }
}

class HardeningFourth : public ScratchDir {
 protected:
  // A run of kProbeSuite with fidelity and step counts, measured briefly.
  std::string measuredRun(const std::string& name) {
    const std::string suite = write("f.suite", kProbeSuite);
    const std::string out = path(name);
    const CommandResult r = runTexbench({"run", "--suite", suite, "--out", out, "--size", "32x32", "--min-time", "0.01",
                                         "--max-time", "0.03", "--quiet", "--fidelity", "--count-steps"},
                                        {}, 300);
    EXPECT_EQ(r.exit_code, 0) << r.err;
    return out;
  }
  // A copy of `from` with one cell of `file` changed (row 1 is the first data row), or the
  // table edited by `edit`.
  std::string edited(const std::string& from, const std::string& name, const std::string& file,
                     const std::function<void(ProbeTable&)>& edit) {
    const std::string to = path(name);
    fs::remove_all(to);
    fs::copy(from, to, fs::copy_options::recursive);
    ProbeTable t = readCsv(to + "/" + file);
    edit(t);
    writeProbeTable(to + "/" + file, t);
    return to;
  }
  static std::function<void(ProbeTable&)> cell(const std::string& column, const std::string& value, std::size_t row = 1) {
    return [=](ProbeTable& t) { t.at(row).at(col(t[0], column)) = value; };
  }
  // The first data row whose `column` holds `value`.
  static std::size_t rowWhere(const ProbeTable& t, const std::string& column, const std::string& value) {
    for (std::size_t i = 1; i < t.size(); ++i)
      if (t[i][col(t[0], column)] == value) return i;
    ADD_FAILURE() << "no row with " << column << " " << value;
    return 1;
  }
};

TEST_F(HardeningFourth, F03F04AResultsCsvCellBeyondWhatItCanBeIsRefusedByFrontier) {
  const std::string run = measuredRun("r");
  const ProbeTable t = readCsv(run + "/results.csv");
  const std::size_t steep = rowWhere(t, "technique", "steep");
  struct Case {
    const char* name;
    std::function<void(ProbeTable&)> edit;
    const char* needle;
  };
  const std::vector<Case> cases = {
      {"psnr-neg", cell("psnr_db", "-5", steep), "not a PSNR"},
      {"psnr-999", cell("psnr_db", "999", steep), "not a PSNR"},
      {"psnr-1e308", cell("psnr_db", "1e308", steep), "not a PSNR"},
      {"ssim-2", cell("ssim", "2", steep), "not an SSIM"},
      {"view-400", cell("view", "400", steep), "not a view"},
      {"technique", cell("technique", "relief", steep), "not the technique config"},
      {"median-neg", cell("median_ms", "-1", steep), "median_ms"},
      {"median-0", cell("median_ms", "0", steep), "median_ms"},
      // Another suite's rows appended: more rows than the run had configs.
      {"another-suite",
       [](ProbeTable& t) {
         auto row = t[1];
         row[col(t[0], "name")] = "relief:steps=8:view=0";
         row[col(t[0], "technique")] = "relief";
         t.push_back(row);
       },
       "not one run's files"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.name);
    const std::string dir = edited(run, c.name, "results.csv", c.edit);
    expectUsageError(runTexbench({"frontier", dir, "--out", path(std::string("f-") + c.name)}), c.needle);
    EXPECT_FALSE(fs::exists(path(std::string("f-") + c.name))) << "nothing written";
  }
}

TEST_F(HardeningFourth, F03F10ClaimsRefusesAFrontierCsvPsnrBeyondRangeAndOneOfNoRows) {
  const std::string run = measuredRun("r");
  ASSERT_EQ(runTexbench({"frontier", run, "--out", path("f")}).exit_code, 0);
  ASSERT_EQ(runTexbench({"claims", path("f")}).exit_code, 0);
  // Any edit of frontier.csv is no longer the rows frontier.json was written with; a frontier
  // written before the fingerprint (tests/data/frontier/fixture) is still read, every cell checked.
  const auto unsealed = [&](const std::string& dir) {
    nlohmann::json doc = readJson(dir + "/frontier.json");
    doc.erase("frontier_csv_fnv1a");
    std::ofstream(dir + "/frontier.json") << doc.dump();
    return dir;
  };
  for (const char* v : {"-5", "1e308"}) {
    SCOPED_TRACE(v);
    const std::string dir = edited(path("f"), std::string("f") + v, "frontier.csv", cell("psnr_db", v));
    expectUsageError(runTexbench({"claims", dir}), "is not the frontier.csv");
    expectUsageError(runTexbench({"claims", unsealed(dir)}), "not a PSNR");
  }
  const std::string header = edited(path("f"), "header", "frontier.csv", [](ProbeTable& t) { t.resize(1); });
  expectUsageError(runTexbench({"claims", unsealed(header)}), "holds no rows");
}

TEST_F(HardeningFourth, F05ADamagedEstimateCsvIsRefusedByFrontier) {
  std::string why;
  if (shimLibrary(why).empty()) GTEST_SKIP() << "no drm-shim: " << why;
  const std::string run = measuredRun("r");
  const std::string suite = path("f.suite");
  const CommandResult compiled = compileExe(
      {"compile", "--suite", suite, "--targets", "tgl", "--steps-from", run, "--out", path("c"), "--quiet"}, {}, 300);
  ASSERT_EQ(compiled.exit_code, 0) << compiled.err;
  ASSERT_EQ(runTexbench({"frontier", run, path("c"), "--out", path("good")}).exit_code, 0);
  struct Case {
    const char* name;
    std::function<void(ProbeTable&)> edit;
    const char* needle;
  };
  const std::vector<Case> cases = {
      {"twice", [](ProbeTable& t) { t.push_back(t[1]); }, "again, first at line"},
      {"target", cell("target", "zzz"), "not one texbench compiles for"},
      {"vendor", cell("vendor", "amd"), "not the vendor of target tgl"},
      {"unit", cell("cost_unit", "furlongs"), "not intel's cost figure"},
      {"simd", cell("simd", "7"), "not a width"},
      {"config", cell("name", "steep:steps=99:form=unrolled:view=0"), "does not have"},
      {"cost", cell("est_cost_per_pixel", "-5"), "not a cost above 0"},
      {"header", [](ProbeTable& t) { t.resize(1); }, "holds no estimate"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.name);
    const std::string dir = edited(path("c"), std::string("c-") + c.name, "estimate.csv", c.edit);
    expectUsageError(runTexbench({"frontier", run, dir, "--out", path(std::string("f-") + c.name)}), c.needle);
  }
}

TEST_F(HardeningFourth, F06ACompileDirGivenAsTheRunIsNamedWithTheCall) {
  expectUsageError(runTexbench({"frontier", kQuickCompileRun}), "is a compile dir, not a run: give the run first");
  // The class: every reader of a run names another command's directory for what it is.
  const std::string frontier = std::string(TEXBENCH_SOURCE_DIR) + "/tests/data/frontier/fixture";
  expectUsageError(runTexbench({"history", "add", kQuickCompileRun, "--db", path("h.sqlite"), "--commit", "c1"}),
                   "is a compile dir, not a run directory");
  expectUsageError(runTexbench({"compare", frontier, frontier}), "is a frontier dir, not a run directory");
  expectUsageError(runTexbench({"check", "--kind", "run", frontier}), "is a frontier dir, not a run dir");
  // A run kept without samples.csv (the baselines' summaries) is whole to check, as to claims.
  const CommandResult kept = runTexbench({"check", std::string(TEXBENCH_SOURCE_DIR) + "/reports/baselines/llvmpipe-egl/quick-128x128"});
  EXPECT_EQ(kept.exit_code, 0) << kept.err;
}

TEST_F(HardeningFourth, F12F13AFrontierDirIsOneFrontierAndARewriteLeavesNothingStale) {
  const std::string run = measuredRun("r");
  const std::string f = path("f");
  ASSERT_EQ(runTexbench({"frontier", run, "--out", f}).exit_code, 0);
  // Another frontier's frontier.csv beside this frontier.json: the pair a rewrite stopped
  // between its renames would leave. No reader takes it.
  ASSERT_EQ(runTexbench({"frontier", run, "--out", path("g"), "--views", "30"}).exit_code, 0);
  const std::string mixed = path("mixed");
  fs::copy(f, mixed, fs::copy_options::recursive);
  fs::copy_file(path("g/frontier.csv"), mixed + "/frontier.csv", fs::copy_options::overwrite_existing);
  expectUsageError(runTexbench({"claims", mixed}), "is not the frontier.csv");
  expectUsageError(runTexbench({"check", mixed}), "is not the frontier.csv");
  // A killed writer's temporary and the old page: gone after the next write.
  write("f/frontier.csv.tmp99999", "half");
  fs::create_directories(f + "/plots");
  write("f/plots/index.html", "the old frontier's page");
  ASSERT_EQ(runTexbench({"frontier", run, "--out", f, "--views", "0"}).exit_code, 0);
  EXPECT_FALSE(fs::exists(f + "/frontier.csv.tmp99999"));
  EXPECT_FALSE(fs::exists(f + "/plots")) << "a page of the frontier replaced";
  EXPECT_EQ(runTexbench({"check", f}).exit_code, 0);
}

TEST_F(HardeningFourth, F09F15ACompileDirOfNoRowsOrADamagedCompileJsonIsRefusedOnEitherSide) {
  const std::string whole = path("whole");
  fs::copy(kQuickCompileRun, whole, fs::copy_options::recursive);
  const std::string header = edited(whole, "header", "compile.csv", [](ProbeTable& t) { t.resize(1); });
  // One rule for both sides: exit 2 (before, exit 1 "hurt ... gone" on the current side).
  expectUsageError(runTexbench({"compare", whole, header}), "holds no rows");
  expectUsageError(runTexbench({"compare", header, whole}), "holds no rows");
  const auto json = [&](const std::string& name, const std::function<void(nlohmann::json&)>& edit) {
    const std::string to = path(name);
    fs::copy(whole, to, fs::copy_options::recursive);
    nlohmann::json doc = readJson(to + "/compile.json");
    edit(doc);
    std::ofstream(to + "/compile.json") << doc.dump();
    return to;
  };
  expectUsageError(runTexbench({"compare", whole, json("kind", [](nlohmann::json& d) { d["kind"] = "run"; })}),
                   "says kind 'run', not 'compile'");
  expectUsageError(runTexbench({"claims", json("schema", [](nlohmann::json& d) { d["schema_version"] = 99; })}),
                   "is of schema 99");
  expectUsageError(runTexbench({"compile", "--targets-from",
                                json("rows", [](nlohmann::json& d) { d["rows"] = nlohmann::json::array(); }),
                                "--out", path("x")}),
                   "does not hold the rows");
  expectUsageError(
      runTexbench({"claims", json("stats", [](nlohmann::json& d) { d["rows"][0]["compiler_stats"] = {{"SGPRs", -1}}; })}),
      "not a figure");
  const std::string gone = path("gone");
  fs::copy(whole, gone, fs::copy_options::recursive);
  fs::remove(gone + "/compile.json");
  expectUsageError(runTexbench({"compare", whole, gone}), "no compile.json");
  // A compile meta.json without a status is no finished compile run (finding 11's readers).
  const std::string no_status = path("no-status");
  fs::copy(whole, no_status, fs::copy_options::recursive);
  nlohmann::json meta = readJson(no_status + "/meta.json");
  meta.erase("status");
  std::ofstream(no_status + "/meta.json") << meta.dump();
  expectUsageError(runTexbench({"claims", no_status}), "says no status");
}

TEST_F(HardeningFourth, F18LooseFlagsAreRefusedInTexbenchsWords) {
  const std::string run = TEXBENCH_RUN_FIXTURE;
  expectUsageError(runTexbench({"frontier", run, "--views", "0,0"}), "names view 0 twice");
  expectUsageError(runTexbench({"frontier", run, "--views", "45,45"}), "names view 45 twice");
  expectUsageError(runTexbench({"frontier", run, "--views", "0x2d"}), "'0x2d' is not a number");
  expectUsageError(runTexbench({"frontier", run, "--views", " 0"}), "' 0' is not a number");
  expectUsageError(runTexbench({"render", "--technique", "relief", "--param", "curve=0.5", "--param", "curve=0.6",
                                "--out", path("x.png")}),
                   "--param curve is given twice");
  expectUsageError(runTexbench({"render", "--technique", "relief", "--param", "curve=0x1p-1", "--out", path("x.png")}),
                   "'0x1p-1' is not a number");
  // CLI11's own lines, reworded: the option, the value, what it takes, where the help is.
  expectUsageError(runTexbench({"frontier", run, "--min-psnr", "abc"}), "--min-psnr 'abc' is not a number");
  expectUsageError(runTexbench({"compile", "--jobs", "1e3"}), "--jobs '1e3' is not a whole number");
  expectUsageError(runTexbench({"frontier", run, "--out", path("a"), "--out", path("b")}),
                   "--out is given 2 times; give it once; see 'texbench frontier --help'");
}

TEST_F(HardeningFourth, F19AJsonStringIsQuotedOnce) {
  const std::string dir = path("c");
  fs::copy(kQuickCompileRun, dir, fs::copy_options::recursive);
  nlohmann::json meta = readJson(dir + "/meta.json");
  meta["kind"] = "run";
  std::ofstream(dir + "/meta.json") << meta.dump();
  const CommandResult r = runTexbench({"claims", dir});
  expectUsageError(r, "says kind 'run', not");
  EXPECT_EQ(r.err.find("'\"run\"'"), std::string::npos) << r.err;
  meta["kind"] = "compile";
  meta["status"] = "running";
  std::ofstream(dir + "/meta.json") << meta.dump();
  expectUsageError(runTexbench({"claims", dir}), "says status 'running'");
}

}  // namespace
}  // namespace texbench::testing
