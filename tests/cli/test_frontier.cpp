// `texbench frontier` on a real small run (llvmpipe, --fidelity --count-steps) and a real compile
// dir of the same suite (Intel's compiler on Mesa's drm-shim, AMD's on RADV's null device): each
// source's frontier checked against a brute-force dominance of frontier.csv's own rows, every
// config off it dominated by the config it names, --min-psnr naming a config per source, the
// configs without fidelity said, the claims of a frontier dir; and every refusal.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>

#include "run_command.hpp"
#include "support/scratch_dir.hpp"

namespace texbench::testing {
namespace {

namespace fs = std::filesystem;

// Two views; a march with a binary search over five budgets (the compile's step fit needs them),
// one without over four in two forms, parallax once, displacement over two tessellations, and
// phong (no height field: left out, said).
constexpr const char* kSuite =
    "parallax:view=0|60\n"
    "steep:steps=4|8|16|32:form=unrolled|uniform:view=0|60\n"
    "relief:steps=4,0|8,2|16,4|32,6|64,8:form=unrolled:view=0|60\n"
    "displacement:tess=8|32:view=0|60\n"
    "phong:view=0\n";

struct Row {
  std::map<std::string, std::string> f;
  double cost() const { return std::stod(f.at("cost")); }
  double psnr() const { return f.at("psnr_db") == "inf" ? INFINITY : std::stod(f.at("psnr_db")); }
};

std::vector<Row> frontierRows(const std::string& path) {
  const auto csv = readCsv(path);
  std::vector<Row> out;
  for (std::size_t i = 1; i < csv.size(); ++i) {
    Row r;
    for (std::size_t c = 0; c < csv[0].size() && c < csv[i].size(); ++c) r.f[csv[0][c]] = csv[i][c];
    out.push_back(r);
  }
  return out;
}

// Every group (source, scene, view) checked by brute force: a row is on the frontier exactly when
// no row of its group dominates it, and the row an off-frontier row names dominates it.
void expectParetoOrder(const std::vector<Row>& rows) {
  std::map<std::string, std::vector<const Row*>> groups;
  for (const Row& r : rows) groups[r.f.at("source") + "|" + r.f.at("scene") + "|" + r.f.at("view")].push_back(&r);
  const auto dominates = [](const Row* a, const Row* b) {
    return a->cost() <= b->cost() && a->psnr() >= b->psnr() && (a->cost() < b->cost() || a->psnr() > b->psnr());
  };
  for (const auto& [key, group] : groups) {
    for (const Row* r : group) {
      bool dominated = false;
      for (const Row* o : group) dominated = dominated || dominates(o, r);
      EXPECT_EQ(r->f.at("on_frontier") == "1", !dominated) << key << " " << r->f.at("name");
      if (!dominated) continue;
      const Row* by = nullptr;
      for (const Row* o : group)
        if (o->f.at("name") == r->f.at("dominated_by")) by = o;
      ASSERT_NE(by, nullptr) << key << " " << r->f.at("name") << " names " << r->f.at("dominated_by");
      EXPECT_TRUE(dominates(by, r)) << key << " " << r->f.at("name");
      EXPECT_EQ(by->f.at("on_frontier"), "1");
    }
  }
}

class FrontierCli : public ScratchDir {
 protected:
  std::string suite() { return write("f.suite", kSuite); }
  CommandResult measure(const std::string& out, const std::string& suite_path, bool fidelity = true) {
    std::vector<std::string> args = {"run", "--suite", suite_path, "--out", out, "--size", "48x48",
                                     "--min-time", "0.02", "--max-time", "0.05", "--quiet", "--count-steps"};
    if (fidelity) args.push_back("--fidelity");
    return runTexbench(args, {}, 300);
  }
};

TEST_F(FrontierCli, TheRunsOwnRendererAloneAndTheRefusals) {
  const std::string s = suite();
  ASSERT_EQ(measure(path("r"), s).exit_code, 0);
  // run --fidelity wrote the run's own frontier at its end.
  ASSERT_TRUE(fs::exists(path("r/frontier/frontier.csv")));
  expectParetoOrder(frontierRows(path("r/frontier/frontier.csv")));

  const CommandResult r = runTexbench({"frontier", path("r"), "--out", path("f"), "--min-psnr", "20"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("llvmpipe"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("over views 0, 60 (worst PSNR)"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("cheapest reaching 20 dB: "), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("no PSNR in the run"), std::string::npos) << "phong is said: " << r.out;
  const std::vector<Row> rows = frontierRows(path("f/frontier.csv"));
  expectParetoOrder(rows);
  std::set<std::string> views;
  for (const Row& row : rows) {
    views.insert(row.f.at("view"));
    EXPECT_EQ(row.f.at("cost_unit"), "ms/frame");
    EXPECT_NE(row.f.at("technique"), "phong");
  }
  EXPECT_EQ(views, (std::set<std::string>{"0", "60", "all"}));
  const nlohmann::json j = readJson(path("f/frontier.json"));
  EXPECT_EQ(j["kind"], "frontier");
  ASSERT_EQ(j["left_out"].size(), 1u);
  EXPECT_EQ(j["left_out"][0]["name"], "phong:view=0");
  EXPECT_FALSE(j["cheapest"].empty());

  // What can be shipped without a dense mesh: the marches alone, the others said.
  const CommandResult marches = runTexbench({"frontier", path("r"), "--out", path("m"), "--filter", "^(steep|relief):"});
  ASSERT_EQ(marches.exit_code, 0) << marches.err;
  for (const Row& row : frontierRows(path("m/frontier.csv")))
    EXPECT_TRUE(row.f.at("technique") == "steep" || row.f.at("technique") == "relief") << row.f.at("name");
  EXPECT_NE(marches.out.find("not matched by --filter"), std::string::npos) << marches.out;
  expectUsageError(runTexbench({"frontier", path("r"), "--out", path("v"), "--filter", "^nothing"}), "keeps no config");
  expectUsageError(runTexbench({"frontier", path("r"), "--out", path("v"), "--filter", "("}), "--filter");

  // One view, the mean over views, and the same directory written again.
  const CommandResult one = runTexbench({"frontier", path("r"), "--out", path("f"), "--views", "60", "--over-views", "mean"});
  ASSERT_EQ(one.exit_code, 0) << one.err;
  for (const Row& row : frontierRows(path("f/frontier.csv"))) EXPECT_EQ(row.f.at("view"), "60");

  // The claims of a frontier dir: a knee or a form on the renderer, at least one finding.
  const CommandResult claims = runTexbench({"claims", path("r/frontier"), "--format", "json"});
  ASSERT_EQ(claims.exit_code, 0) << claims.err;
  const nlohmann::json c = nlohmann::json::parse(claims.out);
  EXPECT_FALSE(c["findings"].empty()) << claims.out;
  bool form = false;
  for (const auto& f : c["findings"]) form = form || f["id"] == "form-picked";
  EXPECT_TRUE(form) << "steep was measured in two forms: " << claims.out;

  // Refusals: one line, exit 2.
  ASSERT_EQ(measure(path("plain"), s, false).exit_code, 0);
  EXPECT_FALSE(fs::exists(path("plain/frontier")));
  expectUsageError(runTexbench({"frontier", path("plain")}), "has no PSNR: measure it with texbench run --fidelity");
  expectUsageError(runTexbench({"frontier", path("r"), "--views", "30", "--out", path("v")}),
                   "no config with a PSNR at view 30 (it has 0, 60)");
  expectUsageError(runTexbench({"frontier", path("r"), "--views", "0,,60", "--out", path("v")}), "--views");
  expectUsageError(runTexbench({"frontier", path("r"), "--min-psnr", "-3", "--out", path("v")}), "--min-psnr -3");
  expectUsageError(runTexbench({"frontier", path("r"), "--over-views", "best", "--out", path("v")}), "--over-views 'best'");
  expectUsageError(runTexbench({"frontier", path("r"), "--format", "yaml", "--out", path("v")}), "--format 'yaml'");
  expectUsageError(runTexbench({"frontier", path("r"), "--out", write("file.txt", "x")}), "not a directory");
  expectUsageError(runTexbench({"frontier", path("r"), "--out", path("plain")}), "exists and is not empty");
  expectUsageError(runTexbench({"frontier", path("r"), path("plain"), "--out", path("v")}), "is not a compile dir");
  expectUsageError(runTexbench({"frontier", path("nowhere")}), "no run directory");
  EXPECT_FALSE(fs::exists(path("v")));
}

TEST_F(FrontierCli, OneConfigIsItsOwnFrontier) {
  ASSERT_EQ(measure(path("r"), write("one.suite", "relief:steps=8,2:view=45\n")).exit_code, 0);
  const CommandResult r = runTexbench({"frontier", path("r"), "--out", path("f"), "--format", "json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j["rows"].size(), 1u);
  EXPECT_TRUE(j["rows"][0]["on_frontier"].get<bool>());
  EXPECT_EQ(j["views"], nlohmann::json::array({"45"}));
}

TEST_F(FrontierCli, EveryCompileTargetIsASourceOfItsOwnUnit) {
  std::string why;
  if (shimLibrary(why).empty()) GTEST_SKIP() << "no drm-shim: " << why;
  const std::string s = suite();
  ASSERT_EQ(measure(path("r"), s).exit_code, 0);
  const CommandResult compiled = compileExe({"compile", "--suite", s, "--targets", "tgl,navi21", "--steps-from",
                                             path("r"), "--out", path("c"), "--quiet"},
                                            {}, 300);
  ASSERT_EQ(compiled.exit_code, 0) << compiled.err;
  const CommandResult r = runTexbench({"frontier", path("r"), path("c"), "--out", path("f"), "--min-psnr", "20"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::vector<Row> rows = frontierRows(path("f/frontier.csv"));
  expectParetoOrder(rows);
  std::map<std::string, std::string> unit;
  std::map<std::string, std::set<std::string>> techniques;
  for (const Row& row : rows) {
    unit[row.f.at("source")] = row.f.at("cost_unit");
    techniques[row.f.at("source")].insert(row.f.at("technique"));
  }
  ASSERT_EQ(unit.size(), 3u) << r.out;
  EXPECT_EQ(unit["tgl"], "cycles/pixel");
  EXPECT_EQ(unit["navi21"], "throughput/pixel");
  // Every height-field technique is priced on each target: the marches from the step fit,
  // parallax and displacement from their programs (displacement's vertex stage per fragment).
  for (const char* source : {"tgl", "navi21"})
    EXPECT_EQ(techniques[source], (std::set<std::string>{"parallax", "steep", "relief", "displacement"})) << source;
  // --min-psnr names a config per source and scene.
  std::size_t named = 0;
  for (const std::string& line : lines(r.out)) named += line.find("cheapest reaching 20 dB: ") != std::string::npos;
  EXPECT_GE(named, 3u) << r.out;
  // On a compile target the estimate prices steep's two forms alike (the unrolled program's fit
  // at the steps taken, which the forms share); on the renderer they are measured apart.
  std::map<std::string, std::set<std::string>> steep_costs;  // view and budget -> costs of its forms
  for (const Row& row : rows)
    if (row.f.at("source") == "tgl" && row.f.at("technique") == "steep")
      steep_costs[row.f.at("view") + " " + row.f.at("budget")].insert(row.f.at("cost"));
  ASSERT_EQ(steep_costs.size(), 12u);  // 3 views (0, 60, all) x 4 budgets
  for (const auto& [key, costs] : steep_costs) EXPECT_EQ(costs.size(), 1u) << key;

  // Refusals: another suite, no estimate.csv, nothing shared.
  const std::string other = write("other.suite", "relief:steps=4,0|8,2|16,4|32,6|64,8:view=0\n");
  ASSERT_EQ(compileExe({"compile", "--suite", other, "--targets", "navi21", "--out", path("c2"), "--quiet"}, {}, 300)
                .exit_code,
            0);
  expectUsageError(runTexbench({"frontier", path("r"), path("c2"), "--out", path("v")}), "compiled suite");
  // The same suite file, rewritten between the compile and the run: nothing in common.
  const std::string moving = write("moving.suite", "steep:steps=4|8|16|32:view=0\n");
  ASSERT_EQ(measure(path("ra"), moving).exit_code, 0);
  ASSERT_EQ(compileExe({"compile", "--suite", moving, "--targets", "navi21", "--steps-from", path("ra"), "--out",
                        path("c3"), "--quiet"},
                       {}, 300)
                .exit_code,
            0);
  write("moving.suite", "steep:steps=4|8|16|32:view=30\n");
  ASSERT_EQ(measure(path("rb"), moving).exit_code, 0);
  expectUsageError(runTexbench({"frontier", path("rb"), path("c3"), "--out", path("v")}), "share no config");
  fs::remove(path("c/estimate.csv"));
  expectUsageError(runTexbench({"frontier", path("r"), path("c"), "--out", path("v")}), "has no estimate.csv");
}

}  // namespace
}  // namespace texbench::testing
