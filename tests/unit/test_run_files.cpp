// A run directory written by RunWriter reads back (run_reader) as the results that went in; the
// CSV reader's edge cases and errors; combining repetitions into one result.
#include <gtest/gtest.h>

#include <sstream>

#include <filesystem>
#include <fstream>
#include <tuple>
#include <iterator>

#include "core/errors.hpp"
#include "report/csv.hpp"
#include "report/csv_reader.hpp"
#include "report/run_reader.hpp"
#include "report/run_writer.hpp"
#include "suite/summary.hpp"
#include "support/scratch_dir.hpp"
#include "timing/statistics.hpp"

namespace texbench {
namespace {

ConfigResult timed(const std::string& name, double base, int group, int frames, int repetitions = 1) {
  ConfigResult r;
  r.spec.name = name;
  r.spec.technique = name.substr(0, name.find(':'));
  r.spec.mesh = "plane";
  r.spec.texture = "bricks";
  r.spec.view = 45;
  r.spec.group = group;
  r.spec.index = 7;
  r.form = "uniform";
  r.tessellation = 16;
  r.triangles = 512;
  r.vertices = 289;
  r.linear_steps = 16;
  r.binary_steps = 5;
  r.width = r.height = 64;
  r.compile_ms = 12.5;
  r.program_bytes = 4096;
  r.image_hash = "0123456789abcdef";
  r.warmup_frames = 5;
  r.timing_source = "cpu-wall";
  r.has_steps = true;
  r.steps_budget = "16/5/0";
  r.steps_linear_mean = 6.25;
  r.steps_linear_p95 = 14;
  r.steps_binary_mean = 5;
  r.work_source = "pipeline-statistics";
  r.fragments = 3000;
  r.vertices_shaded = 280;
  r.samples_passed = 2048;
  r.load_avg = 1.25;
  r.other_cpu = 0.875;
  SplitMix64 rng(static_cast<std::uint64_t>(base * 1000));
  for (int i = 0; i < frames; ++i) {
    r.cpu_ms.push_back(base + static_cast<double>(rng.below(1000)) / 10000.0);
    r.gpu_ms.push_back(i % 3 == 0 ? -1 : base / 2);
    r.repetition.push_back(i * repetitions / frames);
    r.round.push_back(i / 4);
  }
  summarise(r, 1);
  return r;
}

ConfigResult skipped(const std::string& name) {
  ConfigResult r;
  r.spec.name = name;
  r.spec.technique = "tess-displacement";
  r.status = Status::skipped;
  r.error = "needs GL 4.0, \"tessellation\"";
  return r;
}

using RunFiles = testing::ScratchDir;

TEST_F(RunFiles, WhatTheWriterWritesTheReaderReadsBack) {
  // A config that failed after its frames were measured (a GL error in its final frame, a
  // repetition whose image differed) keeps its frames and has no clock written: it reads back.
  ConfigResult failed_late = timed("pom:form=const", 3.0, -1, 20);
  failed_late.status = Status::failed;
  failed_late.error = "GL_INVALID_OPERATION in the final frame";
  std::vector<ConfigResult> in{timed("relief:steps=16,5:form=uniform", 4.0, 2, 60),
                               timed("relief:steps=16,5:form=unrolled", 5.0, 2, 61, 3), skipped("tess-displacement:tess=8"), failed_late};
  pairRatios(in, 1);
  {
    RunWriter w(dir_.string(), {{"renderer", "llvmpipe"}, {"date", "2026-12-14T00:00:00Z"}});
    for (const ConfigResult& r : in) w.add(r);
    w.finish("complete", {{"wall_s", 1.5}});
    EXPECT_EQ(w.done(), 4u);
    EXPECT_EQ(w.skipped(), 1);
  }
  const RunData run = readRun(dir_.string());
  EXPECT_EQ(run.meta["status"], "complete");
  EXPECT_EQ(run.meta["configs_done"], 4);
  EXPECT_EQ(run.meta["wall_s"], 1.5);
  ASSERT_EQ(run.results.size(), 4u);
  EXPECT_EQ(run.results[3].timing_source, "");
  for (std::size_t i = 0; i < in.size(); ++i) {
    const ConfigResult &a = in[i], &b = run.results[i];
    EXPECT_EQ(b.spec.name, a.spec.name);
    EXPECT_EQ(b.spec.group, a.spec.group);
    EXPECT_EQ(b.spec.index, a.spec.index);
    EXPECT_EQ(b.status, a.status);
    EXPECT_EQ(b.error, a.error);
    EXPECT_EQ(b.cpu_ms.size(), a.cpu_ms.size());
    for (std::size_t f = 0; f < a.cpu_ms.size(); ++f) {
      EXPECT_NEAR(b.cpu_ms[f], a.cpu_ms[f], 1e-6);
      EXPECT_NEAR(b.gpu_ms[f], a.gpu_ms[f], 1e-6);
      EXPECT_EQ(b.repetition[f], a.repetition[f]);
      EXPECT_EQ(b.round[f], a.round[f]);
    }
    if (a.status != Status::ok) continue;
    EXPECT_NEAR(b.median_ms, a.median_ms, 1e-5 * a.median_ms);
    EXPECT_NEAR(b.ci_low_ms, a.ci_low_ms, 1e-5 * a.median_ms);
    EXPECT_NEAR(b.ratio, a.ratio, 1e-5);
    EXPECT_EQ(b.triangles, a.triangles);
    EXPECT_EQ(b.repetitions, a.repetitions);
    EXPECT_EQ(b.image_hash, a.image_hash);
    EXPECT_EQ(b.program_bytes, a.program_bytes);
    EXPECT_TRUE(b.has_steps);
    EXPECT_EQ(b.steps_budget, a.steps_budget);
    EXPECT_DOUBLE_EQ(b.steps_linear_mean, a.steps_linear_mean);
    EXPECT_DOUBLE_EQ(b.steps_linear_p95, a.steps_linear_p95);
    EXPECT_DOUBLE_EQ(b.steps_binary_mean, a.steps_binary_mean);
    EXPECT_EQ(b.work_source, a.work_source);
    EXPECT_EQ(b.fragments, a.fragments);
    EXPECT_EQ(b.vertices_shaded, a.vertices_shaded);
    EXPECT_EQ(b.tess_evaluations, -1);
    EXPECT_EQ(b.samples_passed, a.samples_passed);
    EXPECT_DOUBLE_EQ(b.load_avg, a.load_avg);
    EXPECT_DOUBLE_EQ(b.other_cpu, a.other_cpu);
    EXPECT_NEAR(b.nsPerFragment(), a.median_ms * 1e6 / 3000, 1e-3);
  }
  EXPECT_EQ(run.results[1].repetitions, 3);
  // Resummarising what was read gives the statistics that were written.
  ConfigResult again = run.results[1];
  summarise(again, 1);
  EXPECT_NEAR(again.ci_high_ms, in[1].ci_high_ms, 1e-9 + 1e-5 * in[1].ci_high_ms);
}

TEST_F(RunFiles, ARunWrittenBeforeTheWorkAndStepColumnsStillReads) {
  {
    RunWriter w(dir_.string(), {{"renderer", "llvmpipe"}});
    w.add(timed("steep:steps=16", 4.0, -1, 20));
    w.finish("complete", {});
  }
  // Cut every column after ssim, as results.csv was before them.
  const std::string path = (dir_ / "results.csv").string();
  std::ifstream in(path);
  std::string text, line;
  while (std::getline(in, line)) {
    std::size_t cut = 0;
    for (std::size_t k = 0; k < requiredResultColumns(); ++k) cut = line.find(',', cut) + 1;
    text += line.substr(0, cut - 1) + "\n";
  }
  in.close();
  std::ofstream(path) << text;
  const RunData run = readRun(dir_.string());
  ASSERT_EQ(run.results.size(), 1u);
  EXPECT_FALSE(run.results[0].has_steps);
  EXPECT_EQ(run.results[0].fragments, -1);
  EXPECT_EQ(run.results[0].work_source, "");
  EXPECT_EQ(run.results[0].other_cpu, -1) << "unknown in a run from before the machine-state columns";
  EXPECT_EQ(run.results[0].load_avg, -1);
}

TEST_F(RunFiles, OnlySchemaOneIsRead) {
  {
    RunWriter w(dir_.string(), {{"renderer", "llvmpipe"}});
    w.add(timed("phong", 1.0, -1, 12));
    w.finish("complete", {});
  }
  const std::string path = (dir_ / "meta.json").string();
  std::ifstream in(path);
  const std::string meta((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  in.close();
  ASSERT_NE(meta.find("\"schema\": 1,"), std::string::npos);
  EXPECT_NO_THROW(readRun(dir_.string()));
  // What merge and compare once took for schema 1: a string, a fraction, other numbers, one
  // past 2^64 (a float to the parser), null, an array, and a long value quoted only in part.
  const std::string deep = std::string(60, '[') + std::string(60, ']');  // deeper is refused before (64 levels)
  for (const std::string bad : {"2", "\"1\"", "1.5", "-1", "null", "[1]", "18446744073709551617", deep.c_str()}) {
    std::string changed = meta;
    changed.replace(changed.find("\"schema\": 1,"), 12, "\"schema\": " + bad + ",");
    std::ofstream(path) << changed;
    try {
      readRun(dir_.string());
      ADD_FAILURE() << "schema " << bad << " was read";
    } catch (const UsageError& e) {
      EXPECT_NE(std::string(e.what()).find("this texbench reads schema 1"), std::string::npos) << e.what();
      EXPECT_LT(std::string(e.what()).size(), 300u) << "the value quoted in part";
    }
  }
}

TEST_F(RunFiles, IntegersOutOfTheirRangeAreRefusedNotWrapped) {
  const auto rewritten = [&](const std::string& file, const std::string& column, const std::string& value) {
    std::filesystem::remove_all(dir_);
    std::filesystem::create_directories(dir_);
    {
      RunWriter w(dir_.string(), {{"renderer", "llvmpipe"}});
      w.add(timed("phong", 1.0, -1, 12));
      w.finish("complete", {});
    }
    const std::string path = (dir_ / file).string();
    std::ifstream in(path);
    std::string header, row, text;
    std::getline(in, header);
    std::size_t at = 0;
    for (std::size_t k = 0, start = 0;; ++k) {
      const std::size_t comma = header.find(',', start);
      if (header.substr(start, comma - start) == column) {
        at = k;
        break;
      }
      start = comma + 1;
    }
    text = header + "\n";
    while (std::getline(in, row)) {
      std::vector<std::string> cells;
      for (std::size_t start = 0;;) {
        const std::size_t comma = row.find(',', start);
        cells.push_back(row.substr(start, comma == std::string::npos ? std::string::npos : comma - start));
        if (comma == std::string::npos) break;
        start = comma + 1;
      }
      cells[at] = value;
      for (std::size_t k = 0; k < cells.size(); ++k) text += (k ? "," : "") + cells[k];
      text += "\n";
    }
    in.close();
    std::ofstream(path) << text;
  };
  const std::string huge(5000, '9');
  for (const auto& [file, column, value] : std::vector<std::tuple<std::string, std::string, std::string>>{
           {"results.csv", "width", "1e19"},
           {"results.csv", "width", "-64"},
           {"results.csv", "triangles", "-2"},
           {"results.csv", "tessellation", "2147483648"},
           {"results.csv", "fragments", huge},
           {"samples.csv", "repetition", "2147483648"}}) {
    rewritten(file, column, value);
    try {
      readRun(dir_.string());
      ADD_FAILURE() << column << " " << value.substr(0, 20) << " was read";
    } catch (const UsageError& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find("column '" + column + "'"), std::string::npos) << what;
      EXPECT_LT(what.size(), 300u) << "the value quoted in part";
    }
  }
}

TEST_F(RunFiles, ReaderErrorsNameTheFileAndTheProblem) {
  const auto message = [&](const std::string& dir) {
    try {
      readRun(dir);
    } catch (const UsageError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message(path("nowhere")).find("no run directory"), std::string::npos);
  std::filesystem::create_directories(path("r"));
  EXPECT_NE(message(path("r")).find("meta.json"), std::string::npos);
  write("r/meta.json", "{not json");
  EXPECT_NE(message(path("r")).find("not valid JSON"), std::string::npos);
  {
    RunWriter w(path("r"), {{"renderer", "x"}});
    w.add(timed("phong:view=45", 2.0, -1, 20));
  }
  EXPECT_EQ(message(path("r")), "no error");
  // A damaged number, a config the results do not hold, a frame count that disagrees.
  std::string csv;
  {
    std::ifstream in(path("r/results.csv"));
    csv.assign(std::istreambuf_iterator<char>(in), {});
  }
  const std::string samples = [&] {
    std::ifstream in(path("r/samples.csv"));
    return std::string(std::istreambuf_iterator<char>(in), {});
  }();
  write("r/samples.csv", samples + "phong:view=45,20,abc,,0,\n");
  EXPECT_NE(message(path("r")).find("column 'cpu_ms' holds 'abc'"), std::string::npos) << message(path("r"));
  // Impossible frame times, which the gate would read as huge changes.
  for (const char* bad : {"-1", "0", "1e308", ""}) {
    write("r/samples.csv", samples + "phong:view=45,20," + std::string(bad) + ",,0,\n");
    EXPECT_NE(message(path("r")).find("column 'cpu_ms' holds '" + std::string(bad) + "', not a frame time"),
              std::string::npos)
        << bad << ": " << message(path("r"));
  }
  write("r/samples.csv", samples + "phong:view=45,20,1.0,-2,0,\n");
  EXPECT_NE(message(path("r")).find("column 'gpu_ms' holds '-2', not a frame time"), std::string::npos);
  write("r/samples.csv", samples + "other,0,1.0,,0,\n");
  EXPECT_NE(message(path("r")).find("'other' is not in results.csv"), std::string::npos);
  write("r/samples.csv", samples + "phong:view=45,20,1.0,,0,\n");
  EXPECT_NE(message(path("r")).find("has 20 frames but samples.csv holds 21"), std::string::npos);
  // Every frame time possible, but not the frames results.csv was summarised from: its median
  // is no longer theirs (the gate would judge frames nobody reported).
  {
    std::istringstream lines(samples);
    std::string doubled, line;
    std::getline(lines, line);
    doubled = line + "\n";
    while (std::getline(lines, line)) {
      std::vector<std::string> f;
      std::stringstream fields(line);
      for (std::string x; std::getline(fields, x, ',');) f.push_back(x);
      f[2] = std::to_string(2 * std::stod(f[2]));
      for (std::size_t k = 0; k < f.size(); ++k) doubled += (k ? "," : "") + f[k];
      doubled += (line.back() == ',' ? ",\n" : "\n");
    }
    write("r/samples.csv", doubled);
    EXPECT_NE(message(path("r")).find("results.csv and samples.csv are not one run's"), std::string::npos)
        << message(path("r"));
  }
  write("r/samples.csv", samples);
  EXPECT_EQ(message(path("r")), "no error");
  // A meta.json nested far deeper than texbench writes: refused before anything walks it (the
  // serializers recurse; 100000 levels overflowed the stack of compare and merge).
  {
    const std::string meta = [&] {
      std::ifstream in(path("r/meta.json"));
      return std::string(std::istreambuf_iterator<char>(in), {});
    }();
    write("r/meta.json", "{\"renderer\": " + std::string(100000, '[') + std::string(100000, ']') + "}");
    EXPECT_NE(message(path("r")).find("nests values more than 64 levels deep"), std::string::npos)
        << message(path("r")).substr(0, 200);
    write("r/meta.json", meta);
  }
  write("r/results.csv", "name,technique\nphong,phong\n");
  EXPECT_NE(message(path("r")).find("no 'form' column"), std::string::npos);
  write("r/results.csv", "");
  EXPECT_NE(message(path("r")).find("is empty"), std::string::npos);
}

TEST_F(RunFiles, ABaselineWithoutSamplesReadsAsResultsWhereThatIsAsked) {
  std::filesystem::create_directories(path("r"));
  {
    RunWriter w(path("r"), {{"renderer", "x"}});
    w.add(timed("phong:view=45", 2.0, -1, 20));
  }
  std::filesystem::remove(path("r/samples.csv"));
  EXPECT_THROW(readRun(path("r")), UsageError) << "compare and merge need the frames";
  const RunData run = readRun(path("r"), Samples::skipped);
  ASSERT_EQ(run.results.size(), 1u);
  EXPECT_NEAR(run.results[0].median_ms, 2.05, 0.05);  // 2 + up to 0.1 of seeded noise
  EXPECT_TRUE(run.results[0].cpu_ms.empty());
}

TEST(CsvReader, QuotedFieldsAndErrors) {
  const CsvTable t = parseCsv("a,b,c\r\n\"x,1\",\"say \"\"hi\"\"\",\"two\nlines\"\nlast,,\"\"\n", "t.csv");
  ASSERT_EQ(t.rows.size(), 2u);
  EXPECT_EQ(t.rows[0], (std::vector<std::string>{"x,1", "say \"hi\"", "two\nlines"}));
  EXPECT_EQ(t.rows[1], (std::vector<std::string>{"last", "", ""}));
  EXPECT_EQ(t.header[2], "c");
  EXPECT_EQ(t.lines[1], 4);
  EXPECT_EQ(t.column("b"), 1u);
  EXPECT_THROW(t.column("d"), UsageError);
  EXPECT_THROW(parseCsv("a,b\n\"open,1\n", "t.csv"), UsageError);
  try {
    parseCsv("a,b\n1,2\n1,2,3\n", "t.csv");
    FAIL();
  } catch (const UsageError& e) {
    EXPECT_NE(std::string(e.what()).find("t.csv:3: 3 fields where the header has 2"), std::string::npos);
  }
  EXPECT_THROW(parseCsv("", "t.csv"), UsageError);
  EXPECT_THROW(readCsv("/nonexistent/x.csv"), UsageError);
  // Issue 28: a file that stops inside its last row was cut short, even where the row parses
  // (its last field lost digits): refused, naming the row's line.
  try {
    parseCsv("a,b\n1,2\n3,4", "t.csv");
    FAIL();
  } catch (const UsageError& e) {
    EXPECT_NE(std::string(e.what()).find("t.csv:3: the last row has no line end"), std::string::npos) << e.what();
  }
}

TEST(CombineRepetitions, PoolsTagsAndJudges) {
  std::vector<ConfigResult> launches{timed("a", 4.0, -1, 30), timed("a", 4.4, -1, 40), timed("a", 4.2, -1, 50)};
  launches[1].compile_ms = 20;
  const ConfigResult c = combineRepetitions(launches, 1);
  EXPECT_EQ(c.status, Status::ok);
  EXPECT_EQ(c.cpu_ms.size(), 120u);
  EXPECT_EQ(c.repetitions, 3);
  EXPECT_EQ(c.repetition.front(), 0);
  EXPECT_EQ(c.repetition[30], 1);
  EXPECT_EQ(c.repetition.back(), 2);
  EXPECT_DOUBLE_EQ(c.compile_ms, 12.5);
  EXPECT_GT(c.repetition_cv, 0.03);  // medians 4.05, 4.45, 4.25
  EXPECT_LT(c.repetition_cv, 0.07);
  // The clustered interval is wider than any launch's own.
  EXPECT_GT(c.ci_high_ms - c.ci_low_ms, launches[0].ci_high_ms - launches[0].ci_low_ms);

  auto broken = launches;
  broken[2].status = Status::failed;
  broken[2].error = "GL_OUT_OF_MEMORY";
  const ConfigResult f = combineRepetitions(broken, 1);
  EXPECT_EQ(f.status, Status::failed);
  EXPECT_EQ(f.error, "repetition 3: GL_OUT_OF_MEMORY");
  auto other = launches;
  other[1].image_hash = "ffffffffffffffff";
  EXPECT_EQ(combineRepetitions(other, 1).status, Status::failed);
  EXPECT_NE(combineRepetitions(other, 1).error.find("different image"), std::string::npos);
  const ConfigResult s = combineRepetitions({skipped("t"), skipped("t")}, 1);
  EXPECT_EQ(s.status, Status::skipped);
  EXPECT_EQ(s.error, skipped("t").error);
}

TEST(PairRatios, PairedByRepetitionTheLaunchEffectCancels) {
  // Launch effects of +-5% hit both members of each launch alike.
  const double launch[] = {1.0, 1.05, 0.95};
  ConfigResult a = timed("pom:form=unrolled", 1.0, 4, 3), b = timed("pom:form=uniform", 1.0, 4, 3);
  a.cpu_ms.clear(), b.cpu_ms.clear(), a.gpu_ms.clear(), b.gpu_ms.clear(), a.repetition.clear(), b.repetition.clear();
  a.round.clear(), b.round.clear();  // measured apart: the ratio of medians, clustered by launch
  SplitMix64 rng(2);
  for (int k = 0; k < 3; ++k) {
    for (int i = 0; i < 100; ++i) {
      const double noise = 1 + static_cast<double>(rng.below(100)) / 10000.0;
      a.cpu_ms.push_back(4.0 * launch[k] * noise);
      b.cpu_ms.push_back(6.0 * launch[k] * noise);
      a.repetition.push_back(k);
      b.repetition.push_back(k);
    }
  }
  summarise(a, 1);
  summarise(b, 1);
  std::vector<ConfigResult> group{a, b};
  pairRatios(group, 1);
  EXPECT_DOUBLE_EQ(group[0].ratio, 1.0);
  EXPECT_NEAR(group[1].ratio, 1.5, 0.01);
  EXPECT_LT(group[1].ratio_ci_high - group[1].ratio_ci_low, 0.02);
  EXPECT_LE(group[1].ratio_ci_low, group[1].ratio);
  EXPECT_GE(group[1].ratio_ci_high, group[1].ratio);
  // A group whose first member did not run has no ratios.
  std::vector<ConfigResult> orphan{skipped("x"), b};
  orphan[0].spec.group = 4;
  pairRatios(orphan, 1);
  EXPECT_EQ(orphan[1].ratio, 0);
}

TEST(PairRatios, RoundByRoundASlowDriftCancels) {
  // The machine slows by 40% over the measurement; each round both members feel the same load.
  ConfigResult a = timed("steep:form=unrolled", 1.0, 5, 4), b = timed("steep:form=uniform", 1.0, 5, 4);
  for (ConfigResult* r : {&a, &b}) r->cpu_ms.clear(), r->gpu_ms.clear(), r->repetition.clear(), r->round.clear();
  SplitMix64 rng(3);
  for (int round = 0; round < 100; ++round) {
    const double drift = 1.0 + 0.4 * round / 100.0;
    for (int f = 0; f < 4; ++f) {
      a.cpu_ms.push_back(4.0 * drift * (1 + static_cast<double>(rng.below(100)) / 5000.0));
      b.cpu_ms.push_back(5.0 * drift * (1 + static_cast<double>(rng.below(100)) / 5000.0));
      a.round.push_back(round);
      b.round.push_back(round);
    }
  }
  summarise(a, 1);
  summarise(b, 1);
  std::vector<ConfigResult> paired{a, b};
  pairRatios(paired, 1);
  EXPECT_EQ(paired[0].ratio, 1.0);
  EXPECT_NEAR(paired[1].ratio, 1.25, 0.005);
  EXPECT_LT(paired[1].ratio_ci_high - paired[1].ratio_ci_low, 0.01);
  // The same frames without their rounds: the drift widens the interval several times over.
  std::vector<ConfigResult> apart{a, b};
  apart[0].round.clear(), apart[1].round.clear();
  pairRatios(apart, 1);
  EXPECT_GT(apart[1].ratio_ci_high - apart[1].ratio_ci_low, 4 * (paired[1].ratio_ci_high - paired[1].ratio_ci_low));
}

TEST(PairedBlockRatios, MatchesBlocksBothHave) {
  const std::vector<double> a{1, 1, 2, 2, 4, 4}, b{3, 3, 5, 5, 12, 12, 7};
  const std::vector<int> ab{0, 0, 1, 1, 3, 3}, bb{0, 0, 2, 2, 3, 3, 4};
  EXPECT_EQ(pairedBlockRatios(a, ab, b, bb), (std::vector<double>{3.0, 3.0}));
  EXPECT_THROW(pairedBlockRatios(a, bb, b, bb), std::invalid_argument);
}

}  // namespace
}  // namespace texbench
