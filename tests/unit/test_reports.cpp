#include <gtest/gtest.h>

#include <sstream>

#include "report/csv.hpp"
#include "report/json_report.hpp"
#include "suite/summary.hpp"
#include "support/scratch_dir.hpp"

namespace texbench {
namespace {

ConfigResult timedResult() {
  ConfigResult r;
  r.spec.name = "relief:steps=16,5:form=uniform";
  r.spec.technique = "relief";
  r.spec.group = 3;
  r.form = "uniform";
  r.timing_source = "cpu-wall";
  for (int i = 0; i < 50; ++i) r.cpu_ms.push_back(10.0 + (i % 5) * 0.1);
  r.gpu_ms.assign(50, -1);
  summarise(r, 1);
  r.ratio = 1.25;
  r.ratio_ci_low = 1.2;
  r.ratio_ci_high = 1.3;
  return r;
}

}  // namespace

TEST(Csv, QuotesOnlyWhatNeedsIt) {
  EXPECT_EQ(csvField("plain"), "plain");
  EXPECT_EQ(csvField("steps=16,5"), "\"steps=16,5\"");
  EXPECT_EQ(csvField("say \"hi\""), "\"say \"\"hi\"\"\"");
  EXPECT_EQ(csvRow({"a", "b,c", ""}), "a,\"b,c\",\n");
}

TEST(Csv, EveryDocumentedColumnIsPresentInOrder) {
  const std::vector<std::string> documented = {
      "name", "technique", "form", "mesh", "tessellation", "triangles", "vertices", "texture", "view",
      "linear_steps", "binary_steps", "shadow", "width", "height", "frames", "median_ms", "mean_ms", "min_ms",
      "p95_ms", "stddev_ms", "cv", "ci_low_ms", "ci_high_ms", "timing_source", "gpu_median_ms", "cpu_median_ms",
      "ratio", "ratio_ci_low", "ratio_ci_high", "compile_ms", "program_bytes", "image_hash", "status", "error"};
  const auto& columns = resultColumns();
  ASSERT_GE(columns.size(), documented.size());
  for (std::size_t i = 0; i < documented.size(); ++i) EXPECT_EQ(columns[i], documented[i]);
  EXPECT_EQ(resultFields(timedResult()).size(), columns.size());
}

TEST(Csv, TimedFieldsParseAndAbsentOnesAreEmpty) {
  const ConfigResult r = timedResult();
  const auto f = resultFields(r);
  const auto at = [&](const std::string& c) {
    const auto& cols = resultColumns();
    return f[static_cast<std::size_t>(std::find(cols.begin(), cols.end(), c) - cols.begin())];
  };
  EXPECT_DOUBLE_EQ(std::stod(at("median_ms")), 10.2);
  EXPECT_DOUBLE_EQ(std::stod(at("ratio")), 1.25);
  EXPECT_EQ(at("gpu_median_ms"), "") << "no GPU time: empty, not zero";
  EXPECT_EQ(at("frames"), "50");
  EXPECT_EQ(at("status"), "ok");
  ConfigResult skipped;
  skipped.spec.name = "tess-displacement";
  skipped.status = Status::skipped;
  skipped.error = "needs GL 4.0";
  const auto s = resultFields(skipped);
  EXPECT_EQ(s[15], "") << "median_ms of a skipped config";
  EXPECT_EQ(s[33], "needs GL 4.0");
}

TEST(Summary, StatisticsOfTheReportedClock) {
  const ConfigResult r = timedResult();
  EXPECT_DOUBLE_EQ(r.median_ms, 10.2);
  EXPECT_DOUBLE_EQ(r.min_ms, 10.0);
  EXPECT_LE(r.ci_low_ms, r.median_ms);
  EXPECT_GE(r.ci_high_ms, r.median_ms);
  EXPECT_EQ(r.timing_source, "cpu-wall");
  EXPECT_EQ(r.gpu_median_ms, -1);
  ConfigResult g = timedResult();
  g.timing_source = "gpu-query";
  g.gpu_ms.assign(50, 2.0);
  summarise(g, 1);
  EXPECT_DOUBLE_EQ(g.median_ms, 2.0);
  EXPECT_DOUBLE_EQ(g.cpu_median_ms, 10.2);
}

TEST(GoogleBenchmarkJson, HasItsFieldNames) {
  const auto entries = benchmarkEntries(timedResult());
  ASSERT_EQ(entries.size(), 1u);
  const auto& e = entries[0];
  for (const char* key : {"name", "run_name", "run_type", "repetitions", "repetition_index", "threads", "iterations",
                          "real_time", "cpu_time", "time_unit"}) {
    EXPECT_TRUE(e.contains(key)) << key;
  }
  EXPECT_EQ(e["run_type"], "iteration");
  EXPECT_EQ(e["time_unit"], "ms");
  EXPECT_EQ(e["iterations"], 50);
  const auto ctx = benchmarkContext({{"date", "2026-12-14T00:00:00Z"}, {"host", "h"}, {"cores", 2}});
  for (const char* key : {"date", "host_name", "executable", "num_cpus", "mhz_per_cpu", "cpu_scaling_enabled",
                          "caches", "library_build_type"}) {
    EXPECT_TRUE(ctx.contains(key)) << key;
  }
}

TEST(GoogleBenchmarkJson, RepetitionsAsGoogleBenchmarkWritesThem) {
  ConfigResult r = timedResult();
  r.repetition.clear();
  for (int i = 0; i < 50; ++i) r.repetition.push_back(i / 20);  // 20, 20 and 10 frames
  summarise(r, 1);
  ASSERT_EQ(r.repetitions, 3);
  const auto entries = benchmarkEntries(r);
  ASSERT_EQ(entries.size(), 3u + 4u);
  for (int k = 0; k < 3; ++k) {
    EXPECT_EQ(entries[static_cast<std::size_t>(k)]["run_type"], "iteration");
    EXPECT_EQ(entries[static_cast<std::size_t>(k)]["repetition_index"], k);
    EXPECT_EQ(entries[static_cast<std::size_t>(k)]["repetitions"], 3);
  }
  EXPECT_EQ(entries[2]["iterations"], 10);
  const char* aggregates[] = {"mean", "median", "stddev", "cv"};
  for (int k = 0; k < 4; ++k) {
    const auto& e = entries[static_cast<std::size_t>(3 + k)];
    EXPECT_EQ(e["run_type"], "aggregate");
    EXPECT_EQ(e["aggregate_name"], aggregates[k]);
    EXPECT_EQ(e["name"], r.spec.name + "_" + aggregates[k]);
    EXPECT_EQ(e["run_name"], r.spec.name);
  }
  EXPECT_EQ(entries[6]["aggregate_unit"], "percentage");
}

using AtomicJson = testing::ScratchDir;

TEST_F(AtomicJson, WritesWholeFilesAndLeavesNoTemporaries) {
  writeJsonAtomically(path("a.json"), {{"x", 1}});
  writeJsonAtomically(path("a.json"), {{"x", 2}});
  std::ifstream in(path("a.json"));
  EXPECT_EQ(nlohmann::json::parse(in)["x"], 2);
  int files = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir_)) files += e.is_regular_file() ? 1 : 0;
  EXPECT_EQ(files, 1);
}

}  // namespace texbench
