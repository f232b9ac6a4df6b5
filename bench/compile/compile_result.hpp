#pragma once
// What `texbench compile` produces: one row per config, target, pass, stage and SIMD width, as
// compile.csv writes it. Plain data between the stages (collect, write, read, analyse, gate).
#include <string>
#include <vector>

#include "compile/compiler_notes.hpp"

namespace texbench {

// ok: the program was compiled at this width. dropped: the compiler tried or skipped this width
// and gave it up (the note says why). failed: the config's programs did not build for this
// target (the note is the compiler's first error line). skipped: the target cannot run the
// technique at all (too old a GL: the reason). unreported: the stage compiled but the compiler
// said nothing of it (kept visible rather than silently missing).
enum class CompileStatus { ok, dropped, failed, skipped, unreported };
std::string_view compileStatusName(CompileStatus s);
// Throws UsageError for an unknown word.
CompileStatus parseCompileStatus(std::string_view word);

struct CompileRow {
  std::string name;  // the config key, as results.csv writes it
  std::string technique;
  std::string form;
  int linear_steps = 0;
  int binary_steps = 0;
  std::string target;
  int pass = 0;                // 0-based; multi-pass techniques compile one program a pass
  std::string stage;           // "vertex", "tess_control", "tess_evaluation", "fragment"; "" for a failed config
  std::string simd;            // "8", "16", "32", "vec4"; "" where no program exists
  bool has_stats = false;      // ok rows: the figures below are the compiler's
  ShaderStats stats;           // stage and simd repeated as typed values
  CompileStatus status = CompileStatus::ok;
  std::string note;            // why a width was dropped, why a config failed or was skipped
};

// What one config's programs are, for the rows: its identity and each pass's stages.
struct CompiledConfig {
  std::string name, technique, form;
  int linear_steps = 0, binary_steps = 0;
  std::vector<std::vector<ShaderStage>> pass_stages;
};

// The compiler's notes for one pass, as they arrived: while the program was linked (the driver
// compiles a guess at the state it will meet) and while it was drawn (the variant the draw
// really needed, when the guess was wrong).
struct PassNotes {
  std::vector<std::string> built;
  std::vector<std::string> drawn;
};

// The rows of one config on one target (pure): for each pass and stage the variant the draw used
// (the drawn notes where the draw compiled one, else the linked ones), every SIMD width compiled,
// and for the fragment stage every width of 8, 16 and 32 not compiled as a dropped row with the
// compiler's reason (or the rule that skipped it).
std::vector<CompileRow> compileRows(const CompiledConfig& config, const std::string& target,
                                    const std::vector<PassNotes>& notes);

// One config that produced no programs: a single row (status failed or skipped) with the reason.
CompileRow configFailureRow(const CompiledConfig& config, const std::string& target, CompileStatus status,
                            const std::string& reason);

}  // namespace texbench
