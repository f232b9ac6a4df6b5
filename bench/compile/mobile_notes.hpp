#pragma once
// What the compilers of the tiler GPUs in phones and boards say about each program they build,
// as their Mesa 22.3 drivers hand it to KHR_debug (a SHADER_INFO message), one line a program:
//   freedreno (Adreno, ir3; FD_MESA_DEBUG=shaderdb): "FRAG shader: 156 inst, 40 nops, 116 non-nops,
//     ..., 13 half, 6 full, ..., 16 waves, 0 loops"
//   panfrost, Bifrost: "MESA_SHADER_FRAGMENT shader: 102 inst, 58 tuples, 22 clauses, 2.375000
//     cycles, 2.375000 arith, 1.500000 texture, ..., 2 threads, 0 loops, 0:0 spills:fills"
//   panfrost, Valhall: "... shader: 98 inst, 1.531250 cycles, 1.531250 fma, ..., 2 threads, ..."
//   panfrost, Midgard: "... shader: 60 inst, 34 bundles, 77 quadwords, 10 registers, ..."
//   v3d (VideoCore VI): "MESA_SHADER_FRAGMENT shader: 120 inst, 4 threads, 0 loops, 14 uniforms,
//     22 max-temps, 0:0 spills:fills, 5 sfu-stalls, 125 inst-and-stalls, 11 nops"
//   etnaviv (Vivante): "FRAG shader: 30 instructions, 4 temps, 2 immediates, 0 loops"
// Each is "STAGE shader: " and then ", "-separated "VALUE NAME" pairs (spills and fills as one
// "S:F spills:fills"). Parsing is pure (tested on lines of each driver's format); the words are
// Mesa 22.3's (ir3_gallium.c, bifrost_compile.c, midgard_compile.c, vir.c, etnaviv_shader.c).
#include <optional>
#include <string_view>

#include "compile/compiler_notes.hpp"

namespace texbench {

// The drivers whose lines these are, as compile targets name them (targets.hpp's `driver`).
enum class TilerDriver { freedreno, panfrost, v3d, etnaviv };

// One message of `driver`'s compiler; nothing for a message that is none (a recompile notice, a
// blend shader panfrost builds for a blend mode, a line of another shape), or whose instruction
// count is missing. The stage: a tiler's position-only vertex program, run to bin triangles into
// tiles before the full vertex program (freedreno's BVERT, v3d's VERTEX_BIN, Mali's IDVS
// POSITION), is ShaderStage::binning; Mali's IDVS VARYING program is the vertex stage. The
// figures: instructions, loops, spills:fills, and
//   cycles     Arm: the bound pipe's cycles, Mesa's estimate (the Mali Offline Compiler's
//              figure): the most of arithmetic, texture, varying and load/store cycles a thread;
//              Midgard, which estimates none: its VLIW bundles (one issued a cycle);
//              Broadcom: inst-and-stalls (one QPU instruction a cycle, plus the instructions that
//              wait on the SFU or TMU), the compiler's nearest to a cycle count;
//   registers  Adreno: full registers (vec4); V3D: max-temps; Midgard: registers; Vivante: temps;
//   occupancy  Adreno: waves; V3D, Mali: threads;
//   code_bytes Adreno: dwords x 4; Mali: quadwords x 16.
// Every pair is kept as it came, in `pairs`. The width (simd) is left to the caller: these
// compilers print none.
std::optional<NouveauNote> parseTilerNote(std::string_view message, TilerDriver driver);

}  // namespace texbench
