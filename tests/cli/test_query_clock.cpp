// Runs timed by GL_TIME_ELAPSED: on Mesa's softpipe (through OSMesa), whose queries measure the
// rendering, texbench's query clock is the reported clock, as it would be on a GPU. What such
// a run relies on is checked end to end: the stack named, gpu-query in every output, GPU time
// never above the wall time around it, a paired group's ratio, and compare and ab on top.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <fstream>
#include <map>

#include "run_command.hpp"
#include "support/scratch_dir.hpp"

namespace texbench::testing {
namespace {

const std::vector<std::string> kSoftpipe = {"--backend", "osmesa", "--driver", "softpipe"};
const std::vector<std::string> kQueryFast = {"--size", "32x32", "--min-time", "0.1", "--max-time", "0.4", "--quiet"};
const char kQuerySuite[] = "phong:view=45\nrelief:steps=6,2:form=unrolled|uniform:view=45\n";

class QueryClock : public ScratchDir {
 protected:
  CommandResult run(const std::string& out, std::vector<std::string> extra = {}) {
    const std::string suite = write("s.suite", kQuerySuite);
    std::vector<std::string> args = with(with({"run", "--suite", suite, "--out", out}, kSoftpipe), kQueryFast);
    return runTexbench(with(args, extra), {}, 120);
  }
};

}  // namespace

TEST(QueryClockInfo, SoftpipeIsJudgedTrustedAndSaysSo) {
  const CommandResult r = runTexbench(with({"info", "--json"}, kSoftpipe), {}, 60);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["renderer"], "softpipe");
  EXPECT_EQ(j["driver"], "softpipe");
  EXPECT_EQ(j["context_version"], "3.3");
  EXPECT_EQ(j["tessellation_shaders"], false);
  EXPECT_EQ(j["timer_query"]["trusted"], true) << j["timer_query"].dump();
  EXPECT_EQ(j["timing_source"], "gpu-query");
  const double ratio = j["timer_query"]["ratio"].get<double>();
  EXPECT_GE(ratio, 0.80);
  EXPECT_LE(ratio, 1.05);
}

TEST_F(QueryClock, EveryOutputSaysGpuQueryAndGpuTimeNeverExceedsWallTime) {
  const CommandResult r = run(path("run"));
  ASSERT_EQ(r.exit_code, 0) << r.err;

  const nlohmann::json meta = readJson(path("run/meta.json"));
  EXPECT_EQ(meta["timing_source"], "gpu-query");
  EXPECT_EQ(meta["gpu_queries"], true);
  EXPECT_EQ(meta["timer_trusted"], true) << "the page's clock line reads it";
  EXPECT_EQ(meta["renderer"], "softpipe");
  EXPECT_EQ(meta["stack"]["driver"], "softpipe");
  EXPECT_EQ(meta["stack"]["label"], "softpipe (osmesa)");
  EXPECT_EQ(meta["stack"]["flags"], "--backend osmesa --driver softpipe");

  const auto rows = readCsv(path("run/results.csv"));
  ASSERT_EQ(rows.size(), 4u);
  const auto& h = rows[0];
  for (std::size_t i = 1; i < rows.size(); ++i) {
    const auto& row = rows[i];
    ASSERT_EQ(row[col(h, "status")], "ok") << row[col(h, "error")];
    EXPECT_EQ(row[col(h, "timing_source")], "gpu-query") << row[0];
    const double gpu = std::stod(row[col(h, "gpu_median_ms")]), cpu = std::stod(row[col(h, "cpu_median_ms")]);
    EXPECT_GT(gpu, 0);
    EXPECT_LE(gpu, cpu) << row[0];
    // The reported statistics are the query clock's: the median is the GPU median.
    EXPECT_EQ(row[col(h, "median_ms")], row[col(h, "gpu_median_ms")]) << row[0];
  }
  // The paired group's ratio: uniform over unrolled, inside its interval.
  const auto& uniform = rows[3];
  ASSERT_EQ(uniform[col(h, "form")], "uniform");
  const double ratio = std::stod(uniform[col(h, "ratio")]);
  EXPECT_GT(ratio, 0.2);
  EXPECT_LE(std::stod(uniform[col(h, "ratio_ci_low")]), ratio);
  EXPECT_GE(std::stod(uniform[col(h, "ratio_ci_high")]), ratio);
  EXPECT_EQ(rows[2][col(h, "ratio")], "1");

  const auto samples = readCsv(path("run/samples.csv"));
  ASSERT_GT(samples.size(), 10u);
  for (std::size_t i = 1; i < samples.size(); ++i) {
    const double cpu = std::stod(samples[i][col(samples[0], "cpu_ms")]);
    const double gpu = std::stod(samples[i][col(samples[0], "gpu_ms")]);
    EXPECT_GT(gpu, 0) << "frame " << i << " has no query reading";
    EXPECT_LE(gpu, cpu) << samples[i][0] << " frame " << samples[i][1];
  }

  const nlohmann::json results = readJson(path("run/results.json"));
  EXPECT_EQ(results["context"]["timing_source"], "gpu-query");
  for (const auto& b : results["benchmarks"])
    EXPECT_NE(b["label"].get<std::string>().find("timing_source=gpu-query"), std::string::npos) << b.dump();
}

TEST_F(QueryClock, CompareJudgesQueryTimedRunsOnTheQueryClock) {
  // Never pinned: a busy moment before one of them (tests run two at a time) would pin it alone.
  ASSERT_EQ(run(path("a"), {"--cpus", "all"}).exit_code, 0);
  ASSERT_EQ(run(path("b"), {"--seed", "2", "--cpus", "all"}).exit_code, 0);
  const CommandResult c = runTexbench({"compare", path("a"), path("b"), "--format", "json"}, {}, 60);
  ASSERT_TRUE(c.exit_code == 0 || c.exit_code == 1) << c.err;
  const nlohmann::json j = nlohmann::json::parse(c.out);
  ASSERT_EQ(j["configs"].size(), 3u);
  const auto rows = readCsv(path("a/results.csv"));
  std::map<std::string, double> gpu_median;
  for (std::size_t i = 1; i < rows.size(); ++i) gpu_median[rows[i][0]] = std::stod(rows[i][col(rows[0], "gpu_median_ms")]);
  for (const auto& e : j["configs"]) {
    // The gate compares what the run reported: the GPU medians, not the wall-clock ones.
    ASSERT_TRUE(gpu_median.count(e["name"].get<std::string>())) << e.dump();
    EXPECT_DOUBLE_EQ(e["base_ms"].get<double>(), gpu_median[e["name"].get<std::string>()]) << e.dump();
  }
}

TEST_F(QueryClock, AbMeasuresBothSidesOnTheQueryClock) {
  const std::string suite = write("s.suite", kQuerySuite);
  const CommandResult r = runTexbench(with(with({"ab", "--base-exe", TEXBENCH_BINARY, "--suite", suite, "--out",
                                                     path("ab"), "--repetitions", "2", "--max-repetitions", "2"},
                                                    kSoftpipe),
                                             kQueryFast),
                                      {}, 300);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const std::string side : {"base", "current"}) {
    const nlohmann::json meta = readJson(path("ab/" + side + "/meta.json"));
    EXPECT_EQ(meta["timing_source"], "gpu-query") << side;
    EXPECT_EQ(meta["stack"]["label"], "softpipe (osmesa)") << side;
    const auto rows = readCsv(path("ab/" + side + "/results.csv"));
    for (std::size_t i = 1; i < rows.size(); ++i) EXPECT_EQ(rows[i][col(rows[0], "timing_source")], "gpu-query");
  }
  const CommandResult c = runTexbench({"compare", path("ab/base"), path("ab/current"), "--format", "json"}, {}, 60);
  ASSERT_TRUE(c.exit_code == 0 || c.exit_code == 1) << c.err;
  const nlohmann::json j = nlohmann::json::parse(c.out);
  EXPECT_EQ(j["unit"], "pairs");
  for (const auto& e : j["configs"]) EXPECT_EQ(e["pairs"], 2) << e.dump();
}

TEST(QueryClockErrors, DriversAreCheckedBeforeAnythingRuns) {
  expectUsageError(runTexbench({"run", "--backend", "osmesa", "--driver", "swr", "--out", "/tmp/texbench-never"}),
                   "unknown --driver 'swr'");
  expectUsageError(runTexbench({"run", "--driver", "softpipe", "--out", "/tmp/texbench-never"}),
                   "needs --backend osmesa");
  expectUsageError(runTexbench({"render", "--technique", "phong", "--backend", "egl", "--driver", "llvmpipe"}),
                   "needs --backend osmesa");
  expectUsageError(runTexbench({"info", "--all", "--driver", "softpipe"}), "drop --driver");
  expectUsageError(runTexbench({"info", "--backend", "osmesa", "--driver", ""}), "--driver is given an empty value");
}

}  // namespace texbench::testing
