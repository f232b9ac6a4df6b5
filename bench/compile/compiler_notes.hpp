#pragma once
// What Intel's back-end compiler says about each program it builds, as the driver hands it to
// KHR_debug (iris/crocus pass brw's shader_debug_log and shader_perf_log to the GL debug
// callback): one statistics line per stage and SIMD width,
//   "FS SIMD16 shader: 30 inst, 1 loops, 8518 cycles, 0:0 spills:fills, 2 sends, ..."
//   "VS vec4 shader: 7 inst, 0 loops, 20 cycles, 0:0 spills:fills, 1 sends, ..."
// and performance notes, of which the ones that say why a SIMD width is missing matter:
//   "SIMD16 shader failed to compile: <reason>", "SIMD32 shader inefficient",
//   "Shader dispatch width limited to SIMD16: <reason>".
// Parsing is pure (tested on recorded lines); the words are Mesa 22.3's (brw_fs_generator.cpp,
// brw_vec4_generator.cpp, brw_fs.cpp).
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace texbench {

// The programmable stages texbench's techniques use, in pipeline order; then `binning`, the
// position-only vertex program a tiler GPU (Adreno, VideoCore, Mali's IDVS) compiles beside the
// vertex stage and runs first, to sort triangles into tiles: a program of its own, with its cost.
enum class ShaderStage { vertex, tess_control, tess_evaluation, geometry, fragment, binning };
std::string_view stageName(ShaderStage stage);  // "vertex", "tess_control", ..., "binning" as compile.csv writes them
// Throws UsageError for a word that is not a stage name.
ShaderStage parseStageName(std::string_view name);

// The vec4 back end (Gen7's vertex stages) runs SIMD4x2; it is written "vec4".
inline constexpr int kVec4 = 0;
std::string simdName(int simd);  // "8", "16", "32", "vec4"

// The figures compile.csv has a column for, common to every compiler; each compiler fills the
// ones it reports (docs/compile.md says what each means per vendor, and what it is not).
enum class Stat {
  instructions,  // instructions in the program
  loops,         // loops left in it (Intel; nouveau's nv50)
  cycles,        // Intel's static estimate: every loop counted as 10 iterations
  spills,        // Intel: spill instructions; AMD: SGPRs + VGPRs spilled; NVIDIA: local memory bytes
  fills,         // Intel: fill instructions
  sends,         // Intel: send messages (memory, sampler)
  registers,     // AMD: VGPRs; NVIDIA: GPRs per thread
  code_bytes,    // the program's machine code, bytes
  occupancy,     // AMD: waves per SIMD
  latency,       // AMD (ACO): estimated cycles one wave takes, stalls included
  throughput,    // AMD (ACO): estimated inverse throughput, cycles per wave when many run
};
inline constexpr int kStatCount = 11;
std::string_view statName(Stat s);  // the compile.csv column

struct ShaderStats {
  ShaderStage stage = ShaderStage::fragment;
  int simd = 8;  // dispatch width: SIMD8/16/32 (Intel), a wave of 32 or 64 (AMD), a warp (32); kVec4
  // Counts but for Arm's cycles, which Mesa estimates in fractions of a cycle (0.3125): every
  // figure is held as a double, and compile.csv writes a whole one without a decimal point.
  double instructions = 0;
  double loops = 0;
  double cycles = 0;
  double spills = 0;
  double fills = 0;
  double sends = 0;
  double registers = 0;
  double code_bytes = 0;
  double occupancy = 0;
  double latency = 0;
  double throughput = 0;
  unsigned reported = 0;  // a bit per Stat: the figures this compiler gave (the others are empty)

  bool has(Stat s) const { return (reported >> static_cast<int>(s)) & 1u; }
  double get(Stat s) const;
  void set(Stat s, double value);
  friend bool operator==(const ShaderStats&, const ShaderStats&) = default;
};

struct CompilerNote {
  enum class Kind {
    stats,           // `stats` holds one program's figures
    width_failed,    // `simd` was tried and did not compile; `reason` says why
    width_dropped,   // `simd` compiled but was thrown away (SIMD32 no faster than SIMD16)
    width_limited,   // no width above `simd` will be tried; `reason` says why
    spilled,         // the stage's program spills registers (the stats line counts them)
    recompile,       // the draw needed another variant than the one built at link time
  };
  Kind kind = Kind::stats;
  ShaderStats stats;
  int simd = 0;
  std::string reason;
};

// One KHR_debug message of Intel's compiler; nothing for a message that is none of the above.
std::optional<CompilerNote> parseCompilerNote(std::string_view message);

// One KHR_debug SHADER_INFO message of nouveau's compiler (nv50_ir, reported by nvc0_program.c
// and nv50_program.c): "type: 4, local: 0, shared: 0, gpr: 30, inst: 225, bytes: 3600, cached: 0"
// (nv50 adds "loops: 2"). type is Gallium's stage (0 vertex .. 4 fragment), local the spill memory
// in bytes; every pair kept as it came, in `pairs`. Nothing for a message that is not one, or whose
// type, gpr or inst is missing. The warp (32) is the width: the compiler does not name one.
// One program's figures and the compiler's own words for them (nouveau's pairs, a tiler's).
struct ProgramNote {
  ShaderStats stats;
  std::vector<std::pair<std::string, std::string>> pairs;
};
using NouveauNote = ProgramNote;
std::optional<NouveauNote> parseNouveauNote(std::string_view message);

}  // namespace texbench
