// `texbench run` end to end on tiny suites.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <sched.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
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

const std::vector<std::string> kRunFast = {"--size",     "48x48", "--min-time", "0.05",
                                        "--max-time", "0.2",   "--quiet"};

class Run : public ScratchDir {
 protected:
  CommandResult run(std::vector<std::string> args, const std::map<std::string, std::string>& env = {}) {
    args.insert(args.begin(), "run");
    args.insert(args.end(), kRunFast.begin(), kRunFast.end());
    return runTexbench(args, env, 120);
  }
};

}  // namespace

TEST_F(Run, WritesEveryReportWithEveryColumnParseable) {
  const std::string suite =
      write("tiny.suite",
            "# a tiny suite\nphong:view=45\nrelief:steps=8,3:form=uniform|unrolled:view=30\n"
            "tess-displacement\n");
  const CommandResult r = run({"--suite", suite, "--out", path("out"), "--save-images"},
                              {{"MESA_GL_VERSION_OVERRIDE", "3.3"}});  // tess-displacement cannot run
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto rows = readCsv(path("out/results.csv"));
  ASSERT_EQ(rows.size(), 5u) << "header and four configs";
  const auto& header = rows[0];
  const auto col = [&](const std::string& c) {
    return static_cast<std::size_t>(std::find(header.begin(), header.end(), c) - header.begin());
  };
  for (std::size_t i = 1; i < rows.size(); ++i) ASSERT_EQ(rows[i].size(), header.size()) << i;
  EXPECT_EQ(rows[1][col("name")], "phong:view=45");
  EXPECT_EQ(rows[2][col("name")], "relief:steps=8,3:form=uniform:view=30");
  for (int i = 1; i <= 3; ++i) {
    EXPECT_EQ(rows[i][col("status")], "ok");
    EXPECT_GT(std::stod(rows[i][col("median_ms")]), 0.0);
    EXPECT_LE(std::stod(rows[i][col("ci_low_ms")]), std::stod(rows[i][col("median_ms")]));
    EXPECT_GT(std::stoi(rows[i][col("frames")]), 0);
    EXPECT_EQ(rows[i][col("timing_source")], "cpu-wall");
    EXPECT_EQ(rows[i][col("width")], "48");
    EXPECT_EQ(rows[i][col("image_hash")].size(), 16u);
  }
  EXPECT_EQ(rows[2][col("ratio")], "1");
  EXPECT_GT(std::stod(rows[3][col("ratio")]), 0.0);
  EXPECT_EQ(rows[4][col("status")], "skipped");
  EXPECT_NE(rows[4][col("error")].find("needs GL 4.0"), std::string::npos);
  EXPECT_EQ(rows[4][col("median_ms")], "");

  const auto samples = readCsv(path("out/samples.csv"));
  EXPECT_EQ(samples[0], (std::vector<std::string>{"config", "frame", "cpu_ms", "gpu_ms", "repetition", "round"}));
  EXPECT_GT(samples.size(), 10u);
  std::ifstream json(path("out/results.json"));
  const auto j = nlohmann::json::parse(json);
  ASSERT_EQ(j["benchmarks"].size(), 4u);
  EXPECT_TRUE(j["context"].contains("host_name"));
  EXPECT_EQ(j["benchmarks"][0]["time_unit"], "ms");
  EXPECT_TRUE(j["benchmarks"][3]["error_occurred"]);
  std::ifstream meta_in(path("out/meta.json"));
  const auto meta = nlohmann::json::parse(meta_in);
  for (const char* k : {"renderer", "vendor", "version", "glsl_version", "backend", "device", "cpu_model",
                        "cores", "os", "git_commit", "build_type", "date", "command_line", "seed"}) {
    EXPECT_TRUE(meta.contains(k)) << k;
  }
  EXPECT_EQ(meta["status"], "complete");
  EXPECT_TRUE(std::filesystem::exists(path("out/images/phong_view=45.png")));
}

namespace {

// The keys Google Benchmark's format gives strings or objects; every other key of an entry is a
// counter, which the tools that read the format take as a number.
bool isGoogleBenchmarkTextKey(const std::string& key) {
  static const std::set<std::string> text = {"name",  "run_name",  "run_type",       "aggregate_name",
                                             "aggregate_unit", "time_unit", "label", "error_message"};
  return text.count(key) > 0;
}

}  // namespace

// results.json read the way the tools that read Google Benchmark's format read it (their rules
// restated, nothing of theirs vendored): compare.py (tools/gbench/report.py) compares an entry
// only when it has time_unit, real_time and cpu_time; github-action-benchmark's googlecpp
// parser takes every entry's real_time as its value. A failed or skipped config must be neither
// comparable nor a value; every counter a number; aggregates the aggregate of the launches.
TEST_F(Run, ResultsJsonReadsAsGoogleBenchmarkReadersReadIt) {
  const std::string suite = write("s.suite", "phong:view=45\nsteep:steps=8:view=30\ntess-displacement\n");
  const CommandResult r = run({"--suite", suite, "--out", path("out"), "--repetitions", "2", "--fidelity"},
                              {{"MESA_GL_VERSION_OVERRIDE", "3.3"}});  // tess-displacement cannot run
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json j = readJson(path("out/results.json"));
  EXPECT_EQ(j["context"]["json_schema_version"], 1);
  std::map<std::string, std::vector<nlohmann::json>> iterations;
  int errors = 0;
  for (const auto& e : j["benchmarks"]) {
    for (const auto& [key, value] : e.items()) {
      if (isGoogleBenchmarkTextKey(key)) {
        EXPECT_TRUE(value.is_string()) << key << " in " << e["name"];
      } else {
        EXPECT_TRUE(value.is_number() || value.is_boolean()) << key << " = " << value << " in " << e["name"];
      }
    }
    const bool comparable = e.contains("time_unit") && e.contains("real_time") && e.contains("cpu_time");
    if (e.value("error_occurred", false)) {
      ++errors;
      EXPECT_FALSE(comparable) << "compare.py would compare a failed config: " << e.dump();
      EXPECT_FALSE(e.contains("real_time")) << "github-action-benchmark would read it as a time: " << e.dump();
      EXPECT_NE(e["error_message"].get<std::string>().find("skipped: "), std::string::npos);
      continue;
    }
    EXPECT_TRUE(comparable) << e.dump();
    EXPECT_GT(e["real_time"].get<double>(), 0) << e.dump();
    EXPECT_NE(e["label"].get<std::string>().find("timing_source=cpu-wall"), std::string::npos) << e.dump();
    if (e["run_type"] == "iteration") iterations[e["run_name"]].push_back(e);
  }
  EXPECT_EQ(errors, 1);
  // The aggregates aggregate: the mean entry's times and counters are the means of the two
  // launches' entries, the stddev entry their standard deviation (counters that do not vary
  // between launches have one of 0).
  for (const auto& e : j["benchmarks"]) {
    if (e["run_type"] != "aggregate" || e.value("aggregate_name", "") != "mean") continue;
    const auto& its = iterations[e["run_name"]];
    ASSERT_EQ(its.size(), 2u) << e["run_name"];
    for (const char* key : {"real_time", "cpu_time", "median_ms", "frames", "triangles"}) {
      const double mean = (its[0][key].get<double>() + its[1][key].get<double>()) / 2;
      EXPECT_NEAR(e[key].get<double>(), mean, 1e-9 * mean) << key << " of " << e["name"];
    }
    EXPECT_NE(its[0]["median_ms"], its[1]["median_ms"]) << "each launch has its own median";
  }
  for (const auto& e : j["benchmarks"])
    if (e.value("aggregate_name", "") == "stddev") EXPECT_EQ(e["triangles"], 0) << e["name"];
}

TEST_F(Run, EachConfigRecordsTheMachinesLoadAndABusyMachineIsWarnedOf) {
  const std::string suite = write("one.suite", "phong:mesh=sphere:tess=16:view=45\n");
  // A child spinning beside the run takes most of a core from it: other_cpu shows it, and the
  // run says so on stderr although --quiet. Unpinned (--cpus all): busy is the load on the CPUs
  // the run used, and --cpus auto would keep clear of the spinner where the scheduler leaves
  // a CPU quiet for it (a clean-clone CI run, the other ctest job on the second core, did so).
  SpinningCore spinner;
  ASSERT_TRUE(spinner.started());
  const CommandResult r = runTexbench({"run", "--suite", suite, "--out", path("busy"), "--size", "48x48", "--min-time",
                                       "0.6", "--max-time", "1", "--quiet", "--cpus", "all"}, {}, 120);
  spinner.stop();
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto rows = readCsv(path("busy/results.csv"));
  ASSERT_EQ(rows.size(), 2u);
  const double other = std::stod(rows[1][col(rows[0], "other_cpu")]);
  EXPECT_GE(std::stod(rows[1][col(rows[0], "load_avg")]), 0);
  EXPECT_GE(other, 0.25) << "a spinning child is most of a core";
  EXPECT_NE(r.err.find("texbench: warning: the machine was busy: other processes took up to"), std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find("1 of 1 configs"), std::string::npos) << r.err;
  const auto j = readJson(path("busy/results.json"));
  EXPECT_NEAR(j["benchmarks"][0]["other_cpu"].get<double>(), other, 1e-4) << "a numeric counter as well";
}

TEST_F(Run, AutoPlacementPinsBesideASpinnerAndTheChildrenFollow) {
  if (usableCpus() < 2) GTEST_SKIP() << "one CPU: nothing to keep clear of";
  const std::string suite = write("one.suite", "phong:mesh=sphere:tess=8:view=45\n");
  SpinningCore spinner;
  ASSERT_TRUE(spinner.started());
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  const std::vector<std::string> quick{"--suite", suite, "--size", "32x32", "--min-time", "0.05", "--max-time", "0.1",
                                       "--quiet"};
  std::vector<std::string> pinned_args{"run", "--out", path("auto"), "--repetitions", "2"};
  pinned_args.insert(pinned_args.end(), quick.begin(), quick.end());
  const CommandResult pinned = runTexbench(pinned_args, {}, 120);
  std::vector<std::string> all_args{"run", "--out", path("all"), "--cpus", "all"};
  all_args.insert(all_args.end(), quick.begin(), quick.end());
  const CommandResult all = runTexbench(all_args, {}, 120);
  spinner.stop();
  ASSERT_EQ(pinned.exit_code, 0) << pinned.err;
  ASSERT_EQ(all.exit_code, 0) << all.err;
  // The default looked, saw the spinner, kept to the CPUs it leaves, and said so (--quiet or not).
  const auto meta = readJson(path("auto/meta.json"));
  const auto& s = meta["settings"];
  EXPECT_EQ(meta["placement"]["mode"], "auto");
  EXPECT_TRUE(meta["placement"]["pinned"].get<bool>());
  EXPECT_GE(meta["placement"]["other_cpu"].get<double>(), 0.25);
  ASSERT_EQ(s["cpus"].size(), usableCpus() - 1) << s.dump();
  EXPECT_EQ(s["lp_threads"], s["cpus"].size() == 1 ? 0 : static_cast<int>(s["cpus"].size()));
  EXPECT_NE(pinned.err.find("texbench: run: other processes took "), std::string::npos) << pinned.err;
  EXPECT_NE(pinned.err.find("(--cpus auto; --cpus all never pins"), std::string::npos) << pinned.err;
  // Its launches measured where it was placed, without a look of their own: their settings are
  // its settings.
  EXPECT_EQ(meta["child_settings"], s) << meta["child_settings"].dump();
  // --cpus all: never pinned, no look.
  const auto all_meta = readJson(path("all/meta.json"));
  EXPECT_TRUE(all_meta["settings"]["cpus"].empty());
  EXPECT_EQ(all_meta["placement"]["mode"], "all");
  EXPECT_EQ(all_meta["placement"]["other_cpu"], -1) << "no look";
  EXPECT_EQ(all.err.find("keeping to"), std::string::npos) << all.err;
  // A pinned run and an unpinned one are not compared as like with like.
  const CommandResult c = runTexbench({"compare", path("all"), path("auto")}, {}, 60);
  EXPECT_EQ(c.exit_code, 2) << c.out;
  EXPECT_NE(c.err.find("the runs differ in placement"), std::string::npos) << c.err;
}

TEST_F(Run, BadPlacementIsRefusedBeforeAnythingIsWritten) {
  const std::string suite = write("one.suite", "phong:view=45\n");
  for (const char* cpus : {"1-0", "x", "0,0"})
    expectUsageError(runTexbench({"run", "--suite", suite, "--out", path("p"), "--cpus", cpus}), "--cpus");
  for (const char* threads : {"-1", "many", "1.5"})
    expectUsageError(runTexbench({"run", "--suite", suite, "--out", path("p"), "--lp-threads", threads}),
                     "--lp-threads");
  // A CPU the machine lacks: the kernel refuses it, said in one line.
  const CommandResult r = runTexbench({"run", "--suite", suite, "--out", path("p"), "--cpus", "1000"});
  EXPECT_NE(r.exit_code, 0);
  EXPECT_EQ(lines(r.err).size(), 1u) << r.err;
  EXPECT_NE(r.err.find("--cpus"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(path("p"))) << "nothing written";
}

TEST_F(Run, ListFilterAndShardSelectConfigs) {
  const CommandResult all = run({"--suite", "default", "--list"});
  ASSERT_EQ(all.exit_code, 0) << all.err;
  const auto names = lines(all.out);
  EXPECT_GT(names.size(), 150u);
  const CommandResult relief = run({"--suite", "default", "--filter", "^relief:mesh=torus", "--list"});
  for (const std::string& n : lines(relief.out)) EXPECT_EQ(n.rfind("relief:mesh=torus", 0), 0u) << n;
  std::size_t total = 0;
  for (const char* s : {"1/3", "2/3", "3/3"})
    total += lines(run({"--suite", "default", "--shard", s, "--list"}).out).size();
  EXPECT_EQ(total, names.size());
  expectUsageError(run({"--suite", "nightly", "--list"}), "no suite 'nightly'");
  expectUsageError(run({"--suite", "quick", "--filter", "(", "--list"}), "not a regular expression");
  expectUsageError(run({"--suite", "quick", "--filter", "^zzz$", "--list"}), "no configs left");
  expectUsageError(run({"--suite", "quick", "--shard", "4/3", "--list"}), "--shard");
  expectUsageError(run({"--suite", write("bad.suite", "phong\nrelief:steps=0\n"), "--list"}), "bad.suite:2:");
  // A frame size the driver refuses (llvmpipe: 16384 a side, below the 32768 every command
  // refuses as it reads --size): an error before any report is written.
  const CommandResult huge =
      runTexbench({"run", "--suite", "quick", "--size", "20000x20000", "--out", path("huge"), "--quiet"});
  expectUsageError(huge, "GL_MAX_RENDERBUFFER_SIZE");
  EXPECT_FALSE(std::filesystem::exists(path("huge")));
}

TEST_F(Run, PlotsAtTheEnd) {
  const std::string suite = write("p.suite", "phong:mesh=plane:tess=8|16:view=45\nsteep:steps=4|8:form=unrolled|uniform\n");
  const CommandResult r = run({"--suite", suite, "--out", path("out"), "--plots"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(std::filesystem::exists(path("out/plots/index.html"))) << r.err;
  EXPECT_TRUE(std::filesystem::exists(path("out/plots/steps.png")));
  EXPECT_FALSE(std::filesystem::exists(path("out/plot.log")));
}

TEST_F(Run, FidelityColumnsOnlyWhereThereIsAHeightField) {
  const std::string suite =
      write("f.suite", "relief:steps=10,5:texture=four-shapes:form=unrolled|uniform\nphong\nrelief:mesh=torus\n"
                       "relief:mesh=bunny\n");
  const CommandResult r = run({"--suite", suite, "--out", path("out"), "--fidelity"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto rows = readCsv(path("out/results.csv"));
  ASSERT_EQ(rows.size(), 6u);
  const auto col = [&](const std::string& c) {
    return static_cast<std::size_t>(std::find(rows[0].begin(), rows[0].end(), c) - rows[0].begin());
  };
  EXPECT_GE(std::stod(rows[1][col("psnr_db")]), 35.0) << "relief 10+5 head-on on four-shapes";
  EXPECT_EQ(rows[1][col("psnr_db")], rows[2][col("psnr_db")]) << "the loop forms draw the same frame";
  EXPECT_GT(std::stod(rows[1][col("ssim")]), 0.5);
  EXPECT_EQ(rows[3][col("psnr_db")], "") << "phong has no height field: empty, not zero";
  EXPECT_EQ(rows[3][col("ssim")], "");
  EXPECT_GT(std::stod(rows[4][col("psnr_db")]), 10.0) << "a built-in shape's reference is that shape displaced";
  EXPECT_EQ(rows[5][col("psnr_db")], "") << "an OBJ model has no reference";
  // The run's own frontier, written at its end: relief's configs, phong and the bunny left out.
  const nlohmann::json frontier = readJson(path("out/frontier/frontier.json"));
  EXPECT_EQ(frontier["left_out"].size(), 2u) << frontier["left_out"].dump();
}

TEST_F(Run, CountStepsFillsTheStepColumnsOfMarchesAndFitsTheSweeps) {
  // A paired group of two forms at three counts (each member's counting frame drawn in turn),
  // a tessellation sweep, and phong, which marches nothing.
  const std::string suite =
      write("c.suite", "steep:steps=4|8|16:form=unrolled|uniform:view=45\nphong:mesh=sphere:tess=4|8|16\n");
  const CommandResult r = run({"--suite", suite, "--out", path("out"), "--count-steps"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("note: --count-steps: phong march no ray"), std::string::npos) << r.err;
  const auto rows = readCsv(path("out/results.csv"));
  ASSERT_EQ(rows.size(), 10u);
  const auto& h = rows[0];
  for (std::size_t i = 1; i <= 6; ++i) {
    ASSERT_EQ(rows[i][col(h, "status")], "ok") << rows[i][col(h, "error")];
    const double mean = std::stod(rows[i][col(h, "steps_linear_mean")]);
    const int budget = std::stoi(rows[i][col(h, "linear_steps")]);
    EXPECT_GT(mean, 0.0);
    EXPECT_LE(mean, budget);
    EXPECT_LE(std::stod(rows[i][col(h, "steps_linear_p95")]), budget);
    EXPECT_EQ(rows[i][col(h, "steps_budget")], std::to_string(budget) + "/0/0");
    EXPECT_GT(std::stod(rows[i][col(h, "ns_per_fragment")]), 0.0);
  }
  // The loop forms march alike: the same counts, member by member.
  EXPECT_EQ(rows[1][col(h, "steps_linear_mean")], rows[2][col(h, "steps_linear_mean")]);
  for (std::size_t i = 7; i <= 9; ++i) {
    EXPECT_EQ(rows[i][col(h, "steps_linear_mean")], "") << "phong: empty, not zero";
    EXPECT_GT(std::stoll(rows[i][col(h, "fragments")]), 0);
  }
  const auto fits = readCsv(path("out/fits.csv"));
  std::set<std::string> fitted;
  for (std::size_t i = 1; i < fits.size(); ++i) {
    EXPECT_EQ(fits[i][col(fits[0], "note")], "");
    fitted.insert(fits[i][col(fits[0], "series")] + " " + fits[i][col(fits[0], "variable")]);
  }
  EXPECT_EQ(fitted, (std::set<std::string>{
                        "steep:form=unrolled:view=45 steps", "steep:form=unrolled:view=45 steps_taken",
                        "steep:form=uniform:view=45 steps", "steep:form=uniform:view=45 steps_taken",
                        "phong:mesh=sphere triangles"}));
  // results.json carries each fit as an aggregate entry.
  int fit_entries = 0;
  const nlohmann::json json = readJson(path("out/results.json"));
  for (const auto& e : json["benchmarks"])
    fit_entries += e.value("aggregate_name", "").starts_with("slope_per_") ? 1 : 0;
  EXPECT_EQ(fit_entries, 5);
}

TEST_F(Run, SigintMidRunLeavesEveryFileValid) {
  const std::string suite =
      write("long.suite", "relief:steps=64,8:form=uniform|const|unrolled:view=15|30|45|60|75\n");
  // Group by group, so that groups finish one after another (run-wide: test_interleave.cpp).
  const int pid = spawnTexbench({"run", "--suite", suite, "--out", path("out"), "--size", "96x96", "--min-time",
                                 "0.3", "--max-time", "0.5", "--quiet", "--interleave", "group"});
  // Wait for the first finished group, then interrupt.
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (std::chrono::steady_clock::now() < deadline && readCsv(path("out/results.csv")).size() < 2)
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  kill(pid, SIGINT);
  EXPECT_EQ(waitTexbench(pid), 130);
  const auto rows = readCsv(path("out/results.csv"));
  EXPECT_GE(rows.size(), 2u);
  EXPECT_LT(rows.size(), 16u) << "it stopped early";
  for (const auto& row : rows) EXPECT_EQ(row.size(), rows[0].size());
  std::ifstream json(path("out/results.json"));
  EXPECT_EQ(nlohmann::json::parse(json)["benchmarks"].size(), rows.size() - 1);
  std::ifstream meta(path("out/meta.json"));
  EXPECT_EQ(nlohmann::json::parse(meta)["status"], "interrupted");
}

TEST_F(Run, RoundsTakenByAnotherProcessAreMeasuredAgainAndNoConfigIsLeftWithoutFrames) {
  // Issue 40: a round whose drawing thread lost its CPU is dropped and measured again. A
  // process spinning on the run's own CPU takes part of nearly every round; with a --max-time
  // shorter than a round, the run once ended a config with no frame kept (a clean-clone
  // scripts/test: 119 points of 120, a results.json entry without its timing source).
  SpinningCore spinner(0);
  ASSERT_TRUE(spinner.started());
  const CommandResult r = runTexbench({"run", "--suite", "quick", "--filter", "^(phong|relief):", "--size", "32x32",
                                       "--min-time", "0", "--max-time", "0.001", "--cpus", "0", "--lp-threads", "0",
                                       "--quiet", "--out", path("run")},
                                      {}, 180);
  spinner.stop();
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto rows = readCsv(path("run/results.csv"));
  ASSERT_GE(rows.size(), 5u);
  int disturbed = 0;
  for (std::size_t i = 1; i < rows.size(); ++i) {
    const auto& row = rows[i];
    ASSERT_EQ(row[col(rows[0], "status")], "ok") << row[0];
    EXPECT_GT(std::stoi(row[col(rows[0], "frames")]), 0) << row[0];
    EXPECT_EQ(row[col(rows[0], "timing_source")], "cpu-wall") << row[0];
    const int d = std::stoi(row[col(rows[0], "rounds_disturbed")]);
    const int dropped = std::stoi(row[col(rows[0], "rounds_dropped")]);
    EXPECT_LE(dropped, d) << row[0];
    disturbed += d;
  }
  EXPECT_GT(disturbed, 0) << "a spinner on the run's own CPU took part of its rounds";
  // And the run says it was busy on its own CPU.
  EXPECT_NE(r.err.find("of the CPUs texbench ran on"), std::string::npos) << r.err;
}

}  // namespace texbench::testing
