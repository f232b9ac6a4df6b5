#pragma once
// A compile run directory: compile.csv (one row per config, target, pass, stage and SIMD width),
// compile.json (the same rows with the run's meta, for programs), meta.json (what compiled them:
// Mesa, each target's device and PCI id, the command). compile.csv holds no time, so the same
// tree and arguments give the same bytes.
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "compile/compile_result.hpp"

namespace texbench {

inline constexpr const char* kCompileCsv = "compile.csv";
inline constexpr const char* kCompileJson = "compile.json";
// 2: the vendor column and the figures of NVIDIA's and AMD's compilers (registers, code_bytes,
// occupancy, latency, throughput); schema 1's files are still read (as Intel's).
inline constexpr int kCompileSchemaVersion = 2;

const std::vector<std::string>& compileColumns();
// A compiler's figure as texbench writes it: a whole number as one ("197"), a fraction (Arm's
// cycles) in the fewest digits that read back as the same double ("0.3125"); in JSON a whole
// number is an integer.
std::string figureText(double v);
nlohmann::ordered_json figureJson(double v);
std::vector<std::string> compileFields(const CompileRow& row);

// A simd column's dispatch width: a power of two up to 128 (Intel's SIMD8..32, AMD's waves, a
// GPU's own), or kVec4 for "vec4"; nullopt for anything else. compile.csv and estimate.csv alike.
std::optional<int> dispatchWidth(std::string_view simd);

// compile.csv's text: the header, then the rows in the order given.
std::string compileCsv(const std::vector<CompileRow>& rows);
// compile.json: {schema_version, kind: "compile", meta, rows: [...]} with numbers as numbers.
nlohmann::ordered_json compileJson(const std::vector<CompileRow>& rows, const nlohmann::ordered_json& meta);

// Throws UsageError naming the file and line for a file that is not texbench's compile.csv.
std::vector<CompileRow> readCompileCsv(const std::string& path);

// compile.json read and checked (kind, schema, meta, each row compile.csv's own, each compiler
// figure text or a count), each row's compiler_stats filled in the rows' order (a target's
// child's, as compile_launch merges them, and a whole run's). Throws UsageError, one line.
void readCompilerStats(const std::string& json_path, std::vector<CompileRow>& rows);

// DIR/meta.json of a compile run. Throws UsageError naming it when it is absent, not a regular
// file (core/input_file.hpp), not a JSON object, of another kind than "compile", of a status
// other than "complete", or of a newer schema.
nlohmann::json readCompileMeta(const std::string& dir);
// The targets meta.json names, space-separated in its order ("" when it names none).
std::string compileTargetList(const nlohmann::json& meta);

// A compile run as every reader of one takes it (compare, claims, frontier, --targets-from,
// `texbench check` and through it scripts/plot): meta.json checked (readCompileMeta), compile.csv's
// rows (readCompileCsv, at least one) and compile.json (readCompilerStats: the same rows, each
// compiler's own figures). Throws UsageError, one line.
struct CompileRun {
  std::string dir;
  nlohmann::json meta;
  std::vector<CompileRow> rows;
};
CompileRun readCompileRun(const std::string& dir);

// Whether a directory holds a compile run (anything named compile.csv), as `compare` and `plot` ask.
bool isCompileRun(const std::string& dir);

}  // namespace texbench
