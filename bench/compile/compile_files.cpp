#include "compile/compile_files.hpp"

#include <charconv>
#include <filesystem>

#include "core/errors.hpp"
#include "report/json_input.hpp"
#include "report/csv.hpp"
#include "report/csv_reader.hpp"

namespace texbench {
namespace {

std::string count(std::int64_t v, bool has) { return has ? std::to_string(v) : ""; }

std::int64_t readCount(const CsvTable& t, std::size_t row, const std::string& col, bool& has) {
  const std::string& v = t.rows[row][t.column(col)];
  has = !v.empty();
  if (!has) return 0;
  std::int64_t out = 0;
  const auto [end, ec] = std::from_chars(v.data(), v.data() + v.size(), out);
  if (ec != std::errc() || end != v.data() + v.size() || out < 0)
    throw UsageError(t.path + ":" + std::to_string(t.lines[row]) + ": " + col + " " + quoteValue(v) +
                     " is not a whole number >= 0");
  return out;
}

int readInt(const CsvTable& t, std::size_t row, const std::string& col) {
  bool has = false;
  const std::int64_t v = readCount(t, row, col, has);
  if (v > 1000000)
    throw UsageError(t.path + ":" + std::to_string(t.lines[row]) + ": " + col + " " + std::to_string(v) + " is out of range");
  return static_cast<int>(v);
}

}  // namespace

const std::vector<std::string>& compileColumns() {
  static const std::vector<std::string> columns{
      "name",   "technique",    "form",   "linear_steps", "binary_steps", "target", "pass",  "stage",  "simd",
      "instructions", "loops", "cycles", "spills",       "fills",        "sends",  "status", "note"};
  return columns;
}

std::vector<std::string> compileFields(const CompileRow& r) {
  const ShaderStats& s = r.stats;
  const bool h = r.has_stats;
  return {r.name,
          r.technique,
          r.form,
          std::to_string(r.linear_steps),
          std::to_string(r.binary_steps),
          r.target,
          std::to_string(r.pass),
          r.stage,
          r.simd,
          count(s.instructions, h),
          count(s.loops, h),
          count(s.cycles, h),
          count(s.spills, h),
          count(s.fills, h),
          count(s.sends, h),
          std::string(compileStatusName(r.status)),
          r.note};
}

std::string compileCsv(const std::vector<CompileRow>& rows) {
  std::string text = csvRow(compileColumns());
  for (const CompileRow& r : rows) text += csvRow(compileFields(r));
  return text;
}

nlohmann::ordered_json compileJson(const std::vector<CompileRow>& rows, const nlohmann::ordered_json& meta) {
  nlohmann::ordered_json list = nlohmann::ordered_json::array();
  for (const CompileRow& r : rows) {
    nlohmann::ordered_json j = {{"name", r.name},         {"technique", r.technique},       {"form", r.form},
                                {"linear_steps", r.linear_steps}, {"binary_steps", r.binary_steps}, {"target", r.target},
                                {"pass", r.pass},         {"stage", r.stage},               {"simd", r.simd},
                                {"status", compileStatusName(r.status)}, {"note", r.note}};
    if (r.has_stats) {
      j["instructions"] = r.stats.instructions;
      j["loops"] = r.stats.loops;
      j["cycles"] = r.stats.cycles;
      j["spills"] = r.stats.spills;
      j["fills"] = r.stats.fills;
      j["sends"] = r.stats.sends;
    }
    list.push_back(std::move(j));
  }
  return {{"schema_version", kCompileSchemaVersion}, {"kind", "compile"}, {"meta", meta}, {"rows", list}};
}

std::vector<CompileRow> readCompileCsv(const std::string& path) {
  const CsvTable t = readCsv(path);
  for (const std::string& c : compileColumns()) t.column(c);  // every column present, or the file is named
  std::vector<CompileRow> rows;
  rows.reserve(t.rows.size());
  for (std::size_t i = 0; i < t.rows.size(); ++i) {
    const auto& f = t.rows[i];
    CompileRow r;
    r.name = f[t.column("name")];
    r.technique = f[t.column("technique")];
    r.form = f[t.column("form")];
    r.linear_steps = readInt(t, i, "linear_steps");
    r.binary_steps = readInt(t, i, "binary_steps");
    r.target = f[t.column("target")];
    r.pass = readInt(t, i, "pass");
    r.stage = f[t.column("stage")];
    r.simd = f[t.column("simd")];
    try {
      r.status = parseCompileStatus(f[t.column("status")]);
      if (!r.stage.empty()) r.stats.stage = parseStageName(r.stage);
    } catch (const UsageError& e) {
      throw UsageError(path + ":" + std::to_string(t.lines[i]) + ": " + e.what());
    }
    r.note = f[t.column("note")];
    bool has = false;
    r.stats.instructions = readCount(t, i, "instructions", has);
    r.has_stats = has;
    bool other = false;
    r.stats.loops = readCount(t, i, "loops", other);
    r.stats.cycles = readCount(t, i, "cycles", other);
    r.stats.spills = readCount(t, i, "spills", other);
    r.stats.fills = readCount(t, i, "fills", other);
    r.stats.sends = readCount(t, i, "sends", other);
    if (r.has_stats && r.simd != "vec4") {
      int w = 0;
      const auto [end, ec] = std::from_chars(r.simd.data(), r.simd.data() + r.simd.size(), w);
      if (ec != std::errc() || end != r.simd.data() + r.simd.size() || (w != 8 && w != 16 && w != 32))
        throw UsageError(path + ":" + std::to_string(t.lines[i]) + ": simd " + quoteValue(r.simd) +
                         " is not 8, 16, 32 or vec4");
      r.stats.simd = w;
    } else if (r.has_stats) {
      r.stats.simd = kVec4;
    }
    rows.push_back(std::move(r));
  }
  return rows;
}

nlohmann::json readCompileMeta(const std::string& dir) {
  const std::string path = dir + "/meta.json";
  std::error_code ec;
  if (!std::filesystem::exists(std::filesystem::symlink_status(path, ec)))
    throw UsageError(dir + " has compile.csv but no meta.json: not a whole compile run");
  const nlohmann::json meta = readJsonObject(path, "not a whole compile run");
  // The fields the gate compares two runs by, of the type `texbench compile` writes.
  const auto it = meta.find("mesa_version");
  if (it != meta.end() && !it->is_string())
    throw UsageError(path + ": \"mesa_version\" holds " + quoteValue(it->dump()) + ", not a string");
  const auto targets = meta.find("targets");
  if (targets != meta.end() && !targets->is_array())
    throw UsageError(path + ": \"targets\" holds " + quoteValue(targets->dump()) + ", not a list");
  return meta;
}

std::string compileTargetList(const nlohmann::json& meta) {
  std::string s;
  const auto it = meta.find("targets");
  if (it == meta.end() || !it->is_array()) return s;
  for (const auto& t : *it)
    if (t.is_object() && t.contains("target") && t["target"].is_string())
      s.append(s.empty() ? "" : " ").append(t["target"].get<std::string>());
  return s;
}

bool isCompileRun(const std::string& dir) {
  std::error_code ec;
  return std::filesystem::is_regular_file(std::filesystem::path(dir) / kCompileCsv, ec);
}

}  // namespace texbench
