// Issue 46: every config of a run measured in the same rounds, relative costs from them, the
// machine's speed index, chunks under a memory budget; and a machine that slows halfway
// through a real run (a spinner on the run's own CPU): the speed index moves, relative costs
// do not.
#include <gtest/gtest.h>

#include <sched.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>
#include <set>
#include <thread>

#include "run_command.hpp"
#include "support/scratch_dir.hpp"

namespace texbench::testing {
namespace {

class Interleave : public ScratchDir {};

double num(const std::string& s) { return std::stod(s); }

// config -> round -> frame times, from samples.csv.
std::map<std::string, std::map<int, std::vector<double>>> blocks(const std::string& samples) {
  const auto rows = readCsv(samples);
  std::map<std::string, std::map<int, std::vector<double>>> out;
  for (std::size_t i = 1; i < rows.size(); ++i)
    out[rows[i][col(rows[0], "config")]][std::stoi(rows[i][col(rows[0], "round")])].push_back(
        num(rows[i][col(rows[0], "cpu_ms")]));
  return out;
}

double medianOf(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : (v[n / 2 - 1] + v[n / 2]) / 2;
}

// Each config's relative cost over the given rounds, computed here as the issue defines it:
// per round, its block's median over the round's geometric mean of all blocks; the median;
// scaled, as texbench scales them, to a geometric mean of 1 over the configs.
std::map<std::string, double> relativeOver(const std::map<std::string, std::map<int, std::vector<double>>>& b,
                                           const std::set<int>& rounds) {
  std::map<std::string, std::vector<double>> per;
  for (int k : rounds) {
    double g = 0;
    int n = 0;
    for (const auto& [c, r] : b)
      if (r.count(k)) g += std::log(medianOf(r.at(k))), ++n;
    if (n == 0) continue;
    g /= n;
    for (const auto& [c, r] : b)
      if (r.count(k)) per[c].push_back(std::log(medianOf(r.at(k))) - g);
  }
  std::map<std::string, double> out;
  double mean_log = 0;
  for (auto& [c, v] : per) mean_log += medianOf(v) / static_cast<double>(per.size());
  for (auto& [c, v] : per) out[c] = std::exp(medianOf(v) - mean_log);
  return out;
}

}  // namespace

TEST_F(Interleave, EveryConfigOfARunDrawsInEveryRoundAndGetsARelativeCost) {
  const std::string suite = write("four.suite", "phong:view=45\ntexture:view=45\nrelief:steps=8,3:form=uniform|unrolled:view=30\n");
  const CommandResult r = runTexbench({"run", "--suite", suite, "--size", "48x48", "--min-time", "0.05", "--max-time",
                                       "0.3", "--quiet", "--out", path("out")},
                                      {}, 120);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto rows = readCsv(path("out/results.csv"));
  ASSERT_EQ(rows.size(), 5u);
  const auto& h = rows[0];
  double log_sum = 0;
  for (std::size_t i = 1; i < rows.size(); ++i) {
    const double v = num(rows[i][col(h, "rel_cost")]);
    EXPECT_GT(v, 0) << rows[i][0];
    EXPECT_LE(num(rows[i][col(h, "rel_ci_low")]), v) << rows[i][0];
    EXPECT_GE(num(rows[i][col(h, "rel_ci_high")]), v) << rows[i][0];
    log_sum += std::log(v);
  }
  // The relative costs are scaled to a geometric mean of 1 (to the files' six digits).
  EXPECT_NEAR(std::exp(log_sum / 4), 1.0, 1e-4);
  // Every config drew a block in every kept round: the same rounds for all four, at least ten.
  const auto b = blocks(path("out/samples.csv"));
  ASSERT_EQ(b.size(), 4u);
  std::set<int> rounds;
  for (const auto& [k, v] : b.begin()->second) rounds.insert(k);
  EXPECT_GE(rounds.size(), 10u);
  for (const auto& [c, per] : b) {
    std::set<int> mine;
    for (const auto& [k, v] : per) mine.insert(k);
    EXPECT_EQ(mine, rounds) << c;
  }
  // rounds.csv: one row a kept round, four configs in each, the speed index about 1 at its median.
  const auto rr = readCsv(path("out/rounds.csv"));
  ASSERT_EQ(rr.size(), rounds.size() + 1);
  EXPECT_EQ(rr[0], (std::vector<std::string>{"round", "chunk", "configs", "start_s", "speed_index"}));
  std::vector<double> speed;
  for (std::size_t i = 1; i < rr.size(); ++i) {
    EXPECT_TRUE(rounds.count(std::stoi(rr[i][0]))) << rr[i][0];
    EXPECT_EQ(rr[i][2], "4");
    speed.push_back(num(rr[i][4]));
  }
  // Centred on the median block: some round is the usual speed, 1, and rounds lie either side.
  EXPECT_NE(std::find(speed.begin(), speed.end(), 1.0), speed.end());
  // The reported relative costs are the definition over these very rounds (the median
  // of block over round geometric mean, scaled to a geometric mean of 1), to the files' digits.
  const auto mine = relativeOver(b, rounds);
  for (std::size_t i = 1; i < rows.size(); ++i)
    EXPECT_NEAR(mine.at(rows[i][0]) / num(rows[i][col(h, "rel_cost")]), 1.0, 1e-4) << rows[i][0];
  // The paired group keeps its pairing: its second member's ratio is there.
  EXPECT_FALSE(rows[4][col(h, "ratio")].empty());
  const nlohmann::json meta = readJson(path("out/meta.json"));
  EXPECT_EQ(meta["interleave"]["mode"], "run");
  EXPECT_EQ(meta["interleave"]["rounds_shared"], true);
  EXPECT_EQ(meta["interleave"]["chunks"].size(), 1u);
  EXPECT_EQ(meta["settings"]["interleave"], "run");
  EXPECT_EQ(meta["speed"]["rounds"], static_cast<int>(rounds.size()));
  EXPECT_GE(meta["speed"]["spread"].get<double>(), 0.0);
}

TEST_F(Interleave, GroupAndNoneMeasureApartAndSaySo) {
  const std::string suite = write("three.suite", "phong:view=45\nrelief:steps=8,3:form=uniform|unrolled:view=30\n");
  for (const std::string mode : {"group", "none"}) {
    SCOPED_TRACE(mode);
    const std::string out = path("out-" + mode);
    const CommandResult r = runTexbench({"run", "--suite", suite, "--size", "48x48", "--min-time", "0.05", "--max-time",
                                         "0.2", "--quiet", "--interleave", mode, "--out", out},
                                        {}, 120);
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const nlohmann::json meta = readJson(out + "/meta.json");
    EXPECT_EQ(meta["interleave"]["mode"], mode);
    EXPECT_EQ(meta["interleave"]["rounds_shared"], false);
    // No shared moment, so no speed index: rounds.csv is its header alone.
    EXPECT_EQ(readCsv(out + "/rounds.csv").size(), 1u);
    const auto rows = readCsv(out + "/results.csv");
    ASSERT_EQ(rows.size(), 4u);
    // rel_cost from each config's own level; the group's ratio (paired by its rounds with
    // group, of medians with none).
    for (std::size_t i = 1; i < rows.size(); ++i) EXPECT_GT(num(rows[i][col(rows[0], "rel_cost")]), 0) << rows[i][0];
    EXPECT_GT(num(rows[3][col(rows[0], "ratio")]), 0);
    // Measured apart: no round of one config is a round of another (none), or of another group.
    const auto b = blocks(out + "/samples.csv");
    if (mode == "none") {
      std::set<int> a, c;
      for (const auto& [k, v] : b.at(rows[2][0])) a.insert(k);
      for (const auto& [k, v] : b.at(rows[3][0])) c.insert(k);
      for (int k : a) EXPECT_FALSE(c.count(k)) << k;
    }
  }
  expectUsageError(runTexbench({"run", "--interleave", "sometimes", "--list"}), "--interleave 'sometimes'");
  expectUsageError(runTexbench({"run", "--memory-budget", "lots", "--list"}), "--memory-budget 'lots'");
  expectUsageError(runTexbench({"run", "--reference", "nothing:view=1", "--list"}), "--reference 'nothing:view=1'");
}

TEST_F(Interleave, AMemoryBudgetBelowTheRunsInputsInterleavesInChunksAndSaysSo) {
  const std::string suite = write("three.suite", "phong:view=45\ntexture:view=45\nbump:view=45\n");
  const CommandResult r = runTexbench({"run", "--suite", suite, "--size", "48x48", "--min-time", "0.05", "--max-time",
                                       "0.2", "--memory-budget", "1MiB", "--out", path("out")},
                                      {}, 120);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("exceed --memory-budget 1.00 MiB"), std::string::npos) << r.err;
  const nlohmann::json meta = readJson(path("out/meta.json"));
  ASSERT_EQ(meta["interleave"]["chunks"].size(), 3u) << meta["interleave"].dump();
  const auto& chunk = meta["interleave"]["chunks"];
  for (std::size_t i = 0; i < chunk.size(); ++i) {
    EXPECT_EQ(chunk[i]["configs"], 1);
    EXPECT_GT(chunk[i]["bytes"].get<double>(), 0);
    EXPECT_GE(chunk[i]["rounds"].get<int>(), 10);
    // The largest chunks that fit: no two neighbours would have fitted together.
    if (i + 1 < chunk.size())
      EXPECT_GT(chunk[i]["bytes"].get<double>() + chunk[i + 1]["bytes"].get<double>(), 1 << 20);
  }
  // Chunks never share a round, and rounds.csv numbers each round's chunk.
  const auto b = blocks(path("out/samples.csv"));
  std::map<int, int> owner;
  int which = 0;
  for (const auto& [c, per] : b) {
    for (const auto& [k, v] : per) EXPECT_TRUE(owner.emplace(k, which).second) << c << " round " << k;
    ++which;
  }
  const auto rr = readCsv(path("out/rounds.csv"));
  std::set<std::string> chunks;
  for (std::size_t i = 1; i < rr.size(); ++i) chunks.insert(rr[i][1]);
  EXPECT_EQ(chunks, (std::set<std::string>{"0", "1", "2"}));
  // A budget the whole run fits: one chunk, no note.
  const CommandResult one = runTexbench({"run", "--suite", suite, "--size", "48x48", "--min-time", "0.05",
                                         "--max-time", "0.2", "--memory-budget", "1GiB", "--out", path("one")},
                                        {}, 120);
  ASSERT_EQ(one.exit_code, 0) << one.err;
  EXPECT_EQ(one.err.find("--memory-budget"), std::string::npos) << one.err;
  EXPECT_EQ(readJson(path("one/meta.json"))["interleave"]["chunks"].size(), 1u);
}

TEST_F(Interleave, AReferenceConfigIsOneAndTheOthersAreOverItsBlocks) {
  const std::string suite = write("three.suite", "phong:view=45\ntexture:view=45\nbump:view=45\n");
  const CommandResult r = runTexbench({"run", "--suite", suite, "--size", "48x48", "--min-time", "0.05", "--max-time",
                                       "0.2", "--quiet", "--reference", "texture:view=45", "--out", path("out")},
                                      {}, 120);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto rows = readCsv(path("out/results.csv"));
  ASSERT_EQ(rows.size(), 4u);
  EXPECT_EQ(num(rows[2][col(rows[0], "rel_cost")]), 1.0);
  EXPECT_EQ(readJson(path("out/meta.json"))["reference"], "texture:view=45");
  // phong's rel_cost: the median of its block over texture's block, round by round.
  const auto b = blocks(path("out/samples.csv"));
  std::vector<double> ratios;
  for (const auto& [k, v] : b.at("phong:view=45")) ratios.push_back(medianOf(v) / medianOf(b.at("texture:view=45").at(k)));
  // (The median is taken of the ratios' logarithms: with an even count of rounds, the middle two
  // are averaged geometrically, where medianOf averages them plainly: 0.04% apart once.)
  EXPECT_NEAR(num(rows[1][col(rows[0], "rel_cost")]) / medianOf(ratios), 1.0, 2e-3);
}

TEST_F(Interleave, SigintDuringTheRoundsLeavesEveryFileValidAndNothingHalfMeasured) {
  const std::string suite = write("long.suite", "relief:steps=16,4:form=uniform|unrolled:view=15|45|75\nphong:view=45\n");
  const int pid = spawnTexbench({"run", "--suite", suite, "--out", path("out"), "--size", "64x64", "--min-time", "20",
                                 "--max-time", "30", "--quiet"});
  ASSERT_GT(pid, 0);
  std::this_thread::sleep_for(std::chrono::seconds(6));
  kill(pid, SIGINT);
  EXPECT_EQ(waitTexbench(pid, 60), 130);
  const nlohmann::json meta = readJson(path("out/meta.json"));
  EXPECT_EQ(meta["status"], "interrupted");
  // No config had sampled its 20 s: none is reported, and every file still parses.
  const auto rows = readCsv(path("out/results.csv"));
  ASSERT_EQ(rows.size(), 1u);
  EXPECT_EQ(readJson(path("out/results.json"))["benchmarks"].size(), 0u);
  EXPECT_EQ(readCsv(path("out/samples.csv")).size(), 1u);
  EXPECT_GE(readCsv(path("out/rounds.csv")).size(), 1u);
}

TEST_F(Interleave, AMachineThatSlowsHalfwayMovesTheSpeedIndexAndNotTheRelativeCosts) {
  // The run keeps to CPU 0 and draws in the calling thread; after 10 s a process spinning on
  // CPU 0 takes half of it for the rest of the run. Frames of 15 ms and more (256x256) are
  // stretched alike by the time slices; shorter ones would be stretched by chance (a whole slice
  // or none: docs/timing.md, "Relative cost").
  const std::string filter = "^(sobel|steep|pom|relief):";
  const int pid = spawnTexbench({"run", "--filter", filter, "--size", "256x256", "--cpus", "0", "--lp-threads", "0",
                                 "--keep-disturbed", "--min-time", "3", "--max-time", "3", "--quiet", "--out",
                                 path("out")});
  ASSERT_GT(pid, 0);
  std::this_thread::sleep_for(std::chrono::seconds(10));
  SpinningCore spinner(0);
  ASSERT_TRUE(spinner.started());
  const int status = waitTexbench(pid, 300);
  spinner.stop();
  ASSERT_EQ(status, 0);
  // The speed index shows the step: two levels, the later at least 1.4 times the earlier.
  const auto rr = readCsv(path("out/rounds.csv"));
  ASSERT_GT(rr.size(), 20u);
  double lo = 1e9, hi = 0;
  for (std::size_t i = 1; i < rr.size(); ++i) lo = std::min(lo, num(rr[i][4])), hi = std::max(hi, num(rr[i][4]));
  ASSERT_GT(hi / lo, 1.4) << "the spinner did not slow the run's rounds";
  const double cut = std::sqrt(lo * hi);
  std::set<int> fast, slow;
  for (std::size_t i = 1; i < rr.size(); ++i) (num(rr[i][4]) < cut ? fast : slow).insert(std::stoi(rr[i][0]));
  ASSERT_GE(fast.size(), 5u) << "the spinner started before the rounds";
  ASSERT_GE(slow.size(), 5u) << "the spinner started after the rounds";
  const nlohmann::json meta = readJson(path("out/meta.json"));
  EXPECT_GT(meta["speed"]["spread"].get<double>(), 0.3);
  EXPECT_TRUE(meta["speed"]["warned"].get<bool>());
  // Each config: its frames drew 1.4 times slower or more in the slow rounds, and its relative
  // cost over the fast rounds and over the slow ones agree with each other within 5% and with
  // the reported interval (3% beside it, for the halves' own noise).
  const auto b = blocks(path("out/samples.csv"));
  const auto before = relativeOver(b, fast), after = relativeOver(b, slow);
  const auto rows = readCsv(path("out/results.csv"));
  const auto& h = rows[0];
  ASSERT_GE(rows.size(), 8u);
  for (std::size_t i = 1; i < rows.size(); ++i) {
    const std::string& c = rows[i][0];
    SCOPED_TRACE(c);
    std::vector<double> f, s;
    for (int k : fast) f.push_back(medianOf(b.at(c).at(k)));
    for (int k : slow) s.push_back(medianOf(b.at(c).at(k)));
    EXPECT_GT(medianOf(s) / medianOf(f), 1.4);
    EXPECT_NEAR(after.at(c) / before.at(c), 1.0, 0.05);
    const double low = num(rows[i][col(h, "rel_ci_low")]), high = num(rows[i][col(h, "rel_ci_high")]);
    for (double v : {before.at(c), after.at(c)}) {
      EXPECT_GE(v, low / 1.03);
      EXPECT_LE(v, high * 1.03);
    }
  }
}

}  // namespace texbench::testing

namespace texbench::testing {

TEST_F(Interleave, TheFrontierPricesTheRunByItsRelativeCostsWhenAsked) {
  const std::string suite = write("f.suite", "parallax:view=45\nrelief:steps=8,3:view=45\nsteep:steps=8:view=45\n");
  const CommandResult r = runTexbench({"run", "--suite", suite, "--size", "48x48", "--min-time", "0.05", "--max-time",
                                       "0.2", "--fidelity", "--quiet", "--out", path("run")},
                                      {}, 120);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const CommandResult f = runTexbench({"frontier", path("run"), "--run-cost", "rel", "--out", path("fr")});
  ASSERT_EQ(f.exit_code, 0) << f.err;
  const auto rows = readCsv(path("fr/frontier.csv"));
  ASSERT_GE(rows.size(), 4u);
  const auto results = readCsv(path("run/results.csv"));
  std::map<std::string, std::string> rel;
  for (std::size_t i = 1; i < results.size(); ++i) rel[results[i][0]] = results[i][col(results[0], "rel_cost")];
  for (std::size_t i = 1; i < rows.size(); ++i) {
    EXPECT_EQ(rows[i][col(rows[0], "cost_unit")], "x run mean");
    EXPECT_NEAR(num(rows[i][col(rows[0], "cost")]), num(rel.at(rows[i][col(rows[0], "name")])), 1e-5);
  }
  EXPECT_EQ(readJson(path("fr/frontier.json"))["meta"]["run"]["cost"], "rel_cost");
  expectUsageError(runTexbench({"frontier", path("run"), "--run-cost", "seconds", "--out", path("fr2")}),
                   "--run-cost 'seconds'");
}

}  // namespace texbench::testing
