#include "compile/compile_files.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <map>
#include <tuple>

#include "compile/targets.hpp"
#include "core/errors.hpp"
#include "core/input_file.hpp"
#include "techniques/technique.hpp"
#include "report/json_input.hpp"
#include "report/csv.hpp"
#include "report/csv_reader.hpp"

namespace texbench {
namespace {

std::string count(double v, bool has) { return has ? figureText(v) : ""; }

// A figure >= 0: a whole number, or a decimal fraction ("0.3125"), as count() writes them.
double readFigure(const CsvTable& t, std::size_t row, const std::string& col, bool& has) {
  const std::string& v = t.rows[row][t.column(col)];
  has = !v.empty();
  if (!has) return 0;
  double out = 0;
  const auto [end, ec] = std::from_chars(v.data(), v.data() + v.size(), out, std::chars_format::fixed);
  if (ec != std::errc() || end != v.data() + v.size() || !(out >= 0) || !std::isfinite(out))
    throw UsageError(t.path + ":" + std::to_string(t.lines[row]) + ": " + col + " " + quoteValue(v) +
                     " is not a number >= 0");
  return out;
}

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

// The figures' columns, in compile.csv's order: schema 1's six, then those the other vendors' compilers
// brought (schema 2).
constexpr std::array<Stat, kStatCount> kStatColumns{Stat::instructions, Stat::loops,      Stat::cycles,    Stat::spills,
                                                    Stat::fills,        Stat::sends,      Stat::registers, Stat::code_bytes,
                                                    Stat::occupancy,    Stat::latency,    Stat::throughput};

// What `texbench compile` writes as a vendor: a maker it knows, or a GPU's PCI vendor id.
bool knownVendor(const std::string& v) {
  if (v == "intel" || v == "nvidia" || v == "amd" || v == "qualcomm" || v == "arm" || v == "broadcom" || v == "vivante")
    return true;
  if (v.size() != 6 || v.rfind("0x", 0) != 0) return false;
  for (std::size_t i = 2; i < v.size(); ++i)
    if (!std::isxdigit(static_cast<unsigned char>(v[i]))) return false;
  return true;
}

// A row's identity: one config's one stage of one pass, at one width, on one target; its line.
using RowKeys = std::map<std::tuple<std::string, std::string, int, std::string, std::string>, std::size_t>;

// What only texbench's own rows hold, beyond each field's form (issue 42: a file of every row
// twice, a target no texbench has, an ok row without figures or a row without a name was read
// and judged as if it were whole).
void checkRow(const CompileRow& r, const CsvTable& t, std::size_t i, RowKeys& seen) {
  const std::string at = t.path + ":" + std::to_string(t.lines[i]) + ": ";
  if (r.name.empty()) throw UsageError(at + "a row with no config name");
  if (r.technique.empty()) throw UsageError(at + "config " + quoteValue(r.name) + " has no technique");
  if (!r.form.empty() && !parseForm(r.form))
    throw UsageError(at + "form " + quoteValue(r.form) + " is not one of texbench's forms");
  const CompileTarget* target = nullptr;
  try {
    target = &findTarget(r.target);
  } catch (const UsageError&) {
    throw UsageError(at + "target " + quoteValue(r.target) +
                     " is not one texbench compiles for (`texbench info --all` lists them)");
  }
  if (!target->vendor.empty() && target->vendor != r.vendor)
    throw UsageError(at + "target " + r.target + " is " + std::string(target->vendor) + "'s, not " + quoteValue(r.vendor));
  if (r.status == CompileStatus::ok && !r.has_stats)
    throw UsageError(at + "an ok row with no instructions (a program its compiler did not report is 'unreported')");
  const auto [it, fresh] = seen.try_emplace(std::make_tuple(r.name, r.target, r.pass, r.stage, r.simd), t.lines[i]);
  if (!fresh)
    throw UsageError(at + "the row of " + quoteValue(r.name) + " on " + r.target + " (pass " + std::to_string(r.pass) +
                     ", " + (r.stage.empty() ? "no stage" : r.stage) + ", " + (r.simd.empty() ? "no width" : r.simd) +
                     ") again, first at line " + std::to_string(it->second));
}

// Schema 1's files (Intel alone) have no vendor and none of the later figures: read as Intel's,
// those figures empty.
bool schemaOneColumn(const std::string& c) {
  return c == "vendor" || c == "registers" || c == "code_bytes" || c == "occupancy" || c == "latency" || c == "throughput";
}

}  // namespace

std::optional<int> dispatchWidth(std::string_view simd) {
  if (simd == "vec4") return kVec4;
  int w = 0;
  const auto [end, ec] = std::from_chars(simd.data(), simd.data() + simd.size(), w);
  if (ec != std::errc() || end != simd.data() + simd.size() || w < 1 || w > 128 || (w & (w - 1)) != 0) return std::nullopt;
  return w;
}

std::string figureText(double v) {
  if (v == std::floor(v) && std::abs(v) < 9e15) return std::to_string(static_cast<long long>(v));
  char buf[32];
  const auto [end, ec] = std::to_chars(buf, buf + sizeof buf, v);
  return ec == std::errc() ? std::string(buf, end) : std::to_string(v);
}

nlohmann::ordered_json figureJson(double v) {
  if (v == std::floor(v) && std::abs(v) < 9e15) return static_cast<long long>(v);
  return v;
}

const std::vector<std::string>& compileColumns() {
  static const std::vector<std::string> columns = [] {
    std::vector<std::string> c{"name", "technique", "form", "linear_steps", "binary_steps", "target", "vendor", "pass", "stage", "simd"};
    for (Stat s : kStatColumns) c.emplace_back(statName(s));
    c.insert(c.end(), {"status", "note"});
    return c;
  }();
  return columns;
}

std::vector<std::string> compileFields(const CompileRow& r) {
  const ShaderStats& s = r.stats;
  std::vector<std::string> f{r.name,
                             r.technique,
                             r.form,
                             std::to_string(r.linear_steps),
                             std::to_string(r.binary_steps),
                             r.target,
                             r.vendor,
                             std::to_string(r.pass),
                             r.stage,
                             r.simd};
  for (Stat k : kStatColumns) f.push_back(count(s.get(k), r.has_stats && s.has(k)));
  f.emplace_back(compileStatusName(r.status));
  f.push_back(r.note);
  return f;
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
    j["vendor"] = r.vendor;
    if (r.has_stats)
      for (Stat k : kStatColumns)
        if (r.stats.has(k)) j[std::string(statName(k))] = figureJson(r.stats.get(k));
    if (!r.compiler_stats.empty()) {
      nlohmann::ordered_json own = nlohmann::ordered_json::object();
      // A name a driver gives twice keeps both: the later as "name (2)", never over the first.
      for (const auto& [k, v] : r.compiler_stats) {
        std::string key = k;
        for (int n = 2; own.contains(key); ++n) key = k + " (" + std::to_string(n) + ")";
        own[key] = v;
      }
      j["compiler_stats"] = std::move(own);
    }
    list.push_back(std::move(j));
  }
  return {{"schema_version", kCompileSchemaVersion}, {"kind", "compile"}, {"meta", meta}, {"rows", list}};
}

std::vector<CompileRow> readCompileCsv(const std::string& path) {
  bool schema_one = false;
  const auto header = [&](const CsvTable& t) {
    // Every column present, or the file is named. A schema-1 file has none of the later ones; a
    // file with some of them is a damaged schema-2 file, refused naming the first one it lacks.
    bool any_later = false;
    for (const std::string& c : compileColumns()) any_later = any_later || (schemaOneColumn(c) && t.has(c));
    schema_one = !any_later;
    for (const std::string& c : compileColumns())
      if (!(schema_one && schemaOneColumn(c))) t.column(c);
  };
  std::vector<CompileRow> rows;
  RowKeys seen;
  // Row by row (csv_reader.hpp): 10^6 rows are read in the memory of their CompileRows.
  const auto row = [&](CsvTable& t) {
    constexpr std::size_t i = 0;
    const auto& f = t.rows[i];
    CompileRow r;
    r.name = f[t.column("name")];
    r.technique = f[t.column("technique")];
    r.form = f[t.column("form")];
    r.linear_steps = readInt(t, i, "linear_steps");
    r.binary_steps = readInt(t, i, "binary_steps");
    r.target = f[t.column("target")];
    r.vendor = schema_one ? "intel" : f[t.column("vendor")];
    if (!knownVendor(r.vendor))
      throw UsageError(path + ":" + std::to_string(t.lines[i]) + ": vendor " + quoteValue(r.vendor) +
                       " is not intel, nvidia, amd, qualcomm, arm, broadcom, vivante or a PCI vendor id (0x10de)");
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
    for (Stat k : kStatColumns) {
      const std::string col(statName(k));
      if (schema_one && schemaOneColumn(col)) continue;
      bool has = false;
      const double v = readFigure(t, i, col, has);
      // Counts are whole; only a cycle estimate comes in fractions (Arm's, from Mesa's model).
      if (has && k != Stat::cycles && v != std::floor(v))
        throw UsageError(path + ":" + std::to_string(t.lines[i]) + ": " + col + " " + quoteValue(figureText(v)) +
                         " is not a whole number >= 0");
      if (has) r.stats.set(k, v);
    }
    r.has_stats = r.stats.has(Stat::instructions);
    if (!r.has_stats) r.stats.reported = 0;
    if (r.has_stats) {
      const std::optional<int> w = dispatchWidth(r.simd);
      if (!w)
        throw UsageError(path + ":" + std::to_string(t.lines[i]) + ": simd " + quoteValue(r.simd) +
                         " is not a width (1 to 128, a power of two) or vec4");
      r.stats.simd = *w;
    }
    checkRow(r, t, i, seen);
    rows.push_back(std::move(r));
  };
  forEachCsvRow(readInputFile(path), path, header, row);
  return rows;
}

nlohmann::json readCompileMeta(const std::string& dir) {
  const std::string path = dir + "/meta.json";
  std::error_code ec;
  if (!std::filesystem::exists(std::filesystem::symlink_status(path, ec)))
    throw UsageError(dir + " has compile.csv but no meta.json: not a whole compile run");
  const nlohmann::json meta = readJsonObject(path, "not a whole compile run");
  // What it says it is: a finished compile run, of a schema this texbench reads.
  if (const auto kind = meta.find("kind"); kind == meta.end() || *kind != "compile")
    throw UsageError(path + (kind == meta.end() ? std::string(" says no kind") : " says kind " + jsonValueText(*kind)) +
                     ", not \"compile\": " + dir + " is not a compile run's directory");
  // Whole, as the writer says last (compile_command.cpp: "complete" once every target has
  // finished): a compile stopped by a signal, or one from before the field, is not judged.
  if (const auto status = meta.find("status"); status == meta.end())
    throw UsageError(path + " says no status: " + dir + " is not a finished compile run (or one from before texbench "
                     "recorded it); compile it again, whole");
  else if (*status != "complete")
    throw UsageError(path + " says status " + jsonValueText(*status) + ": " + dir +
                     " is not a finished compile run; compile it again, whole");
  if (const auto v = meta.find("schema_version"); v == meta.end()) {
    throw UsageError(path + " has no \"schema_version\": not a compile run texbench wrote");
  } else {
    if (!v->is_number_integer() || *v < 1)
      throw UsageError(path + ": \"schema_version\" holds " + jsonValueText(*v) + ", not a schema number");
    if (*v > kCompileSchemaVersion)
      throw UsageError(path + " is of compile schema " + v->dump() + "; this texbench reads " +
                       std::to_string(kCompileSchemaVersion) + " and older: use a newer texbench");
  }
  // The fields the gate compares two runs by, of the type `texbench compile` writes.
  const auto it = meta.find("mesa_version");
  if (it != meta.end() && !it->is_string())
    throw UsageError(path + ": \"mesa_version\" holds " + jsonValueText(*it) + ", not a string");
  const auto targets = meta.find("targets");
  if (targets != meta.end() && !targets->is_array())
    throw UsageError(path + ": \"targets\" holds " + jsonValueText(*targets) + ", not a list");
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

void readCompilerStats(const std::string& json_path, std::vector<CompileRow>& rows) {
  // Ordered: the compiler's statistics stay in the order the driver gave them.
  const nlohmann::ordered_json doc = readJsonObject(json_path, "not a whole compile run");
  const auto bad = [&](const std::string& what) { throw UsageError(json_path + ": " + what + ": not a whole compile run"); };
  // What compileJson writes: the kind, a schema this texbench reads, the meta, the rows.
  if (const auto kind = doc.find("kind"); kind == doc.end() || *kind != "compile")
    bad(kind == doc.end() ? "says no kind" : "says kind " + jsonValueText(*kind) + ", not 'compile'");
  if (const auto v = doc.find("schema_version");
      v == doc.end() || !v->is_number_integer() || *v < 1 || *v > kCompileSchemaVersion)
    throw UsageError(json_path + (v == doc.end() ? std::string(" has no schema_version: not a whole compile run")
                                                 : " is of schema " + (v->is_number_integer() ? v->dump() : jsonValueText(*v)) +
                                                       "; this texbench reads 1 to " + std::to_string(kCompileSchemaVersion) +
                                                       " (a newer one: use a newer texbench)"));
  if (const auto meta = doc.find("meta"); meta == doc.end() || !meta->is_object()) bad("has no meta object");
  const auto list = doc.find("rows");
  if (list == doc.end() || !list->is_array() || list->size() != rows.size())
    throw UsageError(json_path + " does not hold the rows of compile.csv beside it (" +
                     (list != doc.end() && list->is_array() ? std::to_string(list->size()) : std::string("no list")) +
                     " against " + std::to_string(rows.size()) + ")");
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const nlohmann::ordered_json& j = (*list)[i];
    const std::string row = "row " + std::to_string(i + 1);
    const auto text = [&](const char* key) {
      const auto it = j.find(key);
      return it != j.end() && it->is_string() ? it->get<std::string>() : std::string("\x01");
    };
    if (!j.is_object() || text("name") != rows[i].name || text("target") != rows[i].target ||
        text("stage") != rows[i].stage || text("simd") != rows[i].simd ||
        text("status") != compileStatusName(rows[i].status))
      throw UsageError(json_path + ": " + row + " is not compile.csv's row " + std::to_string(i + 1));
    const auto own = j.find("compiler_stats");
    if (own == j.end()) continue;
    if (!own->is_object()) bad(row + "'s compiler_stats is not an object");
    // A driver's own figure is text or a count: a negative or non-finite number is no figure
    // a compiler printed (compiler_notes.cpp reads them as written).
    for (const auto& [k, v] : own->items()) {
      if (k.empty()) bad(row + "'s compiler_stats has an empty name");
      if (v.is_number() && !(std::isfinite(v.get<double>()) && v.get<double>() >= 0))
        bad(row + "'s compiler_stats " + quoteValue(k) + " holds " + jsonValueText(v) + ", not a figure (0 or more)");
      if (!v.is_number() && !v.is_string())
        bad(row + "'s compiler_stats " + quoteValue(k) + " holds " + jsonValueText(v) + ", not a number or text");
      rows[i].compiler_stats.emplace_back(k, v.is_string() ? v.get<std::string>() : v.dump());
    }
  }
}

CompileRun readCompileRun(const std::string& dir) {
  CompileRun run;
  run.dir = dir;
  run.meta = readCompileMeta(dir);
  const std::string meta_path = dir + "/meta.json";
  // The targets it compiled: each once, each one this texbench knows (a bare name or an entry
  // without one is no target's record).
  const auto targets = run.meta.find("targets");
  if (targets == run.meta.end() || targets->empty())
    throw UsageError(meta_path + " names no targets: not a whole compile run");
  std::vector<std::string> named;
  for (const auto& t : *targets) {
    if (!t.is_object() || !t.contains("target") || !t["target"].is_string())
      throw UsageError(meta_path + ": a \"targets\" entry " + jsonValueText(t) + " is not a target's record");
    const std::string name = t["target"].get<std::string>();
    try {
      findTarget(name);
    } catch (const UsageError&) {
      throw UsageError(meta_path + ": target " + quoteValue(name) + " is not one texbench compiles for");
    }
    if (std::find(named.begin(), named.end(), name) != named.end())
      throw UsageError(meta_path + " names target " + name + " twice");
    named.push_back(name);
  }
  const auto configs = run.meta.find("configs");
  if (configs != run.meta.end() && !(configs->is_number_unsigned() || (configs->is_number_integer() && *configs >= 0)))
    throw UsageError(meta_path + ": \"configs\" holds " + jsonValueText(*configs) + ", not a count");
  run.rows = readCompileCsv(dir + "/" + kCompileCsv);
  // Rows of nothing judge nothing: a gate, a claim or a target list over them would pass.
  if (run.rows.empty())
    throw UsageError(dir + "/" + kCompileCsv + " holds no rows: not a whole compile run");
  // compile.json is the same rows with each compiler's own figures: one run's, or refused.
  const std::string json_path = dir + "/" + kCompileJson;
  std::error_code ec;
  if (!std::filesystem::exists(std::filesystem::symlink_status(json_path, ec)))
    throw UsageError(dir + " has compile.csv but no " + std::string(kCompileJson) + ": not a whole compile run");
  readCompilerStats(json_path, run.rows);
  for (const CompileRow& r : run.rows)
    if (std::find(named.begin(), named.end(), r.target) == named.end())
      throw UsageError(dir + "/" + kCompileCsv + " has rows of target " + r.target + ", which " + meta_path +
                       " does not name: not one run's files");
  return run;
}

bool isCompileRun(const std::string& dir) {
  // Anything by that name: a FIFO or a directory called compile.csv is then named by the reader,
  // not taken for the absence of one.
  std::error_code ec;
  return std::filesystem::exists(std::filesystem::symlink_status(std::filesystem::path(dir) / kCompileCsv, ec));
}

}  // namespace texbench
