// `texbench compare` on a recorded run (tests/data/runs/fixture, written by texbench run with
// --save-images): every exit code, the mismatch refusal, missing and new configs, a regression
// and an image change caught, and each output format.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <signal.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <thread>

#include "run_command.hpp"
#include "support/scratch_dir.hpp"

namespace texbench::testing {
namespace {

namespace fs = std::filesystem;

const std::string kSlowed = "phong:mesh=torus:tess=32:view=45";

void spit(const std::string& path, const std::string& text) {
  std::ofstream(path) << text;
}

class Compare : public ScratchDir {
 protected:
  std::string copy(const std::string& name) {
    fs::copy(TEXBENCH_RUN_FIXTURE, path(name), fs::copy_options::recursive);
    return path(name);
  }
  // Multiplies one config's frame times in samples.csv by `factor` (its unquoted name leads
  // each of its lines; cpu_ms is the third field).
  void scale(const std::string& dir, const std::string& config, double factor) {
    std::stringstream in(slurp(dir + "/samples.csv"));
    std::string out, line;
    int hit = 0;
    while (std::getline(in, line)) {
      if (line.rfind(config + ",", 0) == 0) {
        std::vector<std::string> f;
        std::stringstream ls(line);
        for (std::string x; std::getline(ls, x, ',');) f.push_back(x);
        f[2] = std::to_string(std::stod(f[2]) * factor);
        line.clear();
        for (std::size_t i = 0; i < f.size(); ++i) line += (i ? "," : "") + f[i];
        if (!f.empty() && f.size() < 6) line += ",";  // an empty last field
        ++hit;
      }
      out += line + "\n";
    }
    ASSERT_GT(hit, 10) << config << " has samples in the fixture";
    spit(dir + "/samples.csv", out);
    // And its row of results.csv, as a run that measured those frames would have written it:
    // readers check that median_ms is the samples' median.
    std::stringstream rin(slurp(dir + "/results.csv"));
    std::string rout, header;
    std::getline(rin, header);
    std::vector<std::string> columns;
    {
      std::stringstream hs(header);
      for (std::string x; std::getline(hs, x, ',');) columns.push_back(x);
    }
    rout = header + "\n";
    while (std::getline(rin, line)) {
      if (line.rfind(config + ",", 0) == 0) {
        std::vector<std::string> f;
        std::stringstream ls(line);
        for (std::string x; std::getline(ls, x, ',');) f.push_back(x);
        for (std::size_t i = 0; i < f.size() && i < columns.size(); ++i) {
          const std::string& c = columns[i];
          const bool frame_time = c.size() > 3 && c.ends_with("_ms") && c != "compile_ms" && c != "gpu_median_ms";
          if (frame_time && !f[i].empty()) f[i] = std::to_string(std::stod(f[i]) * factor);
        }
        line.clear();
        for (std::size_t i = 0; i < f.size(); ++i) line += (i ? "," : "") + f[i];
        if (f.size() < columns.size()) line += ",";  // getline drops an empty last field
      }
      rout += line + "\n";
    }
    spit(dir + "/results.csv", rout);
  }
  CommandResult compare(std::vector<std::string> args) {
    args.insert(args.begin(), "compare");
    return runTexbench(args, {}, 120);
  }
};

}  // namespace

TEST_F(Compare, ARunAgainstItselfPasses) {
  const CommandResult r = compare({TEXBENCH_RUN_FIXTURE, std::string(TEXBENCH_RUN_FIXTURE) + "/results.json"});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out.find("regressed "), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("geometric mean ratio 1.0000"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("unchanged"), std::string::npos);
}

TEST_F(Compare, ASlowedConfigRegressesAndExitsOne) {
  const std::string current = copy("current");
  scale(current, kSlowed, 1.3);
  const CommandResult r = compare({TEXBENCH_RUN_FIXTURE, current, "--format", "json"});
  EXPECT_EQ(r.exit_code, 1) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_TRUE(j["failed"]);
  EXPECT_EQ(j["counts"]["regressed"], 1);
  EXPECT_EQ(j["configs"][0]["name"], kSlowed) << "the slowest first";
  EXPECT_EQ(j["configs"][0]["verdict"], "regressed");
  EXPECT_NEAR(j["configs"][0]["ratio"].get<double>(), 1.3, 0.01);
  EXPECT_GT(j["configs"][0]["ci_low"].get<double>(), 1.05);
  EXPECT_EQ(lines(r.err).size(), 1u) << "one line on stderr: " << r.err;
  // Markdown for CI comments.
  const CommandResult md = compare({TEXBENCH_RUN_FIXTURE, current, "--format", "markdown"});
  EXPECT_EQ(md.exit_code, 1);
  EXPECT_NE(md.out.find("| " + kSlowed + " | regressed |"), std::string::npos) << md.out;
  // Normalised to the slowed config itself, it is unchanged and the others look faster.
  const CommandResult n = compare({TEXBENCH_RUN_FIXTURE, current, "--normalize-to", kSlowed, "--format", "json"});
  const auto nj = nlohmann::json::parse(n.out);
  EXPECT_EQ(nj["normalized_to"], kSlowed);
  EXPECT_EQ(nj["counts"].value("regressed", 0), 0);
}

// The five cases of an interval (docs/gate.md, "The verdicts") from one recorded run against an
// edited copy, the fixture's frames giving each config its interval: 30% slower (regressed),
// 3% slower where the frames are tight (+-0.6%: slower), 3% faster (+-1.3%: faster), 20% faster
// (improved), the untouched configs unchanged or inconclusive as their frames allow. Each
// verdict is in the text, the markdown and the JSON; slower fails only with --fail-on slower.
TEST_F(Compare, FiveVerdictsInEveryFormatAndFailOnSlower) {
  const std::string tight = "phong:mesh=plane:tess=8:view=45", quick = "phong:mesh=torus:tess=8:view=45";
  const std::string current = copy("current"), small = copy("small");
  for (const std::string& dir : {current, small}) {
    scale(dir, tight, 1.03);
    scale(dir, quick, 0.97);
    scale(dir, "texture:view=0", 0.8);
  }
  scale(current, kSlowed, 1.3);
  const CommandResult j = compare({TEXBENCH_RUN_FIXTURE, current, "--format", "json"});
  EXPECT_EQ(j.exit_code, 1) << j.err;
  const auto doc = nlohmann::json::parse(j.out);
  std::map<std::string, std::string> verdict;
  for (const auto& c : doc["configs"]) verdict[c["name"].get<std::string>()] = c["verdict"].get<std::string>();
  EXPECT_EQ(verdict[kSlowed], "regressed");
  EXPECT_EQ(verdict[tight], "slower");
  EXPECT_EQ(verdict[quick], "faster");
  EXPECT_EQ(verdict["texture:view=0"], "improved");
  EXPECT_EQ(verdict["null"], "unchanged");
  EXPECT_EQ(verdict["parallax:view=0"], "inconclusive") << "its frames scatter by +-7%";
  for (const char* v : {"regressed", "slower", "faster", "improved"}) EXPECT_EQ(doc["counts"][v], 1) << v;
  EXPECT_GT(doc["counts"]["unchanged"].get<int>(), 0);
  EXPECT_GT(doc["counts"]["inconclusive"].get<int>(), 0);
  EXPECT_EQ(doc["fail_on"], nlohmann::json::array({"regressed"}));
  for (const auto& c : doc["configs"])
    if (c["name"] == tight) EXPECT_NE(c["why"].get<std::string>().find("a real slowdown of uncertain size"), std::string::npos);
  // The text and the markdown: each row's verdict, and the summary led by regressed and slower.
  const CommandResult t = compare({TEXBENCH_RUN_FIXTURE, current});
  EXPECT_NE(t.out.find("\nregressed 1, slower 1, improved 1, faster 1, unchanged "), std::string::npos) << t.out;
  const CommandResult md = compare({TEXBENCH_RUN_FIXTURE, current, "--format", "markdown"});
  EXPECT_NE(md.out.find("**texbench compare**: regressed 1, slower 1, "), std::string::npos) << md.out;
  for (const auto& [name, v] : std::map<std::string, std::string>{
           {kSlowed, "regressed"}, {tight, "slower"}, {quick, "faster"}, {"texture:view=0", "improved"},
           {"null", "unchanged"}, {"parallax:view=0", "inconclusive"}}) {
    EXPECT_NE(md.out.find("| " + name + " | " + v + " |"), std::string::npos) << name << " " << v;
    bool in_text = false;
    for (const std::string& line : lines(t.out)) in_text = in_text || (line.rfind(name + " ", 0) == 0 && line.find(" " + v + " ") != std::string::npos);
    EXPECT_TRUE(in_text) << name << " " << v << " in " << t.out;
  }
  // Without the regression: slower passes by default, fails with --fail-on slower.
  EXPECT_EQ(compare({TEXBENCH_RUN_FIXTURE, small}).exit_code, 0);
  const CommandResult strict = compare({TEXBENCH_RUN_FIXTURE, small, "--fail-on", "slower", "--format", "json"});
  EXPECT_EQ(strict.exit_code, 1) << strict.err;
  EXPECT_EQ(nlohmann::json::parse(strict.out)["fail_on"], nlohmann::json::array({"regressed", "slower"}));
  EXPECT_NE(strict.err.find("slower 1"), std::string::npos) << strict.err;
  EXPECT_EQ(compare({TEXBENCH_RUN_FIXTURE, small, "--fail-on", "regressed"}).exit_code, 0);
  EXPECT_EQ(compare({TEXBENCH_RUN_FIXTURE, small, "--fail-on", "regressed,inconclusive"}).exit_code, 1);
  EXPECT_EQ(compare({TEXBENCH_RUN_FIXTURE, TEXBENCH_RUN_FIXTURE, "--fail-on", "slower"}).exit_code, 0)
      << "a run against itself has nothing slower";
  // An unknown verdict: exit 2, one line naming those it takes.
  const CommandResult bad = compare({TEXBENCH_RUN_FIXTURE, small, "--fail-on", "slowr"});
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_EQ(bad.out, "");
  EXPECT_EQ(bad.err, "texbench: --fail-on 'slowr' is not a verdict it takes; use regressed, slower or inconclusive (a "
                     "comma list)\n");
  // The compile gate has a rule of its own: --fail-on there is refused, not ignored.
  const std::string compile_quick = std::string(TEXBENCH_RUN_FIXTURE) + "/../../../../reports/baselines/compile/quick";
  const CommandResult compile = compare({compile_quick, compile_quick, "--fail-on", "slower"});
  EXPECT_EQ(compile.exit_code, 2) << compile.out;
  EXPECT_NE(compile.err.find("--fail-on names timing verdicts"), std::string::npos) << compile.err;
}

TEST_F(Compare, AChangedImageFailsTheGate) {
  const std::string current = copy("current");
  // Another frame for one config: a different picture under its name, and a different hash.
  std::string file = kSlowed;
  std::replace(file.begin(), file.end(), ':', '_');  // as --save-images names it
  const std::string image = current + "/images/" + file + ".png";
  ASSERT_TRUE(fs::exists(image));
  fs::copy_file(current + "/images/texture_view=45.png", image, fs::copy_options::overwrite_existing);
  std::string csv = slurp(current + "/results.csv");
  const std::size_t row = csv.find("\n" + kSlowed + ",");
  ASSERT_NE(row, std::string::npos);
  const std::size_t line_end = csv.find('\n', row + 1);
  std::string line = csv.substr(row + 1, line_end - row - 1);
  // The image hash is the only 16-hex-digit field of the row; replace it.
  std::size_t pos = 0;
  for (std::size_t i = 0; i + 16 <= line.size(); ++i) {
    if ((i == 0 || line[i - 1] == ',') && (i + 16 == line.size() || line[i + 16] == ',') &&
        line.substr(i, 16).find_first_not_of("0123456789abcdef") == std::string::npos) {
      pos = i;
      break;
    }
  }
  ASSERT_GT(pos, 0u);
  line.replace(pos, 16, "0123456789abcdef");
  csv.replace(row + 1, line_end - row - 1, line);
  spit(current + "/results.csv", csv);
  const CommandResult r = compare({TEXBENCH_RUN_FIXTURE, current, "--format", "json"});
  EXPECT_EQ(r.exit_code, 1) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["counts"]["image-changed"], 1) << r.out;
}

TEST_F(Compare, MissingAndNewConfigsAreReportedNotFailed) {
  const std::string current = copy("current");
  // Drop the slowed config from the current run altogether.
  for (const char* file : {"results.csv", "samples.csv"}) {
    std::stringstream in(slurp(current + "/" + file));
    std::string out, line;
    while (std::getline(in, line))
      if (line.rfind(kSlowed + ",", 0) != 0) out += line + "\n";
    spit(current + "/" + file, out);
  }
  const CommandResult r = compare({TEXBENCH_RUN_FIXTURE, current, "--format", "json"});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(nlohmann::json::parse(r.out)["counts"]["missing"], 1);
  const CommandResult back = compare({current, TEXBENCH_RUN_FIXTURE, "--format", "json"});
  EXPECT_EQ(back.exit_code, 0) << back.err;
  EXPECT_EQ(nlohmann::json::parse(back.out)["counts"]["new"], 1);
}

TEST_F(Compare, ThreeSingleLaunchConfigsGetTheDriftAllowanceAndSaySo) {
  // The fixture cut to three configs (one launch each): too few to estimate the between-run
  // spread, so a 10% move, which drift between runs alone makes here, is not flagged, and the
  // output says why and what to run instead; four times the time is still a regression.
  const std::vector<std::string> keep = {"phong:mesh=torus:tess=32:view=45", "texture:view=45", "normal:view=45"};
  const auto cut = [&](const std::string& dir) {
    for (const char* file : {"results.csv", "samples.csv"}) {
      std::stringstream in(slurp(dir + "/" + file));
      std::string out, line;
      std::getline(in, line);
      out += line + "\n";
      while (std::getline(in, line))
        for (const std::string& k : keep)
          if (line.rfind(k + ",", 0) == 0) out += line + "\n";
      spit(dir + "/" + file, out);
    }
  };
  const std::string base = copy("base"), drifted = copy("drifted"), quadrupled = copy("quadrupled");
  for (const std::string& d : {base, drifted, quadrupled}) cut(d);
  scale(drifted, keep[0], 1.10);
  scale(drifted, keep[1], 0.92);
  for (const std::string& k : keep) scale(quadrupled, k, 4);

  const CommandResult r = compare({base, drifted, "--format", "json"});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["counts"].value("regressed", 0) + j["counts"].value("improved", 0), 0) << r.out;
  EXPECT_EQ(j["drift_widened"], 3);
  EXPECT_NEAR(j["drift_allowance"].get<double>(), 0.068, 1e-12);
  EXPECT_NE(j["drift_note"].get<std::string>().find("texbench ab"), std::string::npos);
  const CommandResult text = compare({base, drifted});
  EXPECT_NE(text.out.find("note: nothing here shows how far a config moves between launches"), std::string::npos)
      << text.out;
  EXPECT_NE(text.out.find("--repetitions 3"), std::string::npos);
  EXPECT_NE(text.out.find("drift allowance added (6.8% between-run CV)"), std::string::npos);

  const CommandResult off = compare({base, drifted, "--format", "json", "--drift-allowance", "0"});
  EXPECT_EQ(off.exit_code, 1) << "the frames alone flag the drift";
  EXPECT_EQ(nlohmann::json::parse(off.out)["drift_widened"], 0);

  const CommandResult big = compare({base, quadrupled, "--format", "json"});
  EXPECT_EQ(big.exit_code, 1) << big.out;
  EXPECT_EQ(nlohmann::json::parse(big.out)["counts"]["regressed"], 3);

  expectUsageError(compare({base, drifted, "--drift-allowance", "-1"}), "--drift-allowance");
  expectUsageError(compare({base, drifted, "--drift-allowance", "100"}), "--drift-allowance");
}

TEST_F(Compare, RunsThatCannotBeComparedExitTwo) {
  const std::string other = copy("other");
  std::string meta = slurp(other + "/meta.json");
  const std::size_t at = meta.find("llvmpipe");
  ASSERT_NE(at, std::string::npos);
  meta.replace(at, 8, "NVIDIA H100");
  spit(other + "/meta.json", meta);
  expectUsageError(compare({TEXBENCH_RUN_FIXTURE, other}), "differ in renderer");
  const CommandResult allowed = compare({TEXBENCH_RUN_FIXTURE, other, "--allow-mismatch"});
  EXPECT_EQ(allowed.exit_code, 0) << allowed.err;
  EXPECT_NE(allowed.out.find("mismatch allowed: renderer"), std::string::npos);
  expectUsageError(compare({TEXBENCH_RUN_FIXTURE, path("nowhere")}), "no run directory");
  const std::string garbage = copy("garbage");
  spit(garbage + "/results.csv", "this is not, a results file\n");
  expectUsageError(compare({TEXBENCH_RUN_FIXTURE, garbage}), "results.csv");
  const std::string future = copy("future");
  meta = slurp(future + "/meta.json");
  meta.replace(meta.find("\"schema\": 1"), 11, "\"schema\": 7");
  spit(future + "/meta.json", meta);
  expectUsageError(compare({TEXBENCH_RUN_FIXTURE, future}), "schema 7");
  expectUsageError(compare({TEXBENCH_RUN_FIXTURE, TEXBENCH_RUN_FIXTURE, "--threshold", "-1"}), "--threshold");
  expectUsageError(compare({TEXBENCH_RUN_FIXTURE, TEXBENCH_RUN_FIXTURE, "--format", "xml"}), "--format");
  expectUsageError(compare({TEXBENCH_RUN_FIXTURE, TEXBENCH_RUN_FIXTURE, "--normalize-to", "nope"}),
                   "--normalize-to");
  expectUsageError(compare({TEXBENCH_RUN_FIXTURE}), "current");
}

TEST_F(Compare, ARunKilledMidwayDoesNotPassTheGate) {
  // A crashed build's run: killed with SIGKILL while measuring, meta.json still "running".
  // It compared as "missing N", exit 0; now it is refused whichever side it is on.
  const std::string suite = path("long.suite");
  spit(suite, "phong:view=15|30|45|60|75\n");
  const int pid = spawnTexbench({"run", "--suite", suite, "--out", path("killed"), "--size", "32x32", "--min-time",
                                 "1", "--max-time", "2", "--quiet"});
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (std::chrono::steady_clock::now() < deadline && !std::filesystem::exists(path("killed/results.csv")))
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  kill(pid, SIGKILL);
  EXPECT_EQ(waitTexbench(pid), -SIGKILL);
  ASSERT_NE(slurp(path("killed/meta.json")).find("\"running\""), std::string::npos);
  expectUsageError(compare({TEXBENCH_RUN_FIXTURE, path("killed")}), "never finished");
  expectUsageError(compare({path("killed"), TEXBENCH_RUN_FIXTURE}), "never finished");
  expectUsageError(runTexbench({"matrix", TEXBENCH_RUN_FIXTURE, path("killed")}), "never finished");
  expectUsageError(runTexbench({"merge", path("killed"), "--out", path("merged")}), "never finished");
  EXPECT_FALSE(std::filesystem::exists(path("merged"))) << "nothing merged from a killed shard";
}

TEST_F(Compare, NothingJudgedIsExitThreeNotAPass) {
  // Issue 40: every config skipped on both sides (tessellation on softpipe's GL 3.3) judges
  // nothing; a gate that read exit 0 there would pass on no evidence.
  for (const std::string side : {"base", "current"}) {
    const CommandResult r = runTexbench({"run", "--suite", "quick", "--filter", "^tess-displacement:", "--backend",
                                         "osmesa", "--driver", "softpipe", "--size", "16x16", "--quiet", "--cpus",
                                         "all", "--out", path(side)});  // placed alike, whatever else runs
    ASSERT_EQ(r.exit_code, 0) << r.err;
  }
  const CommandResult r = compare({path("base"), path("current")});
  EXPECT_EQ(r.exit_code, 3) << r.err;
  EXPECT_NE(r.err.find("nothing was judged: no config was measured (ok) in both runs (of 1 in the current run)"),
            std::string::npos)
      << r.err;
  EXPECT_NE(r.out.find("skipped"), std::string::npos) << "the table is still written: " << r.out;
  // One config measured on both sides is a verdict again.
  EXPECT_EQ(compare({TEXBENCH_RUN_FIXTURE, TEXBENCH_RUN_FIXTURE}).exit_code, 0);
}

}  // namespace texbench::testing
