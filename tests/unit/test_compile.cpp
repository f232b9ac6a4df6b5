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
#include "compile/vulkan/vulkan_rows.hpp"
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
  const ShaderStats& st = n->stats;
  EXPECT_EQ(st.stage, ShaderStage::fragment);
  EXPECT_EQ(st.simd, 8);
  EXPECT_EQ(std::vector<double>({st.instructions, st.loops, st.cycles, st.spills, st.fills, st.sends}),
            (std::vector<double>{197, 2, 19230, 0, 0, 5}));
  EXPECT_EQ(st.code_bytes, 2512);  // "compacted 3152 to 2512 bytes"
  EXPECT_TRUE(st.has(Stat::cycles));
  EXPECT_FALSE(st.has(Stat::registers));  // Intel's line names no register count
  EXPECT_FALSE(st.has(Stat::throughput));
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
  r.stats = {ShaderStage::fragment,          std::stoi(simd),
             static_cast<double>(inst),        static_cast<double>(loops),
             static_cast<double>(cycles),      static_cast<double>(spills),
             static_cast<double>(spills),      1};
  for (Stat k : {Stat::instructions, Stat::loops, Stat::cycles, Stat::spills, Stat::fills, Stat::sends}) r.stats.set(k, r.stats.get(k));
  r.vendor = "intel";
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
  StepCostRow c{"tgl", "intel", "relief", "unrolled", "fragment", "8"};
  c.cycles = c.cost = {1000, 800, 600, 0};
  c.has_cycles = true;
  c.cost_unit = "cycles";
  costs.rows.push_back(c);
  // AMD: ACO's inverse throughput per wave of 64, no cycles.
  StepCostRow a{"navi21", "amd", "relief", "unrolled", "fragment", "64"};
  a.cost = {100, 40, 30, 0};
  a.cost_unit = "throughput";
  costs.rows.push_back(a);
  const std::vector<PixelEstimate> e = estimatePixels(costs, {{"relief:view=45", "relief", "uniform", 3, 5, 73, "llvmpipe (egl)"}});
  ASSERT_EQ(e.size(), 2u);
  EXPECT_DOUBLE_EQ(e[0].cycles_per_thread, 1000 + 800 * 3 + 600 * 5);
  EXPECT_DOUBLE_EQ(e[0].cycles_per_pixel, (1000 + 800 * 3 + 600 * 5) / 8.0);
  EXPECT_DOUBLE_EQ(e[0].cost_per_pixel, e[0].cycles_per_pixel);
  EXPECT_EQ(e[0].ns_per_fragment, 73);
  EXPECT_FALSE(e[1].has_cycles);
  EXPECT_DOUBLE_EQ(e[1].cost_per_pixel, (100 + 40 * 3 + 30 * 5) / 64.0);
  EXPECT_EQ(e[1].cost_unit, "throughput");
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

TEST(CompileGate, AConfigGoneFromTheCurrentRunFailsANewOneIsANote) {
  const std::vector<CompileRow> base{program("a", "unrolled", 10, 5, "8", 400, 10000)};
  const std::vector<CompileRow> current{program("b", "unrolled", 10, 5, "8", 400, 10000)};
  const CompileComparison c = compareCompileRuns(base, current, {});
  EXPECT_TRUE(c.failed());  // a compiled in the baseline and is missing now: as a config that stopped working
  EXPECT_EQ(c.hurt, 1);
  ASSERT_EQ(c.configs.size(), 2u);
  EXPECT_EQ(c.configs[0].verdict, "gone");
  EXPECT_EQ(c.notes.size(), 2u);
  // Every program gone (a compile.csv of its header alone) fails, never passes on nothing.
  EXPECT_TRUE(compareCompileRuns(base, {}, {}).failed());
  EXPECT_FALSE(compareCompileRuns({}, current, {}).failed());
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
  EXPECT_EQ(parseTargets("all").size(), 39u);  // 28 desktop, 11 mobile
  EXPECT_EQ(parseTargets("").size(), 39u);
  EXPECT_EQ(parseTargets("desktop").size(), 28u);
  EXPECT_EQ(parseTargets("intel").size(), 11u);  // 7 through GL, 4 through Vulkan
  EXPECT_EQ(parseTargets("nvidia").size(), 10u);
  EXPECT_EQ(parseTargets("amd").size(), 7u);
  EXPECT_EQ(parseTargets("vulkan").size(), 14u);  // and turnip's three
  EXPECT_EQ(parseTargets("nvidia,amd").size(), 17u);
  EXPECT_EQ(parseTargets("intel,tgl").size(), 11u);  // a group may overlap a name
  EXPECT_EQ(parseTargets("device").front()->api, CompileApi::vulkan);
  EXPECT_EQ(parseTargets("all").back()->name, "v3d42");  // device is never in a group
  EXPECT_EQ(parseTargets("desktop").back()->name, "anv-dg2");
  EXPECT_EQ(findTarget("tu102").env_value, "162");
  EXPECT_EQ(findTarget("navi21").driver, "radv");
  const auto two = parseTargets("tgl,ivb");
  ASSERT_EQ(two.size(), 2u);
  EXPECT_EQ(two[0]->name, "tgl");
  EXPECT_EQ(two[1]->driver, "crocus");
  try {
    parseTargets("tgl,xe9");
    ADD_FAILURE() << "accepted xe9";
  } catch (const UsageError& e) {
    EXPECT_NE(std::string(e.what()).find("ivb hsw bdw skl icl tgl dg2 g80"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("a group: all intel nvidia amd qualcomm arm broadcom vivante desktop mobile gl gles vulkan"),
              std::string::npos) << e.what();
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

// What RADV 22.3's null device for navi21 gave for relief's uniform fragment program (10+5), and
// ANV's tgl SIMD8 one, as vkGetPipelineExecutableStatisticsKHR named them.
Executable navi21Fragment() {
  Executable e{"Fragment Shader", "Vulkan Fragment Shader", {ShaderStage::fragment}, 64, {}};
  for (const auto& [name, v] : std::vector<std::pair<std::string, double>>{
           {"Driver pipeline hash", 1611465654966913053.0}, {"SGPRs", 128}, {"VGPRs", 24}, {"Spilled SGPRs", 0},
           {"Spilled VGPRs", 0}, {"Code size", 1080}, {"LDS size", 0}, {"Scratch size", 0}, {"Subgroups per SIMD", 32},
           {"Hash", 1421805268}, {"Instructions", 208}, {"Copies", 10}, {"Branches", 5}, {"Latency", 6684},
           {"Inverse Throughput", 536}, {"VMEM Clause", 4}, {"SMEM Clause", 8}, {"Pre-Sched SGPRs", 22},
           {"Pre-Sched VGPRs", 20}})
    e.stats.push_back({name, v, std::to_string(static_cast<long long>(v))});
  return e;
}

TEST(VulkanRows, RadvStatisticsOntoTheCommonColumns) {
  const auto st = executableStats(navi21Fragment(), "amd");
  ASSERT_TRUE(st);
  EXPECT_EQ(st->instructions, 208);
  EXPECT_EQ(st->registers, 24);  // VGPRs
  EXPECT_EQ(st->code_bytes, 1080);
  EXPECT_EQ(st->occupancy, 32);
  EXPECT_EQ(st->latency, 6684);
  EXPECT_EQ(st->throughput, 536);
  EXPECT_TRUE(st->has(Stat::spills));
  EXPECT_EQ(st->spills, 0);
  EXPECT_FALSE(st->has(Stat::cycles));  // ACO has no cycle estimate of Intel's kind
  EXPECT_FALSE(st->has(Stat::loops));
  Executable spilled = navi21Fragment();
  for (ExecutableStat& s : spilled.stats)
    if (s.name == "Spilled SGPRs" || s.name == "Spilled VGPRs") s.value = s.name == "Spilled SGPRs" ? 3 : 4;
  EXPECT_EQ(executableStats(spilled, "amd")->spills, 7);  // both register files
  // The fuzzer's finding (finding-38-statistic-overflow): counts no program has (1e19 spilled
  // registers twice) overflowed the sum. They are left out of the columns, kept in compiler_stats.
  for (ExecutableStat& s : spilled.stats)
    if (s.name == "Spilled SGPRs" || s.name == "Spilled VGPRs") s.value = 1e19;
  EXPECT_FALSE(executableStats(spilled, "amd")->has(Stat::spills));
}

TEST(VulkanRows, AnvStatisticsAndAnotherDriversByTheirWords) {
  Executable anv{"SIMD8 fragment shader", "SIMD8 fragment shader", {ShaderStage::fragment}, 8,
                 {{"Instruction Count", 195, "195"}, {"SEND Count", 5, "5"}, {"Loop Count", 2, "2"},
                  {"Cycle Count", 19217, "19217"}, {"Spill Count", 0, "0"}, {"Fill Count", 0, "0"},
                  {"Scratch Memory Size", 0, "0"}}};
  const auto st = executableStats(anv, "intel");
  ASSERT_TRUE(st);
  EXPECT_EQ(std::vector<double>({st->instructions, st->loops, st->cycles, st->sends}),
            (std::vector<double>{195, 2, 19217, 5}));
  // A driver texbench does not know (the machine's own GPU): matched by the words of its names.
  Executable other{"Fragment", "", {ShaderStage::fragment}, 32,
                   {{"Register Count", 40, "40"}, {"Binary Size", 4096, "4096"}, {"Instruction count", 300, "300"}}};
  const auto o = executableStats(other, "nvidia");
  ASSERT_TRUE(o);
  EXPECT_EQ(o->instructions, 300);
  EXPECT_EQ(o->registers, 40);
  EXPECT_EQ(o->code_bytes, 4096);
  // Nothing that gives an instruction count: no figures, never zeros.
  EXPECT_FALSE(executableStats(Executable{"x", "", {ShaderStage::fragment}, 32, {{"Something", 1, "1"}}}, "nvidia"));
}

TEST(VulkanRows, MergedStagesWidthsAndUnreportedPrograms) {
  CompiledConfig c{"t:view=45", "tess-displacement", "none", 0, 0,
                   {{ShaderStage::vertex, ShaderStage::tess_control, ShaderStage::tess_evaluation, ShaderStage::fragment}}};
  Executable merged = navi21Fragment();
  merged.name = "Vertex + Tessellation Control Shaders";
  merged.stages = {ShaderStage::vertex, ShaderStage::tess_control};
  Executable wave32 = navi21Fragment();
  wave32.subgroup_size = 32;
  const std::vector<CompileRow> rows = vulkanPassRows(c, "navi21", "amd", 0, {merged, navi21Fragment(), wave32});
  ASSERT_EQ(rows.size(), 5u);
  EXPECT_EQ(rows[0].stage, "vertex");
  EXPECT_EQ(rows[0].status, CompileStatus::unreported);
  EXPECT_EQ(rows[0].note, "compiled into the tess_control program (the hardware runs them as one)");
  EXPECT_EQ(rows[1].stage, "tess_control");
  EXPECT_EQ(rows[1].status, CompileStatus::ok);
  EXPECT_EQ(rows[2].stage, "tess_evaluation");
  EXPECT_EQ(rows[2].note, "the driver reported no program for this stage");
  EXPECT_EQ(rows[3].simd, "32");  // the narrower wave first
  EXPECT_EQ(rows[4].simd, "64");
  EXPECT_EQ(rows[4].vendor, "amd");
  EXPECT_EQ(rows[4].compiler_stats.front().first, "Driver pipeline hash");  // verbatim, in the driver's order
  EXPECT_TRUE(isPrimaryProgram(rows[3], rows));
  EXPECT_FALSE(isPrimaryProgram(rows[4], rows));
}

// As Debian's nouveau (Mesa 22.3.6) sent them on the drm-shim: TU102's relief uniform fragment
// program, and G80's (nv50) with its loops.
TEST(NouveauNotes, ParsesShaderInfoLines) {
  const auto n = parseNouveauNote("type: 4, local: 0, shared: 0, gpr: 30, inst: 225, bytes: 3600, cached: 0");
  ASSERT_TRUE(n);
  EXPECT_EQ(n->stats.stage, ShaderStage::fragment);
  EXPECT_EQ(n->stats.instructions, 225);
  EXPECT_EQ(n->stats.registers, 30);
  EXPECT_EQ(n->stats.code_bytes, 3600);
  EXPECT_EQ(n->stats.spills, 0);
  EXPECT_EQ(n->stats.simd, 32);
  EXPECT_FALSE(n->stats.has(Stat::loops));
  EXPECT_EQ(n->pairs.size(), 7u);
  EXPECT_EQ(n->pairs[6], (std::pair<std::string, std::string>{"cached", "0"}));
  const auto nv50 = parseNouveauNote("type: 0, local: 16, shared: 0, gpr: 26, inst: 322, loops: 2, bytes: 2192");
  ASSERT_TRUE(nv50);
  EXPECT_EQ(nv50->stats.stage, ShaderStage::vertex);
  EXPECT_EQ(nv50->stats.loops, 2);
  EXPECT_EQ(nv50->stats.spills, 16);  // local memory: where spills go
  EXPECT_EQ(parseNouveauNote("type: 1, local: 0, shared: 0, gpr: 8, inst: 20, bytes: 1, cached: 0")->stats.stage,
            ShaderStage::tess_control);
  for (const char* bad : {"", "type: 4", "type: 9, gpr: 1, inst: 2", "type: 4, gpr: x, inst: 2", "type: 4, gpr: -1, inst: 2",
                          "FS SIMD8 shader: 197 inst, 2 loops", "type: 4, gpr: 30, inst: 225, bytes", "type:4,gpr:1,inst:2"})
    EXPECT_FALSE(parseNouveauNote(bad)) << bad;
}

TEST(NouveauNotes, RowsOneProgramAStageNoWidthsDropped) {
  const CompiledConfig c = reliefConfig();
  const std::vector<CompileRow> rows =
      compileRows(c, "tu102", {{{"type: 0, local: 0, shared: 0, gpr: 12, inst: 40, bytes: 640, cached: 0",
                                 "type: 4, local: 0, shared: 0, gpr: 30, inst: 225, bytes: 3600, cached: 0"}, {}}},
                  "nvidia");
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[1].stage, "fragment");
  EXPECT_EQ(rows[1].simd, "32");
  EXPECT_EQ(rows[1].vendor, "nvidia");
  EXPECT_EQ(rows[1].compiler_stats.size(), 7u);
  // Intel's lines mean nothing to nouveau's reader: the stage is unreported, not misread.
  EXPECT_EQ(compileRows(c, "tu102", {{{kFs8}, {}}}, "nvidia")[1].status, CompileStatus::unreported);
}

TEST(CompileFiles, SchemaTwoRoundTripsAndSchemaOneIsReadAsIntels) {
  std::vector<CompileRow> rows = vulkanPassRows(CompiledConfig{"r", "relief", "uniform", 10, 5, {{ShaderStage::fragment}}},
                                                "navi21", "amd", 0, {navi21Fragment()});
  const std::string path = (std::filesystem::temp_directory_path() / "texbench-compile-schema2.csv").string();
  std::ofstream(path) << compileCsv(rows);
  const std::vector<CompileRow> back = readCompileCsv(path);
  ASSERT_EQ(back.size(), 1u);
  EXPECT_EQ(compileFields(back[0]), compileFields(rows[0]));
  EXPECT_EQ(back[0].stats.reported, rows[0].stats.reported);
  // A schema-1 file (before NVIDIA and AMD): no vendor, no later figures.
  std::ofstream(path) << "name,technique,form,linear_steps,binary_steps,target,pass,stage,simd,instructions,loops,"
                         "cycles,spills,fills,sends,status,note\n"
                         "r,relief,uniform,10,5,tgl,0,fragment,8,197,2,19230,0,0,5,ok,\n";
  const std::vector<CompileRow> old = readCompileCsv(path);
  std::filesystem::remove(path);
  ASSERT_EQ(old.size(), 1u);
  EXPECT_EQ(old[0].vendor, "intel");
  EXPECT_EQ(old[0].stats.cycles, 19230);
  EXPECT_FALSE(old[0].stats.has(Stat::registers));
}

TEST(CompileGate, EachVendorJudgedByItsOwnFigure) {
  std::vector<CompileRow> amd = vulkanPassRows(CompiledConfig{"r", "relief", "uniform", 10, 5, {{ShaderStage::fragment}}},
                                               "navi21", "amd", 0, {navi21Fragment()});
  std::vector<CompileRow> slower = amd;
  slower[0].stats.throughput = 560;  // ACO's inverse throughput +4.5%
  const CompileComparison c = compareCompileRuns(amd, slower, {});
  EXPECT_TRUE(c.failed());
  EXPECT_EQ(c.configs[0].reasons.at(0), "fragment SIMD64 throughput 536 -> 560 (+4.48%)");
  std::vector<CompileRow> fewer_waves = amd;
  fewer_waves[0].stats.occupancy = 16;
  EXPECT_TRUE(compareCompileRuns(amd, fewer_waves, {}).failed());
  std::vector<CompileRow> more_latency = amd;  // latency alone is not the gate's figure
  more_latency[0].stats.latency = 9000;
  EXPECT_FALSE(compareCompileRuns(amd, more_latency, {}).failed());
  const std::vector<CompileRow> nv = compileRows(reliefConfig(), "tu102",
      {{{"type: 4, local: 0, shared: 0, gpr: 30, inst: 225, bytes: 3600, cached: 0"}, {}}}, "nvidia");
  std::vector<CompileRow> grown = nv;
  grown[1].stats.instructions = 240;
  EXPECT_TRUE(compareCompileRuns(nv, grown, {}).failed());
  // The totals name only the figures some program reports: no cycles line for nouveau.
  for (const StatTotals& t : compareCompileRuns(nv, grown, {}).totals) EXPECT_NE(t.stat, "cycles");
}

TEST(CompileGate, AWidthAVulkanDriverStopsMakingOrAProgramNoLongerReportedHurts) {
  // ANV writes no dropped row: a SIMD16 program present in the baseline and absent now is hurt.
  const std::vector<CompileRow> base{program("a", "unrolled", 10, 5, "8", 400, 10000), program("a", "unrolled", 10, 5, "16", 600, 12000)};
  const std::vector<CompileRow> current{base[0]};
  const CompileComparison c = compareCompileRuns(base, current, {});
  EXPECT_TRUE(c.failed());
  EXPECT_EQ(c.configs.at(0).reasons.at(0), "fragment SIMD16 no longer compiled");
  EXPECT_EQ(compareCompileRuns(current, base, {}).configs.at(0).verdict, "helped");  // the width back
  std::vector<CompileRow> silent = base;
  silent[1].status = CompileStatus::unreported;
  silent[1].has_stats = false;
  silent[1].note = "the compiler reported no program for this stage";
  EXPECT_TRUE(compareCompileRuns(base, silent, {}).failed());
}

TEST(CompileFiles, ADamagedSchemaTwoFileAndAnUnknownVendorAreRefused) {
  const std::string path = (std::filesystem::temp_directory_path() / "texbench-compile-damaged.csv").string();
  std::vector<CompileRow> rows = vulkanPassRows(CompiledConfig{"r", "relief", "uniform", 10, 5, {{ShaderStage::fragment}}},
                                                "navi21", "amd", 0, {navi21Fragment()});
  // The vendor column cut out of a schema-2 file: the later figures betray it.
  std::string text = compileCsv(rows);
  const auto cut = [](std::string line) {
    std::vector<std::string> f;
    std::size_t at = 0;
    while (at <= line.size()) {
      const std::size_t comma = std::min(line.find(',', at), line.size());
      f.push_back(line.substr(at, comma - at));
      at = comma + 1;
    }
    f.erase(f.begin() + 6);  // vendor
    std::string out;
    for (const std::string& x : f) out += (out.empty() ? "" : ",") + x;
    return out;
  };
  const std::size_t nl = text.find('\n');
  std::ofstream(path) << cut(text.substr(0, nl)) << "\n" << cut(text.substr(nl + 1, text.size() - nl - 2)) << "\n";
  EXPECT_THROW(readCompileCsv(path), UsageError);
  rows[0].vendor = "amdd";
  std::ofstream(path) << compileCsv(rows);
  try {
    readCompileCsv(path);
    ADD_FAILURE() << "took vendor amdd";
  } catch (const UsageError& e) {
    EXPECT_NE(std::string(e.what()).find("vendor 'amdd'"), std::string::npos) << e.what();
  }
  rows[0].vendor = "0x10de";  // a GPU's own driver, named by its PCI vendor id: `device`'s rows
  rows[0].target = "device";
  std::ofstream(path) << compileCsv(rows);
  EXPECT_EQ(readCompileCsv(path).at(0).vendor, "0x10de");
  std::filesystem::remove(path);
  // A statistic a driver names twice keeps both in compile.json.
  rows[0].compiler_stats = {{"VGPRs", "24"}, {"VGPRs", "32"}};
  const auto j = compileJson(rows, nlohmann::ordered_json::object());
  EXPECT_EQ(j["rows"][0]["compiler_stats"]["VGPRs (2)"], "32");
}

TEST(CompileClaims, AmdAsksOccupancyAndNouveauHasNoEstimate) {
  const auto amdRow = [](const std::string& form, std::int64_t inst, std::int64_t tp, std::int64_t waves) {
    std::vector<CompileRow> r = vulkanPassRows(CompiledConfig{form, "relief", form, 10, 5, {{ShaderStage::fragment}}},
                                               "navi21", "amd", 0, {navi21Fragment()});
    r[0].stats.instructions = inst;
    r[0].stats.throughput = tp;
    r[0].stats.occupancy = waves;
    return r[0];
  };
  const std::vector<CompileClaim> a =
      judgeCompileClaims({amdRow("uniform", 208, 536, 32), amdRow("unrolled", 420, 480, 24), amdRow("const", 420, 480, 24)});
  ASSERT_EQ(a.size(), 5u);
  EXPECT_EQ(a[0].vendor, "amd");
  EXPECT_EQ(a[0].verdict, "does not hold");  // the loop is the smaller program
  EXPECT_EQ(a[1].verdict, "holds");          // 536 > 480
  EXPECT_EQ(a[2].verdict, "holds");          // const within 2% of unrolled's size: unrolled (ACO counts no loops)
  EXPECT_EQ(a[4].verdict, "holds");          // 32 -> 24 waves
  EXPECT_EQ(a[4].figures, "waves per SIMD, uniform -> unrolled: relief 10+5 32 -> 24");
  const std::vector<CompileRow> nv = compileRows(
      CompiledConfig{"u", "relief", "uniform", 10, 5, {{ShaderStage::fragment}}}, "tu102",
      {{{"type: 4, local: 0, shared: 0, gpr: 30, inst: 225, bytes: 3600, cached: 0"}, {}}}, "nvidia");
  const std::vector<CompileClaim> n = judgeCompileClaims(nv);
  ASSERT_EQ(n.size(), 4u);
  EXPECT_EQ(n[1].verdict, "cannot tell");
}

}  // namespace
}  // namespace texbench
