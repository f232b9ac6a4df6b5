// `texbench run --repetitions`, `--isolate` (a crash and a hang cost one config), and
// `texbench merge` joining shards back into the whole suite.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <signal.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <thread>

#include "run_command.hpp"
#include "support/scratch_dir.hpp"

namespace texbench::testing {
namespace {

const std::vector<std::string> kProcessFast = {"--size", "48x48", "--min-time", "0.05", "--max-time", "0.2", "--quiet"};

// The child processes of `pid` (Linux's /proc/PID/task/PID/children).
std::vector<int> childrenOf(int pid) {
  std::ifstream in("/proc/" + std::to_string(pid) + "/task/" + std::to_string(pid) + "/children");
  std::vector<int> out;
  for (int c; in >> c;) out.push_back(c);
  return out;
}

class Processes : public ScratchDir {};

}  // namespace

TEST_F(Processes, RepetitionsRunInFreshProcessesAndStayApart) {
  const std::string suite = write("s.suite", "phong:view=45\nrelief:steps=8,3:form=uniform|unrolled:view=30\n");
  const CommandResult r =
      runTexbench(with({"run", "--suite", suite, "--out", path("out"), "--repetitions", "2"}, kProcessFast), {}, 180);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto rows = readCsv(path("out/results.csv"));
  ASSERT_EQ(rows.size(), 4u);
  for (std::size_t i = 1; i < rows.size(); ++i) {
    EXPECT_EQ(rows[i][col(rows[0], "status")], "ok") << rows[i][col(rows[0], "error")];
    EXPECT_EQ(rows[i][col(rows[0], "repetitions")], "2");
    EXPECT_NE(rows[i][col(rows[0], "repetition_cv")], "");
  }
  EXPECT_EQ(rows[2][col(rows[0], "ratio")], "1");
  EXPECT_NE(rows[3][col(rows[0], "ratio_ci_low")], "");
  // Every config has frames from both launches, each counted from 0.
  const auto samples = readCsv(path("out/samples.csv"));
  std::map<std::string, std::set<std::string>> reps;
  std::map<std::string, int> frame_zeros;
  for (std::size_t i = 1; i < samples.size(); ++i) {
    reps[samples[i][0]].insert(samples[i][4]);
    frame_zeros[samples[i][0]] += samples[i][1] == "0" ? 1 : 0;
  }
  ASSERT_EQ(reps.size(), 3u);
  for (const auto& [name, set] : reps) {
    EXPECT_EQ(set, (std::set<std::string>{"0", "1"})) << name;
    EXPECT_EQ(frame_zeros[name], 2) << name;
  }
  const auto json = readJson(path("out/results.json"));
  ASSERT_EQ(json["benchmarks"].size(), 3u * (2 + 4)) << "per config: 2 repetitions and 4 aggregates";
  EXPECT_EQ(json["benchmarks"][2]["name"], "phong:view=45_mean");
  EXPECT_EQ(json["benchmarks"][2]["run_type"], "aggregate");
  const auto meta = readJson(path("out/meta.json"));
  EXPECT_EQ(meta["repetitions"], 2);
  EXPECT_EQ(meta["isolate"], true);
  // Run-wide, each repetition is one launch measuring every config in its rounds.
  EXPECT_EQ(meta["totals"]["launches"], 2) << "two repetitions of the whole selection";
  EXPECT_EQ(meta["interleave"]["rounds_shared"], true);
  EXPECT_FALSE(std::filesystem::exists(path("out/.launches"))) << "scratch removed";
  for (std::size_t i = 1; i < rows.size(); ++i) EXPECT_NE(rows[i][col(rows[0], "rel_cost")], "");
  // Group by group, a launch a unit and repetition.
  const CommandResult g = runTexbench(
      with({"run", "--suite", suite, "--out", path("group"), "--repetitions", "2", "--interleave", "group"}, kProcessFast),
      {}, 180);
  ASSERT_EQ(g.exit_code, 0) << g.err;
  const auto gmeta = readJson(path("group/meta.json"));
  EXPECT_EQ(gmeta["totals"]["launches"], 4) << "two units, two repetitions each";
  EXPECT_EQ(gmeta["interleave"]["rounds_shared"], false);
  EXPECT_EQ(readCsv(path("group/results.csv"))[3][col(rows[0], "ratio")].empty(), false);
}

// The settings a child measures with are its parent's, every one of them: a flag that did not
// reach the children would revert to its default there (the children's meta.json says what
// they used; the parent keeps the first child's as child_settings). Every setting is given a
// value other than its default.
TEST_F(Processes, ALaunchedChildStoresItsConeMapsForTheNextOne) {
  // What a launched run's children are given (--worker-input-cache): the first stores the
  // map, a second finds it by the same name and draws the same frame from it.
  const std::string suite = write("s.suite", "cone:view=45:texture-size=64\nrelief:view=45:texture-size=64\n");
  const std::string inputs = path("inputs");
  std::vector<std::string> hashes;
  for (const char* out : {"one", "two"}) {
    const CommandResult r = runTexbench(
        with({"run", "--suite", suite, "--out", path(out), "--worker-input-cache", inputs}, kProcessFast), {}, 120);
    ASSERT_EQ(r.exit_code, 0) << r.err;
    std::vector<std::string> files;
    for (const auto& e : std::filesystem::directory_iterator(inputs)) files.push_back(e.path().filename().string());
    ASSERT_EQ(files.size(), 1u) << "one cone map, and nothing for relief, which needs none";
    EXPECT_EQ(files[0].rfind("cone-", 0), 0u) << files[0];
    const auto rows = readCsv(path(std::string(out) + "/results.csv"));
    EXPECT_EQ(rows[1][col(rows[0], "status")], "ok") << rows[1][col(rows[0], "error")];
    hashes.push_back(rows[1][col(rows[0], "image_hash")]);
  }
  EXPECT_EQ(hashes[0], hashes[1]);
}

TEST_F(Processes, AChildMeasuresWithItsParentsSettings) {
  const std::string suite = write("s.suite", "phong:view=45\nsteep:steps=8:form=uniform|unrolled:view=30\n");
  const CommandResult r = runTexbench({"run", "--suite", suite, "--out", path("out"), "--isolate", "--quiet",
                                       "--size", "40x32", "--min-time", "0.05", "--max-time", "0.15",
                                       "--target-ci", "0.3", "--seed", "7", "--gpu-queries", "off",
                                       "--count-steps", "--fidelity", "--save-images", "--backend", "osmesa",
                                       "--filter", "phong|steep", "--lp-threads", "1", "--cpus", "0"},
                                      {}, 180);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json meta = nlohmann::json::parse(std::ifstream(path("out/meta.json")));
  ASSERT_TRUE(meta.contains("settings")) << meta.dump();
  ASSERT_TRUE(meta.contains("child_settings")) << "the parent kept no child's settings";
  EXPECT_EQ(meta["child_settings"], meta["settings"]);
  const nlohmann::json& s = meta["settings"];
  EXPECT_EQ(s["width"], 40);
  EXPECT_EQ(s["height"], 32);
  EXPECT_EQ(s["min_time_s"], 0.05);
  EXPECT_EQ(s["max_time_s"], 0.15);
  EXPECT_EQ(s["target_ci"], 0.3);
  EXPECT_EQ(s["seed"], 7);
  EXPECT_EQ(s["gpu_queries"], false);
  EXPECT_EQ(s["count_steps"], true);
  EXPECT_EQ(s["fidelity"], true);
  EXPECT_EQ(s["save_images"], true);
  EXPECT_EQ(s["lp_threads"], 1);
  EXPECT_EQ(s["cpus"], nlohmann::json::array({0}));
  // The context too: the children drew with OSMesa, as the parent was asked to.
  EXPECT_EQ(meta["backend"], "osmesa");
}

// The same through `texbench ab`, whose two sides may differ in how they measure: each side's
// children measure with that side's settings (here the current side turns the queries off and
// samples longer, on a driver whose queries `auto` would take).
TEST_F(Processes, EachSideOfAbMeasuresWithItsOwnSettings) {
  const std::string suite = write("s.suite", "phong:view=45\n");
  const CommandResult r =
      runTexbench({"ab", "--suite", suite, "--out", path("ab"), "--base-exe", TEXBENCH_BINARY, "--repetitions", "2",
                   "--max-repetitions", "2", "--quiet", "--size", "40x32", "--min-time", "0.05", "--max-time", "0.1",
                   "--backend", "osmesa", "--driver", "softpipe", "--current-args",
                   "--gpu-queries off --max-time 0.2"},
                  {}, 240);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const char* side : {"base", "current"}) {
    const nlohmann::json meta = nlohmann::json::parse(std::ifstream(path(std::string("ab/") + side + "/meta.json")));
    ASSERT_TRUE(meta.contains("child_settings")) << side;
    EXPECT_EQ(meta["child_settings"], meta["settings"]) << side;
  }
  const nlohmann::json base = nlohmann::json::parse(std::ifstream(path("ab/base/meta.json")));
  const nlohmann::json current = nlohmann::json::parse(std::ifstream(path("ab/current/meta.json")));
  EXPECT_EQ(base["settings"]["gpu_queries"], true) << "softpipe has timer queries: auto takes them";
  EXPECT_EQ(current["settings"]["gpu_queries"], false);
  EXPECT_EQ(base["settings"]["max_time_s"], 0.1);
  EXPECT_EQ(current["settings"]["max_time_s"], 0.2);
}

TEST_F(Processes, IsolatedCrashCostsOnlyThatConfig) {
  const std::string suite = write("s.suite", "phong:view=45\nrelief:steps=32,5:view=30\ntexture:view=45\n");
  const int pid = spawnTexbench({"run", "--suite", suite, "--out", path("out"), "--isolate", "--size", "64x64",
                                 "--min-time", "3", "--max-time", "4", "--quiet"});
  // Once the first config's row is in, the child alive is measuring the second: crash it.
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(90);
  bool crashed = false;
  while (std::chrono::steady_clock::now() < deadline && !crashed) {
    if (readCsv(path("out/results.csv")).size() >= 2) {
      for (int child : childrenOf(pid)) crashed = kill(child, SIGSEGV) == 0 || crashed;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  ASSERT_TRUE(crashed) << "never saw the second config's process";
  EXPECT_EQ(waitTexbench(pid, 120), 0);
  const auto rows = readCsv(path("out/results.csv"));
  ASSERT_EQ(rows.size(), 4u);
  const std::size_t status = col(rows[0], "status"), error = col(rows[0], "error");
  EXPECT_EQ(rows[1][status], "ok");
  EXPECT_EQ(rows[2][status], "failed");
  EXPECT_NE(rows[2][error].find("killed by signal 11"), std::string::npos) << rows[2][error];
  EXPECT_EQ(rows[3][status], "ok") << "the run went on";
  EXPECT_TRUE(std::filesystem::is_directory(path("out/logs"))) << "the crashed launch's output is kept";
  EXPECT_EQ(readJson(path("out/meta.json"))["status"], "complete");
}

TEST_F(Processes, AHangIsKilledAtTheConfigTimeout) {
  const std::string suite = write("s.suite", "relief:steps=64,8:view=30\n");
  const CommandResult r = runTexbench({"run", "--suite", suite, "--out", path("out"), "--isolate", "--size",
                                       "64x64", "--min-time", "20", "--max-time", "30", "--config-timeout", "1",
                                       "--quiet"},
                                      {}, 60);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto rows = readCsv(path("out/results.csv"));
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[1][col(rows[0], "status")], "failed");
  EXPECT_NE(rows[1][col(rows[0], "error")].find("timed out after 1 s"), std::string::npos)
      << rows[1][col(rows[0], "error")];
  expectUsageError(runTexbench({"run", "--suite", suite, "--isolate", "--config-timeout", "0", "--list"}),
                   "--config-timeout");
  expectUsageError(runTexbench({"run", "--suite", suite, "--repetitions", "0", "--list"}), "--repetitions");
}

TEST_F(Processes, SigintStopsAnIsolatedRunWithValidFiles) {
  const std::string suite = write("long.suite", "relief:steps=32,8:form=uniform|unrolled:view=15|30|45|60|75\n");
  const int pid = spawnTexbench({"run", "--suite", suite, "--out", path("out"), "--isolate", "--size", "64x64",
                                 "--min-time", "0.5", "--max-time", "0.5", "--quiet"});
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(90);
  while (std::chrono::steady_clock::now() < deadline && readCsv(path("out/results.csv")).size() < 2)
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  kill(pid, SIGINT);
  EXPECT_EQ(waitTexbench(pid, 60), 130);
  const auto rows = readCsv(path("out/results.csv"));
  EXPECT_GE(rows.size(), 3u);
  EXPECT_LT(rows.size(), 11u) << "it stopped early";
  EXPECT_EQ((rows.size() - 1) % 2, 0u) << "whole groups only";
  EXPECT_EQ(readJson(path("out/meta.json"))["status"], "interrupted");
  EXPECT_EQ(readJson(path("out/results.json"))["benchmarks"].size(), rows.size() - 1);
  EXPECT_FALSE(std::filesystem::exists(path("out/.launches")));
}

// Issue 47: a texbench that has caught SIGTERM stops within a second whatever it waits on. Here
// it is busy where nothing polls the flag: deriving a relaxed cone map (seconds at 1024x1024,
// longer than the sanitizer build's longer deadline too), then drawing frames of seconds. The
// deadline ends it: exit 130, one line, and the run directory as it stood, meta.json still
// "running", which the readers refuse as a run that never finished.
TEST_F(Processes, SigtermWhereNothingPollsEndsTheRunAtTheDeadlineMarkedUnfinished) {
  const std::string suite = write("slow.suite", "cone:texture-size=1024:view=75\n");
  const int pid = spawnTexbench({"run", "--suite", suite, "--out", path("out"), "--size", "4096x4096", "--min-time",
                                 "30", "--max-time", "60", "--cpus", "all", "--quiet"},
                                {}, path("err"));
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(90);
  while (std::chrono::steady_clock::now() < deadline && !std::filesystem::exists(path("out/meta.json")))
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  ASSERT_TRUE(std::filesystem::exists(path("out/meta.json"))) << slurp(path("err"));
  // Into the preparing of the inputs (the cone map), where nothing polls.
  std::this_thread::sleep_for(std::chrono::milliseconds(500));
  kill(pid, SIGTERM);
  EXPECT_EQ(waitTexbench(pid, 30), 130) << "it outlived its deadline by far: " << slurp(path("err"));
  const std::vector<std::string> said = lines(slurp(path("err")));
  ASSERT_EQ(said.size(), 1u) << slurp(path("err"));
  EXPECT_EQ(said[0].rfind("texbench: stopped by SIGTERM and still busy ", 0), 0u) << said[0];
  EXPECT_NE(said[0].find("marked unfinished"), std::string::npos) << said[0];
  EXPECT_EQ(readJson(path("out/meta.json"))["status"], "running");
  const CommandResult claims = runTexbench({"claims", path("out")});
  EXPECT_EQ(claims.exit_code, 2) << claims.err;
  EXPECT_NE(claims.err.find("never finished"), std::string::npos) << claims.err;
}

// render draws its frames without a flag to poll: a signal gives exit 130 and one line, never an
// image, whether it came between its steps or in a frame the deadline ended.
TEST_F(Processes, SigintDuringRenderWritesNoImage) {
  const int pid = spawnTexbench({"render", "--technique", "relief", "--steps", "256,32", "--view", "75", "--size",
                                 "4096x4096", "--frames", "50", "--out", path("x.png")},
                                {}, path("err"));
  std::this_thread::sleep_for(std::chrono::milliseconds(1500));
  kill(pid, SIGINT);
  EXPECT_EQ(waitTexbench(pid, 30), 130) << slurp(path("err"));
  const std::vector<std::string> said = lines(slurp(path("err")));
  ASSERT_EQ(said.size(), 1u) << slurp(path("err"));
  EXPECT_EQ(said[0].rfind("texbench: ", 0), 0u) << said[0];
  EXPECT_TRUE(said[0].find("stopped by SIGINT") != std::string::npos ||
              said[0].find("stopped by a signal") != std::string::npos)
      << said[0];
  EXPECT_FALSE(std::filesystem::exists(path("x.png")));
}

// The plotter is a child that may draw for minutes: a signal while it draws is passed on to it,
// and the run says so and exits 130 rather than leaving it drawing behind it.
TEST_F(Processes, SigintWhilePlottingStopsThePlotter) {
  if (std::system("/usr/bin/python3 -c 'import matplotlib' 2>/dev/null") != 0) GTEST_SKIP() << "no matplotlib";
  const int pid = spawnTexbench({"run", "--suite", "quick", "--filter", "^phong:", "--size", "16x16", "--min-time",
                                 "0.01", "--max-time", "0.02", "--cpus", "all", "--quiet", "--plots", "--out", path("out")},
                                {}, path("err"));
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(90);
  while (std::chrono::steady_clock::now() < deadline && !std::filesystem::exists(path("out/plot.log")))
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  ASSERT_TRUE(std::filesystem::exists(path("out/plot.log"))) << slurp(path("err"));
  kill(pid, SIGINT);
  EXPECT_EQ(waitTexbench(pid, 30), 130) << slurp(path("err"));
  // Its last line (a busy machine's warnings may come before it).
  const std::vector<std::string> said = lines(slurp(path("err")));
  ASSERT_FALSE(said.empty());
  EXPECT_NE(said.back().find("texbench: --plots: the plotter was stopped by a signal"), std::string::npos)
      << slurp(path("err"));
  EXPECT_EQ(readJson(path("out/meta.json"))["status"], "complete") << "the run itself had finished";
}

TEST_F(Processes, MergeJoinsShardsIntoTheWholeSuite) {
  const std::string suite = write(
      "s.suite", "phong:view=45\nrelief:steps=8,3:form=uniform|unrolled:view=30\ntexture\nbump:view=0|60\n");
  const auto whole = lines(runTexbench({"run", "--suite", suite, "--list"}).out);
  ASSERT_EQ(whole.size(), 6u);
  for (const char* s : {"1/3", "2/3", "3/3"}) {
    const std::string dir = path(std::string("shard") + s[0]);
    const CommandResult r = runTexbench(with({"run", "--suite", suite, "--shard", s, "--out", dir}, kProcessFast), {}, 120);
    ASSERT_EQ(r.exit_code, 0) << r.err;
  }
  const CommandResult m =
      runTexbench({"merge", path("shard3"), path("shard1"), path("shard2"), "--out", path("merged")});
  ASSERT_EQ(m.exit_code, 0) << m.err;
  const auto rows = readCsv(path("merged/results.csv"));
  ASSERT_EQ(rows.size(), whole.size() + 1);
  for (std::size_t i = 0; i < whole.size(); ++i) EXPECT_EQ(rows[i + 1][0], whole[i]) << "suite order";
  std::set<std::string> sampled;
  for (const auto& row : readCsv(path("merged/samples.csv"))) sampled.insert(row[0]);
  EXPECT_EQ(sampled.size(), whole.size() + 1) << "every config's samples, and the header";
  const auto meta = readJson(path("merged/meta.json"));
  EXPECT_EQ(meta["shard"], "");
  EXPECT_EQ(meta["merged_from"].size(), 3u);
  EXPECT_EQ(meta["status"], "complete");
  EXPECT_EQ(readJson(path("merged/results.json"))["benchmarks"].size(), whole.size());

  expectUsageError(runTexbench({"merge", path("shard1"), path("shard2"), "--out", path("m2")}), "shard 3/3 is missing");
  EXPECT_FALSE(std::filesystem::exists(path("m2")));
  EXPECT_EQ(runTexbench({"merge", path("shard1"), path("shard2"), "--allow-partial", "--out", path("m2"), "--quiet"})
                .exit_code,
            0);
  expectUsageError(runTexbench({"merge", path("shard1"), path("shard1"), "--out", path("m3")}), "given twice");
  expectUsageError(runTexbench({"merge", path("shard1"), path("shard2"), path("shard3"), "--out", path("merged")}),
                   "not empty");
  expectUsageError(runTexbench({"merge", path("shard1"), path("nowhere"), "--out", path("m4")}), "no run directory");
  write("shard2/results.csv", "name,technique\n");
  expectUsageError(runTexbench({"merge", path("shard1"), path("shard2"), path("shard3"), "--out", path("m5")}),
                   "column");
  expectUsageError(runTexbench({"merge", "--out", path("m6")}), "runs");
  EXPECT_FALSE(std::filesystem::exists(path("m5")));
}

TEST_F(Processes, AnOutThatHoldsAnotherRunIsRefused) {
  const std::string suite = write("s.suite", "phong:view=45\n");
  const std::vector<std::string> run = with({"run", "--suite", suite, "--out", path("out")}, kProcessFast);
  ASSERT_EQ(runTexbench(run).exit_code, 0);
  const std::string before = readCsv(path("out/results.csv")).at(1).at(0);
  expectUsageError(runTexbench(run), "exists and is not empty");
  EXPECT_EQ(readCsv(path("out/results.csv")).size(), 2u) << "the first run's files untouched";
  EXPECT_EQ(readCsv(path("out/results.csv")).at(1).at(0), before);
  // Two runs started into one new directory at once: one owns it, the other is refused.
  const std::vector<std::string> slow = with({"run", "--suite", suite, "--out", path("both"), "--size", "48x48",
                                              "--min-time", "0.5", "--max-time", "1", "--quiet"}, {});
  const int a = spawnTexbench(slow), b = spawnTexbench(slow);
  const int ra = waitTexbench(a), rb = waitTexbench(b);
  EXPECT_EQ(std::min(ra, rb), 0) << ra << " " << rb;
  EXPECT_EQ(std::max(ra, rb), 2) << ra << " " << rb;
  const auto rows = readCsv(path("both/results.csv"));
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[1].size(), rows[0].size()) << "whole rows of one run";
}

}  // namespace texbench::testing
