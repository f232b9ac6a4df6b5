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

namespace texbench {

// The programmable stages texbench's techniques use, in pipeline order.
enum class ShaderStage { vertex, tess_control, tess_evaluation, geometry, fragment };
std::string_view stageName(ShaderStage stage);  // "vertex", "tess_control", ... as compile.csv writes them
// Throws UsageError for a word that is not a stage name.
ShaderStage parseStageName(std::string_view name);

// The vec4 back end (Gen7's vertex stages) runs SIMD4x2; it is written "vec4".
inline constexpr int kVec4 = 0;
std::string simdName(int simd);  // "8", "16", "32", "vec4"

struct ShaderStats {
  ShaderStage stage = ShaderStage::fragment;
  int simd = 8;  // dispatch width, kVec4 for the vec4 back end
  std::int64_t instructions = 0;
  std::int64_t loops = 0;
  std::int64_t cycles = 0;  // the compiler's static estimate: every loop counted as 10 iterations
  std::int64_t spills = 0;
  std::int64_t fills = 0;
  std::int64_t sends = 0;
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

// One KHR_debug message of the compiler; nothing for a message that is none of the above.
std::optional<CompilerNote> parseCompilerNote(std::string_view message);

}  // namespace texbench
