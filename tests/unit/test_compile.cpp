// The compile pipeline's pure parts, on lines Mesa 22.3.6's Intel compiler really printed here
// (recorded from `texbench compile`'s KHR_debug messages): the note parser, the rows a config
// gets (the drawn variant over the linked guess, every dropped SIMD width with its reason), the
// step fit against hand-computed values, the compile gate's rule and totals, the claims, the
// estimate per pixel, and compile.csv written and read back.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "compile/compile_claims.hpp"
#include "compile/compile_files.hpp"
#include "compile/compile_gate.hpp"
#include "compile/compile_launch.hpp"
#include "compile/compile_result.hpp"
#include "compile/compiler_notes.hpp"
#include "compile/pixel_estimate.hpp"
#include "compile/step_costs.hpp"
#include "compile/targets.hpp"
#include "core/errors.hpp"

namespace texbench {
namespace {

// As tgl's iris sent them for relief's uniform form at 10+5 steps.
constexpr const char* kVs = "VS SIMD8 shader: 53 inst, 0 loops, 157 cycles, 0:0 spills:fills, 2 sends, scheduled with mode top-down, Promoted 0 constants, compacted 848 to 640 bytes.\n";
constexpr const char* kFs8 = "FS SIMD8 shader: 197 inst, 2 loops, 19230 cycles, 0:0 spills:fills, 5 sends, scheduled with mode top-down, Promoted 0 constants, compacted 3152 to 2512 bytes.\n";
constexpr const char* kFs16 = "FS SIMD16 shader: 255 inst, 2 loops, 20834 cycles, 0:0 spills:fills, 9 sends, scheduled with mode top-down, Promoted 0 constants, compacted 4080 to 3264 bytes.\n";
constexpr const char* kVec4Line = "VS vec4 shader: 7 inst, 0 loops, 20 cycles, 0:0 spills:fills, 1 sends, compacted 112 to 112 bytes.\n";

TEST(CompilerNotes, ParsesAStatisticsLine) {
  const auto n = parseCompilerNote(kFs8);
  ASSERT_TRUE(n);
  EXPECT_EQ(n->kind, CompilerNote::Kind::stats);
  EXPECT_EQ(n->stats, (ShaderStats{ShaderStage::fragment, 8, 197, 2, 19230, 0, 0, 5}));
}

TEST(CompilerNotes, ParsesTheVec4BackEndAndEveryStage) {
  const auto v = parseCompilerNote(kVec4Line);
  ASSERT_TRUE(v);
  EXPECT_EQ(v->stats.simd, kVec4);
  EXPECT_EQ(v->stats.instructions, 7);
  const auto tcs = parseCompilerNote("TCS SIMD8 shader: 45 inst, 0 loops, 760 cycles, 3:4 spills:fills, 9 sends, x");
  ASSERT_TRUE(tcs);
  EXPECT_EQ(tcs->stats.stage, ShaderStage::tess_control);
  EXPECT_EQ(tcs->stats.spills, 3);
  EXPECT_EQ(tcs->stats.fills, 4);
  EXPECT_EQ(parseCompilerNote("TES SIMD8 shader: 92 inst, 0 loops, 977 cycles, 0:0 spills:fills, 3 sends")->stats.stage,
            ShaderStage::tess_evaluation);
}

TEST(CompilerNotes, ParsesWhyAWidthIsMissing) {
  const auto failed = parseCompilerNote("SIMD16 shader failed to compile: Failure to register allocate.  Reduce number of live scalar values to avoid this.\n");
  ASSERT_TRUE(failed);
  EXPECT_EQ(failed->kind, CompilerNote::Kind::width_failed);
  EXPECT_EQ(failed->simd, 16);
  EXPECT_EQ(failed->reason, "Failure to register allocate.  Reduce number of live scalar values to avoid this");
  const auto dropped = parseCompilerNote("SIMD32 shader inefficient\n");
  ASSERT_TRUE(dropped);
  EXPECT_EQ(dropped->kind, CompilerNote::Kind::width_dropped);
  EXPECT_EQ(dropped->simd, 32);
  const auto limited = parseCompilerNote("Shader dispatch width limited to SIMD16: SIMD32 with ray queries.\n");
  ASSERT_TRUE(limited);
  EXPECT_EQ(limited->kind, CompilerNote::Kind::width_limited);
  EXPECT_EQ(limited->simd, 16);
  EXPECT_EQ(parseCompilerNote("Recompiling fragment shader for program GLSL3: ")->kind, CompilerNote::Kind::recompile);
}

TEST(CompilerNotes, IgnoresEverythingElse) {
  for (const char* m : {"", "  ignore sample mask out 0->1", "FS SIMD12 shader: 1 inst, 0 loops, 1 cycles, 0:0 spills:fills, 1 sends",
                        "FS SIMD8 shader: -3 inst, 0 loops, 1 cycles, 0:0 spills:fills, 1 sends", "FS SIMD8 shader: 197 inst"})
    EXPECT_FALSE(parseCompilerNote(m)) << m;
}

CompiledConfig reliefConfig() {
  return {"relief:form=uniform:view=45", "relief", "uniform", 10, 5, {{ShaderStage::vertex, ShaderStage::fragment}}};
}

TEST(CompileRows, EveryWidthOfTheFragmentStageWithTheReasonForAMissingOne) {
  const std::vector<PassNotes> notes{{{kVs, kFs8, kFs16, "SIMD32 shader inefficient\n"}, {}}};
  const std::vector<CompileRow> rows = compileRows(reliefConfig(), "tgl", notes);
  ASSERT_EQ(rows.size(), 4u);
  EXPECT_EQ(rows[0].stage, "vertex");
  EXPECT_EQ(rows[0].simd, "8");
  EXPECT_EQ(rows[1].simd, "8");
  EXPECT_EQ(rows[1].stats.instructions, 197);
  EXPECT_EQ(rows[2].simd, "16");
  EXPECT_EQ(rows[3].simd, "32");
  EXPECT_EQ(rows[3].status, CompileStatus::dropped);
  EXPECT_FALSE(rows[3].has_stats);
  EXPECT_EQ(rows[3].note, "inefficient: no faster than the narrower program");
}

TEST(CompileRows, TheDrawnVariantReplacesTheLinkedGuess) {
  // hsw's crocus compiled the fragment program again at the draw (another key): the drawn one counts.
  const std::string drawn8 = "FS SIMD8 shader: 199 inst, 2 loops, 19300 cycles, 0:0 spills:fills, 5 sends";
  const std::vector<PassNotes> notes{{{kVs, kFs8, kFs16}, {"Recompiling fragment shader for program GLSL3: ", drawn8}}};
  const std::vector<CompileRow> rows = compileRows(reliefConfig(), "hsw", notes);
  ASSERT_EQ(rows.size(), 4u);
  EXPECT_EQ(rows[0].stats.instructions, 53);  // the vertex program was not recompiled: the linked one
  EXPECT_EQ(rows[1].stats.instructions, 199);
  EXPECT_EQ(rows[2].status, CompileStatus::dropped);  // the drawn variant has no SIMD16 program
  EXPECT_EQ(rows[2].note, "not compiled (the compiler gave no reason)");
}

TEST(CompileRows, ASpillingNarrowerProgramExplainsTheWiderOnesAndASilentStageIsKeptVisible) {
  const std::string spilling = "FS SIMD8 shader: 900 inst, 0 loops, 90000 cycles, 12:14 spills:fills, 40 sends";
  const std::vector<PassNotes> notes{{{spilling}, {}}};
  const std::vector<CompileRow> rows = compileRows(reliefConfig(), "skl", notes);
  ASSERT_EQ(rows.size(), 4u);
  EXPECT_EQ(rows[0].status, CompileStatus::unreported);
  EXPECT_EQ(rows[1].stats.spills, 12);
  EXPECT_EQ(rows[2].note, "not tried: the SIMD8 program spills");
  EXPECT_EQ(rows[3].note, "not tried: the SIMD8 program spills");
  const std::vector<PassNotes> failed{{{kVs, kFs8, "SIMD16 shader failed to compile: Failure to register allocate"}, {}}};
  const std::vector<CompileRow> f = compileRows(reliefConfig(), "skl", failed);
  EXPECT_EQ(f[2].note, "failed to compile: Failure to register allocate");
  EXPECT_EQ(f[3].note, "not tried: SIMD16 was dropped");
}

TEST(CompileFiles, RowsRoundTripThroughCompileCsv) {
  std::vector<CompileRow> rows = compileRows(reliefConfig(), "tgl", {{{kVs, kFs8, kFs16, "SIMD32 shader inefficient"}, {}}});
  rows.push_back(configFailureRow(reliefConfig(), "ivb", CompileStatus::failed, "0:12(3): error: x, \"quoted\""));
  const std::string path = (std::filesystem::temp_directory_path() / "texbench-compile-roundtrip.csv").string();
  std::ofstream(path) << compileCsv(rows);
  const std::vector<CompileRow> back = readCompileCsv(path);
  std::filesystem::remove(path);
  ASSERT_EQ(back.size(), rows.size());
  for (std::size_t i = 0; i < rows.size(); ++i) EXPECT_EQ(compileFields(back[i]), compileFields(rows[i])) << i;
  EXPECT_EQ(back[1].stats, rows[1].stats);
}

TEST(CompileFiles, AFileThatIsNotCompileCsvIsNamed) {
  const std::string path = (std::filesystem::temp_directory_path() / "texbench-compile-bad.csv").string();
  std::ofstream(path) << compileCsv({}) << "a,b\n";
  try {
    readCompileCsv(path);
    ADD_FAILURE() << "read a short row";
  } catch (const UsageError& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
  }
  std::filesystem::remove(path);
}

TEST(StepCosts, TheFitRecoversAPlaneExactly) {
  // y = 100 + 17 L + 12 B at five budgets: the fit is exact (hand-made), residual 0.
  const std::vector<int> l{4, 8, 16, 16, 32}, b{4, 4, 4, 8, 4};
  std::vector<double> y;
  for (std::size_t i = 0; i < l.size(); ++i) y.push_back(100 + 17.0 * l[i] + 12.0 * b[i]);
  const StepFit f = fitSteps(l, b, y);
  EXPECT_NEAR(f.base, 100, 1e-9);
  EXPECT_NEAR(f.per_linear, 17, 1e-9);
  EXPECT_NEAR(f.per_binary, 12, 1e-9);
  EXPECT_NEAR(f.residual, 0, 1e-9);
}

TEST(StepCosts, TheResidualIsTheRootMeanSquareOfTheMisfit) {
  // y = 2 + 3 L with +1, -1, +1, -1 added at L = 1, 2, 3, 4, so y = 6, 7, 12, 13. By hand: mean L
  // 2.5, mean y 9.5, Sxy 13, Sxx 5: slope 2.6, intercept 3; residuals 0.4, -1.2, 1.2, -0.4, whose
  // root mean square is sqrt(3.2 / 4) = sqrt(0.8).
  const StepFit f = fitSteps({1, 2, 3, 4}, {0, 0, 0, 0}, {6, 7, 12, 13});
  EXPECT_NEAR(f.per_linear, 2.6, 1e-9);
  EXPECT_NEAR(f.base, 3.0, 1e-9);
  EXPECT_NEAR(f.per_binary, 0.0, 1e-12);
  EXPECT_NEAR(f.residual, std::sqrt(0.8), 1e-9);
}

CompileRow program(const std::string& name, const std::string& form, int l, int b, const std::string& simd,
                   std::int64_t inst, std::int64_t cycles, std::int64_t spills = 0, std::int64_t loops = 0) {
  CompileRow r;
  r.name = name;
  r.technique = "relief";
  r.form = form;
  r.linear_steps = l;
  r.binary_steps = b;
  r.target = "tgl";
  r.stage = "fragment";
  r.simd = simd;
  r.has_stats = true;
  r.stats = {ShaderStage::fragment, std::stoi(simd), inst, loops, cycles, spills, spills, 1};
  return r;
}

TEST(StepCosts, OnlyTheUnrolledLadderIsFittedWithWhereSpillsAndDroppedWidthsBegin) {
  std::vector<CompileRow> rows;
  for (int l : {4, 8, 16, 32, 64})
    rows.push_back(program("relief:steps=" + std::to_string(l) + ",4", "unrolled", l, 4, "8", 50 + 10 * l, 1000 + 800 * l, l >= 32 ? 3 : 0));
  rows.push_back(program("relief:steps=16,8", "unrolled", 16, 8, "8", 50 + 160 + 40, 1000 + 12800 + 4 * 700 - 4 * 0));
  CompileRow d = rows[3];
  d.simd = "16";
  d.has_stats = false;
  d.status = CompileStatus::dropped;
  rows.push_back(d);
  rows.push_back(program("relief:steps=8,4:form=const", "const", 8, 4, "8", 1, 1));
  const StepCostReport report = stepCosts(rows);
  ASSERT_EQ(report.rows.size(), 1u);
  const StepCostRow& r = report.rows[0];
  EXPECT_EQ(r.points, 6);
  EXPECT_NEAR(r.instructions.per_linear, 10, 1e-9);
  EXPECT_NEAR(r.cycles.per_linear, 800, 1e-9);
  EXPECT_EQ(r.spills_from, "32,4");
  EXPECT_EQ(r.simd16_dropped_from, "32,4");
  EXPECT_EQ(r.simd32_dropped_from, "");
}

TEST(PixelEstimate, TheFitEvaluatedAtTheStepsTakenOverTheSimdWidth) {
  StepCostReport costs;
  StepCostRow c{"tgl", "relief", "unrolled", "fragment", "8"};
  c.cycles = {1000, 800, 600, 0};
  costs.rows.push_back(c);
  const std::vector<PixelEstimate> e = estimatePixels(costs, {{"relief:view=45", "relief", "uniform", 3, 5, 73, "llvmpipe (egl)"}});
  ASSERT_EQ(e.size(), 1u);
  EXPECT_DOUBLE_EQ(e[0].cycles_per_thread, 1000 + 800 * 3 + 600 * 5);
  EXPECT_DOUBLE_EQ(e[0].cycles_per_pixel, (1000 + 800 * 3 + 600 * 5) / 8.0);
  EXPECT_EQ(e[0].ns_per_fragment, 73);
}

TEST(CompileGate, IdenticalRunsPassWithNothingAffected) {
  const std::vector<CompileRow> rows{program("a", "unrolled", 10, 5, "8", 400, 14000), program("a", "unrolled", 10, 5, "16", 600, 15000)};
  const CompileComparison c = compareCompileRuns(rows, rows, {});
  EXPECT_FALSE(c.failed());
  EXPECT_EQ(c.unchanged, 1);
  for (const StatTotals& t : c.totals) {
    EXPECT_EQ(t.helped + t.hurt, 0) << t.stat;
    EXPECT_EQ(t.shared_base, t.shared_current) << t.stat;
  }
}

TEST(CompileGate, CyclesPastTheThresholdANewSpillAndADroppedWidthHurt) {
  const std::vector<CompileRow> base{program("a", "unrolled", 10, 5, "8", 400, 10000), program("b", "unrolled", 10, 5, "8", 400, 10000),
                                     program("c", "unrolled", 10, 5, "8", 400, 10000), program("d", "unrolled", 10, 5, "16", 600, 10000),
                                     program("e", "unrolled", 10, 5, "8", 400, 10000)};
  std::vector<CompileRow> current = base;
  current[0].stats.cycles = 10050;  // +0.5%: within 1%
  current[1].stats.cycles = 10200;  // +2%: hurt
  current[2].stats.spills = 2;      // a spill appears
  current[3].status = CompileStatus::dropped;
  current[3].has_stats = false;
  current[3].note = "failed to compile: Failure to register allocate";
  current[4].stats.cycles = 9000;  // -10%: helped
  const CompileComparison c = compareCompileRuns(base, current, {0.01});
  ASSERT_EQ(c.configs.size(), 5u);
  EXPECT_EQ(c.configs[0].verdict, "unchanged");
  EXPECT_EQ(c.configs[1].verdict, "hurt");
  EXPECT_EQ(c.configs[1].reasons.at(0), "fragment SIMD8 cycles 10000 -> 10200 (+2.00%)");
  EXPECT_NEAR(c.configs[1].cycles_ratio, 1.02, 1e-12);
  EXPECT_EQ(c.configs[2].verdict, "hurt");
  EXPECT_EQ(c.configs[3].verdict, "hurt");
  EXPECT_EQ(c.configs[4].verdict, "helped");
  EXPECT_EQ(c.hurt, 3);
  EXPECT_TRUE(c.failed());
  // shader-db's cycles line: five programs shared in base, four in both with figures.
  const StatTotals& cycles = c.totals[1];
  EXPECT_EQ(cycles.stat, "cycles");
  EXPECT_EQ(cycles.shared_base, 40000);
  EXPECT_EQ(cycles.shared_current, 10050 + 10200 + 10000 + 9000);
  EXPECT_EQ(cycles.helped, 1);
  EXPECT_EQ(cycles.hurt, 2);
}

TEST(CompileGate, ConfigsOnlyOneRunHasAreNotesNotVerdicts) {
  const std::vector<CompileRow> base{program("a", "unrolled", 10, 5, "8", 400, 10000)};
  const std::vector<CompileRow> current{program("b", "unrolled", 10, 5, "8", 400, 10000)};
  const CompileComparison c = compareCompileRuns(base, current, {});
  EXPECT_FALSE(c.failed());
  EXPECT_EQ(c.notes.size(), 2u);
}

TEST(CompileClaims, UniformAgainstUnrolledConstAndSpills) {
  const std::vector<CompileRow> rows{program("u", "uniform", 10, 5, "8", 197, 19230, 0, 2),
                                     program("n", "unrolled", 10, 5, "8", 402, 14403),
                                     program("c", "const", 10, 5, "8", 402, 14403),
                                     program("n64", "unrolled", 64, 5, "8", 2000, 60000, 4)};
  const std::vector<CompileClaim> claims = judgeCompileClaims(rows);
  ASSERT_EQ(claims.size(), 4u);
  EXPECT_EQ(claims[0].verdict, "does not hold");  // 197 < 402 instructions
  EXPECT_EQ(claims[0].figures, "uniform/unrolled: relief 10+5 0.49");
  EXPECT_EQ(claims[1].verdict, "holds");          // 19230 > 14403 estimated cycles
  EXPECT_EQ(claims[2].verdict, "holds");
  EXPECT_EQ(claims[3].verdict, "holds");
  EXPECT_EQ(claims[3].figures, "relief from 64+5");
}

TEST(CompileTargets, NamesListsAndRefusals) {
  EXPECT_EQ(parseTargets("all").size(), 7u);
  EXPECT_EQ(parseTargets("").size(), 7u);
  const auto two = parseTargets("tgl,ivb");
  ASSERT_EQ(two.size(), 2u);
  EXPECT_EQ(two[0]->name, "tgl");
  EXPECT_EQ(two[1]->driver, "crocus");
  try {
    parseTargets("tgl,xe9");
    ADD_FAILURE() << "accepted xe9";
  } catch (const UsageError& e) {
    EXPECT_NE(std::string(e.what()).find("ivb hsw bdw skl icl tgl dg2"), std::string::npos) << e.what();
  }
  EXPECT_THROW(parseTargets("tgl,tgl"), UsageError);
  EXPECT_THROW(parseTargets("tgl,"), UsageError);
  EXPECT_EQ(mesaVersionOf("4.6 (Core Profile) Mesa 22.3.6"), "22.3.6");
  EXPECT_EQ(mesaVersionOf("4.6.0 NVIDIA 550.54"), "");
}

TEST(CompileLaunch, TargetsJoinInSuiteOrder) {
  TargetOutcome a{"ivb", true}, b{"tgl", true};
  a.rows = {program("x", "unrolled", 1, 0, "8", 1, 1), program("y", "unrolled", 1, 0, "8", 2, 2)};
  b.rows = {program("y", "unrolled", 1, 0, "8", 3, 3), program("x", "unrolled", 1, 0, "8", 4, 4)};
  for (CompileRow& r : a.rows) r.target = "ivb";
  const std::vector<CompileRow> rows = joinTargets({a, b}, {"x", "y"});
  ASSERT_EQ(rows.size(), 4u);
  EXPECT_EQ(rows[0].name + rows[0].target, "xivb");
  EXPECT_EQ(rows[1].name + rows[1].target, "xtgl");
  EXPECT_EQ(rows[2].name + rows[2].target, "yivb");
  EXPECT_EQ(rows[3].name + rows[3].target, "ytgl");
}

}  // namespace
}  // namespace texbench
