#pragma once
// What `texbench compile` produces: one row per config, target, pass, stage and SIMD width, as
// compile.csv writes it. Plain data between the stages (collect, write, read, analyse, gate).
#include <string>
#include <utility>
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
  std::string vendor;          // intel nvidia amd qualcomm arm broadcom: whose compiler (targets.hpp)
  int pass = 0;                // 0-based; multi-pass techniques compile one program a pass
  std::string stage;           // "vertex", "tess_control", "tess_evaluation", "fragment", "binning"; "" for a failed config
  std::string simd;            // "8", "16", "32", "vec4"; "" where no program exists
  bool has_stats = false;      // ok rows: the figures below are the compiler's
  ShaderStats stats;           // stage and simd repeated as typed values
  CompileStatus status = CompileStatus::ok;
  std::string note;            // why a width was dropped, why a config failed or was skipped
  // The compiler's own figures as it named them (compile.json's "compiler_stats"): Intel's
  // statistics line, nouveau's pairs, a Vulkan driver's executable statistics.
  std::vector<std::pair<std::string, std::string>> compiler_stats;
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
// `vendor` picks the dialect: "intel" (statistics lines and width notes), "nvidia" (nouveau's
// SHADER_INFO pairs; one program a stage, no widths to drop), "qualcomm", "arm", "broadcom",
// "vivante" (the tilers' lines, mobile_notes.hpp: `wave` is their width, and a binning program
// is a row of stage binning after the pass's own).
std::vector<CompileRow> compileRows(const CompiledConfig& config, const std::string& target,
                                    const std::vector<PassNotes>& notes, const std::string& vendor = "intel",
                                    int wave = 0);

// One config that produced no programs: a single row (status failed or skipped) with the reason.
CompileRow configFailureRow(const CompiledConfig& config, const std::string& target, CompileStatus status,
                            const std::string& reason, const std::string& vendor = "intel");

// The rows every back end shares: this config on this target, then one stage of one pass of it.
CompileRow configRow(const CompiledConfig& config, const std::string& target, const std::string& vendor);
CompileRow stageRow(const CompiledConfig& config, const std::string& target, const std::string& vendor, int pass,
                    ShaderStage stage);

// The program that stands for a (config, target, pass, stage) where a compiler made several:
// the narrowest width compiled (Intel's SIMD8, which every Intel target has; the first of two
// alike), so that claims and the gate compare one program per stage on every vendor: a flag per
// row, in one pass. isPrimaryProgram asks it of one row (a copy is matched by its key and width).
std::vector<bool> primaryPrograms(const std::vector<CompileRow>& rows);
bool isPrimaryProgram(const CompileRow& row, const std::vector<CompileRow>& rows);

}  // namespace texbench
