// The tilers' statistics lines (compile/mobile_notes.hpp), each driver's on a line of its format
// with the figures relief's uniform form got on the shims (Mesa 22.3.6), the binning programs as a
// stage of their own in the rows, turnip's "Binning VS" executable, and the target groups.
#include <gtest/gtest.h>

#include "compile/compile_result.hpp"
#include "compile/mobile_notes.hpp"
#include "compile/targets.hpp"
#include "compile/vendor_cost.hpp"
#include "compile/vulkan/vulkan_rows.hpp"
#include "core/errors.hpp"

namespace texbench {
namespace {

constexpr const char* kTilerFreedrenoFrag =
    "FRAG shader: 293 inst, 102 nops, 191 non-nops, 36 mov, 2 cov, 456 dwords, 11 last-baryf, 1 half, 6 full, "
    "8 constlen, 109 cat0, 38 cat1, 76 cat2, 54 cat3, 8 cat4, 8 cat5, 0 cat6, 0 cat7, 0 stp, 0 ldp, 65 sstall, "
    "11 (ss), 95 systall, 7 (sy), 8 waves, 2 loops\n";

TEST(TilerNotes, FreedrenoCountsInstructionsWithTheirNopsAndItsDwordsAsBytes) {
  const auto n = parseTilerNote(kTilerFreedrenoFrag, TilerDriver::freedreno);
  ASSERT_TRUE(n);
  EXPECT_EQ(n->stats.stage, ShaderStage::fragment);
  EXPECT_EQ(n->stats.instructions, 293);  // nops included: each is an issue slot
  EXPECT_EQ(n->stats.loops, 2);
  EXPECT_EQ(n->stats.registers, 6);    // full registers
  EXPECT_EQ(n->stats.occupancy, 8);    // waves
  EXPECT_EQ(n->stats.code_bytes, 456 * 4);
  EXPECT_FALSE(n->stats.has(Stat::cycles));  // ir3 estimates none
  ASSERT_EQ(n->pairs.size(), 26u);
  EXPECT_EQ(n->pairs[1], (std::pair<std::string, std::string>{"nops", "102"}));
}

TEST(TilerNotes, BinningProgramsAreTheirOwnStage) {
  const auto bvert = parseTilerNote("BVERT shader: 33 inst, 4 nops, 29 non-nops, 0 mov, 0 cov, 72 dwords, 0 last-baryf, "
                                    "0 half, 3 full, 8 constlen, 16 waves, 0 loops",
                                    TilerDriver::freedreno);
  ASSERT_TRUE(bvert);
  EXPECT_EQ(bvert->stats.stage, ShaderStage::binning);
  const auto bin = parseTilerNote("MESA_SHADER_VERTEX_BIN shader: 53 inst, 4 threads, 0 loops, 30 uniforms, 15 max-temps, "
                                  "0:0 spills:fills, 0 sfu-stalls, 53 inst-and-stalls, 2 nops",
                                  TilerDriver::v3d);
  ASSERT_TRUE(bin);
  EXPECT_EQ(bin->stats.stage, ShaderStage::binning);
  // Mali's IDVS: the position program bins, the varying program is the vertex stage.
  const char* position = "MESA_SHADER_POSITION shader: 38 inst, 34 tuples, 6 clauses, 2.000000 cycles, 1.333333 arith, "
                         "0.000000 texture, 0.000000 vary, 2.000000 ldst, 28 quadwords, 2 threads, 0 preloads, 0 loops, "
                         "0:0 spills:fills";
  ASSERT_TRUE(parseTilerNote(position, TilerDriver::panfrost));
  EXPECT_EQ(parseTilerNote(position, TilerDriver::panfrost)->stats.stage, ShaderStage::binning);
  const auto varying = parseTilerNote("MESA_SHADER_VARYING shader: 52 inst, 10.000000 cycles, 2 threads, 0 loops, "
                                      "0:0 spills:fills",
                                      TilerDriver::panfrost);
  ASSERT_TRUE(varying);
  EXPECT_EQ(varying->stats.stage, ShaderStage::vertex);
}

TEST(TilerNotes, BifrostAndValhallCyclesAreTheBoundPipesFractionalCycles) {
  const auto g52 = parseTilerNote("MESA_SHADER_FRAGMENT shader: 273 inst, 220 tuples, 36 clauses, 8.916667 cycles, "
                                  "8.916667 arith, 2.000000 texture, 0.500000 vary, 0.000000 ldst, 183 quadwords, "
                                  "2 threads, 16 preloads, 2 loops, 0:0 spills:fills",
                                  TilerDriver::panfrost);
  ASSERT_TRUE(g52);
  EXPECT_DOUBLE_EQ(g52->stats.cycles, 8.916667);
  EXPECT_EQ(g52->stats.instructions, 273);
  EXPECT_EQ(g52->stats.occupancy, 2);
  EXPECT_EQ(g52->stats.code_bytes, 183 * 16);
  EXPECT_TRUE(g52->stats.has(Stat::spills));
  EXPECT_EQ(g52->stats.spills, 0);
  const auto g57 = parseTilerNote("MESA_SHADER_FRAGMENT shader: 303 inst, 2.484375 cycles, 2.484375 fma, 1.515625 cvt, "
                                  "2.375000 sfu, 1.500000 v, 1.000000 t, 0.000000 ls, 160 quadwords, 2 threads, 2 loops, "
                                  "3:5 spills:fills",
                                  TilerDriver::panfrost);
  ASSERT_TRUE(g57);
  EXPECT_DOUBLE_EQ(g57->stats.cycles, 2.484375);
  EXPECT_EQ(g57->stats.spills, 3);
  EXPECT_EQ(g57->stats.fills, 5);
  // Midgard estimates no cycles: its VLIW bundles stand for them (one issued a cycle).
  const auto t860 = parseTilerNote("MESA_SHADER_FRAGMENT shader: 172 inst, 74 bundles, 136 quadwords, 8 registers, "
                                   "2 threads, 2 loops, 0:0 spills:fills",
                                   TilerDriver::panfrost);
  ASSERT_TRUE(t860);
  EXPECT_EQ(t860->stats.cycles, 74);
  EXPECT_EQ(t860->stats.registers, 8);
}

TEST(TilerNotes, V3dCyclesAreInstructionsAndStalls) {
  const auto n = parseTilerNote("MESA_SHADER_FRAGMENT shader: 257 inst, 4 threads, 2 loops, 34 uniforms, 28 max-temps, "
                                "0:0 spills:fills, 3 sfu-stalls, 260 inst-and-stalls, 16 nops",
                                TilerDriver::v3d);
  ASSERT_TRUE(n);
  EXPECT_EQ(n->stats.instructions, 257);
  EXPECT_EQ(n->stats.cycles, 260);
  EXPECT_EQ(n->stats.registers, 28);
  EXPECT_EQ(n->stats.occupancy, 4);
  EXPECT_EQ(costFigure("broadcom").stat, Stat::cycles);
  EXPECT_EQ(costFigure("arm").stat, Stat::cycles);
  EXPECT_EQ(costFigure("qualcomm").stat, Stat::instructions);
}

TEST(TilerNotes, EtnavivLinesToo) {
  const auto n = parseTilerNote("FRAG shader: 30 instructions, 4 temps, 2 immediates, 0 loops", TilerDriver::etnaviv);
  ASSERT_TRUE(n);
  EXPECT_EQ(n->stats.instructions, 30);
  EXPECT_EQ(n->stats.registers, 4);
}

TEST(TilerNotes, WhatIsNoProgramsFiguresIsNothing) {
  // freedreno's recompile notice, a blend shader panfrost makes for itself, a compute one, shapes
  // a line of another driver or a damaged one has.
  for (const char* m : {"FRAG shader: recompiling at draw time: global 0x00000000, vfsamples 0/0, astc 0/0\n",
                        "MESA_SHADER_BLEND shader: 12 inst, 8 tuples, 2 clauses, 0.5 cycles, 0 loops, 0:0 spills:fills",
                        "PAN_SHADER_BLEND shader: 12 inst, 6 bundles",
                        "CL shader: 12 inst, 0 loops",
                        "FRAG shader: -3 inst", "FRAG shader: 3 inst, x loops", "FRAG shader: 3 inst, 1:2 spills",
                        "FRAG shader: 3 inst, 1: spills:fills", "FRAG shader: 0 loops", "FRAG shader: ", "FRAG: 3 inst",
                        "type: 4, local: 0, shared: 0, gpr: 30, inst: 225", "FRAG shader: nan inst", "FRAG shader: 3 inst,,"})
    EXPECT_FALSE(parseTilerNote(m, TilerDriver::freedreno)) << m;
}

CompiledConfig tilerReliefConfig() { return {"relief:form=uniform:view=45", "relief", "uniform", 10, 5, {{ShaderStage::vertex, ShaderStage::fragment}}}; }

TEST(TilerRows, ABinningProgramIsARowAfterThePassOwnAtTheTargetsWave) {
  PassNotes notes;
  notes.built = {"VERT shader: 50 inst, 0 nops, 50 non-nops, 128 dwords, 6 full, 16 waves, 0 loops",
                 "BVERT shader: 33 inst, 4 nops, 72 dwords, 3 full, 16 waves, 0 loops", kTilerFreedrenoFrag};
  const std::vector<CompileRow> rows = compileRows(tilerReliefConfig(), "a530", {notes}, "qualcomm", 32);
  ASSERT_EQ(rows.size(), 3u);
  EXPECT_EQ(rows[0].stage, "vertex");
  EXPECT_EQ(rows[1].stage, "fragment");
  EXPECT_EQ(rows[2].stage, "binning");
  for (const CompileRow& r : rows) {
    EXPECT_EQ(r.simd, "32");
    EXPECT_EQ(r.status, CompileStatus::ok);
    EXPECT_EQ(r.vendor, "qualcomm");
  }
  EXPECT_EQ(rows[2].stats.instructions, 33);
  // No binning line (Midgard has no IDVS): no binning row, and nothing unreported for it.
  PassNotes midgard;
  midgard.built = {"MESA_SHADER_VERTEX shader: 39 inst, 18 bundles, 30 quadwords, 4 registers, 4 threads, 0 loops, 0:0 spills:fills",
                   "MESA_SHADER_FRAGMENT shader: 172 inst, 74 bundles, 136 quadwords, 8 registers, 2 threads, 2 loops, 0:0 spills:fills"};
  const std::vector<CompileRow> m = compileRows(tilerReliefConfig(), "t860", {midgard}, "arm", 1);
  ASSERT_EQ(m.size(), 2u);
  EXPECT_EQ(m[1].simd, "1");
}

TEST(TilerRows, TurnipsBinningVsIsTheBinningStageNotASecondVertexProgram) {
  const auto stat = [](const char* name, double v) { return ExecutableStat{name, v, std::to_string(static_cast<int>(v))}; };
  const Executable vs{"VS", "Vertex", {ShaderStage::vertex}, 64,
                      {stat("Instruction Count", 41), stat("Code size", 102), stat("Max Waves Per Core", 16)}};
  const Executable fs{"FS", "Fragment", {ShaderStage::fragment}, 128, {stat("Instruction Count", 299), stat("Registers used", 6)}};
  const Executable bin{"Binning VS", "Vertex", {ShaderStage::vertex}, 64, {stat("Instruction Count", 26)}};
  const std::vector<CompileRow> rows = vulkanPassRows(tilerReliefConfig(), "a618", "qualcomm", 0, {vs, fs, bin}, "qualcomm");
  ASSERT_EQ(rows.size(), 3u);
  EXPECT_EQ(rows[0].stage, "vertex");
  EXPECT_EQ(rows[0].stats.instructions, 41);
  EXPECT_EQ(rows[0].stats.code_bytes, 102 * 4);  // turnip's code size is in dwords
  EXPECT_EQ(rows[0].stats.occupancy, 16);
  EXPECT_EQ(rows[1].simd, "128");
  EXPECT_EQ(rows[2].stage, "binning");
  EXPECT_EQ(rows[2].stats.instructions, 26);
}

TEST(MobileTargets, GroupsByMakerAndVivanteSaysWhyItHasNone) {
  const auto names = [](std::string_view list) {
    std::vector<std::string> out;
    for (const CompileTarget* t : parseTargets(list)) out.emplace_back(t->name);
    return out;
  };
  EXPECT_EQ(names("qualcomm"), (std::vector<std::string>{"a307", "a420", "a530", "a618", "a630", "a660"}));
  EXPECT_EQ(names("arm"), (std::vector<std::string>{"t860", "g72", "g52", "g57"}));
  EXPECT_EQ(names("broadcom"), (std::vector<std::string>{"v3d42"}));
  EXPECT_EQ(names("mobile").size(), 11u);
  EXPECT_EQ(names("desktop").size(), 28u);
  EXPECT_EQ(names("all").size(), 39u);
  EXPECT_EQ(names("gles").size(), 8u);
  for (const CompileTarget* t : parseTargets("mobile")) {
    EXPECT_TRUE(isMobileTarget(*t)) << t->name;
    EXPECT_TRUE(t->api == CompileApi::vulkan || t->wave > 0) << t->name;  // a GL ES tiler names its width
  }
  try {
    parseTargets("vivante");
    FAIL() << "vivante accepted";
  } catch (const UsageError& e) {
    EXPECT_NE(std::string(e.what()).find("GC400"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace texbench
