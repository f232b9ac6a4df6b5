#include "compile/compiler_notes.hpp"

#include <array>
#include <charconv>
#include <utility>

#include "core/errors.hpp"

namespace texbench {
namespace {

constexpr std::array<std::pair<ShaderStage, std::string_view>, 6> kStageNames{{
    {ShaderStage::vertex, "vertex"},
    {ShaderStage::tess_control, "tess_control"},
    {ShaderStage::tess_evaluation, "tess_evaluation"},
    {ShaderStage::geometry, "geometry"},
    {ShaderStage::fragment, "fragment"},
    {ShaderStage::binning, "binning"},
}};
// Mesa's _mesa_shader_stage_to_abbrev.
constexpr std::array<std::pair<ShaderStage, std::string_view>, 5> kStageAbbrevs{{
    {ShaderStage::vertex, "VS"},
    {ShaderStage::tess_control, "TCS"},
    {ShaderStage::tess_evaluation, "TES"},
    {ShaderStage::geometry, "GS"},
    {ShaderStage::fragment, "FS"},
}};

constexpr std::array<std::pair<Stat, std::string_view>, kStatCount> kStatNames{{
    {Stat::instructions, "instructions"}, {Stat::loops, "loops"},       {Stat::cycles, "cycles"},
    {Stat::spills, "spills"},             {Stat::fills, "fills"},       {Stat::sends, "sends"},
    {Stat::registers, "registers"},       {Stat::code_bytes, "code_bytes"}, {Stat::occupancy, "occupancy"},
    {Stat::latency, "latency"},           {Stat::throughput, "throughput"},
}};

double ShaderStats::* member(Stat s) {
  switch (s) {
    case Stat::instructions: return &ShaderStats::instructions;
    case Stat::loops: return &ShaderStats::loops;
    case Stat::cycles: return &ShaderStats::cycles;
    case Stat::spills: return &ShaderStats::spills;
    case Stat::fills: return &ShaderStats::fills;
    case Stat::sends: return &ShaderStats::sends;
    case Stat::registers: return &ShaderStats::registers;
    case Stat::code_bytes: return &ShaderStats::code_bytes;
    case Stat::occupancy: return &ShaderStats::occupancy;
    case Stat::latency: return &ShaderStats::latency;
    default: return &ShaderStats::throughput;
  }
}

// A cursor over the message: each step consumes what it matched or fails, so a line that is
// not the expected shape is no note rather than a wrong one.
struct Scanner {
  std::string_view rest;
  bool literal(std::string_view word) {
    if (rest.substr(0, word.size()) != word) return false;
    rest.remove_prefix(word.size());
    return true;
  }
  bool number(std::int64_t& out) {
    const auto [end, ec] = std::from_chars(rest.data(), rest.data() + rest.size(), out);
    if (ec != std::errc() || out < 0) return false;
    rest.remove_prefix(static_cast<std::size_t>(end - rest.data()));
    return true;
  }
  bool number(double& out) {  // a count, into a figure
    std::int64_t n = 0;
    if (!number(n)) return false;
    out = static_cast<double>(n);
    return true;
  }
  bool simd(int& out) {
    if (literal("vec4")) {
      out = kVec4;
      return true;
    }
    std::int64_t w = 0;
    if (!literal("SIMD") || !number(w) || (w != 8 && w != 16 && w != 32)) return false;
    out = static_cast<int>(w);
    return true;
  }
};

std::string_view trimmed(std::string_view s) {
  while (!s.empty() && (s.back() == '\n' || s.back() == ' ' || s.back() == '.' || s.back() == '\r')) s.remove_suffix(1);
  while (!s.empty() && s.front() == ' ') s.remove_prefix(1);
  return s;
}

std::optional<CompilerNote> statsLine(Scanner s) {
  CompilerNote note;
  bool staged = false;
  for (const auto& [stage, abbrev] : kStageAbbrevs) {
    if (s.literal(abbrev) && s.literal(" ")) {
      note.stats.stage = stage;
      staged = true;
      break;
    }
  }
  ShaderStats& st = note.stats;
  if (!staged || !s.simd(st.simd) || !s.literal(" shader: ")) return std::nullopt;
  if (!s.number(st.instructions) || !s.literal(" inst, ") || !s.number(st.loops) || !s.literal(" loops, ") ||
      !s.number(st.cycles) || !s.literal(" cycles, ") || !s.number(st.spills) || !s.literal(":") ||
      !s.number(st.fills) || !s.literal(" spills:fills, ") || !s.number(st.sends) || !s.literal(" sends"))
    return std::nullopt;
  for (Stat k : {Stat::instructions, Stat::loops, Stat::cycles, Stat::spills, Stat::fills, Stat::sends}) st.set(k, st.get(k));
  // "..., compacted 3152 to 2512 bytes.": the program's size once compacted, where the line says.
  const std::size_t at = s.rest.find("compacted ");
  if (at != std::string_view::npos) {
    Scanner c{s.rest.substr(at + 10)};
    std::int64_t before = 0, after = 0;
    if (c.number(before) && c.literal(" to ") && c.number(after) && c.literal(" bytes")) st.set(Stat::code_bytes, static_cast<double>(after));
  }
  return note;
}

std::optional<CompilerNote> widthNote(Scanner s) {
  CompilerNote note;
  if (s.literal("Shader dispatch width limited to ")) {
    if (!s.simd(note.simd) || !s.literal(": ")) return std::nullopt;
    note.kind = CompilerNote::Kind::width_limited;
    note.reason = std::string(trimmed(s.rest));
    return note;
  }
  if (!s.simd(note.simd) || !s.literal(" shader ")) return std::nullopt;
  if (s.literal("failed to compile: ")) {
    note.kind = CompilerNote::Kind::width_failed;
    note.reason = std::string(trimmed(s.rest));
    return note;
  }
  if (s.literal("inefficient")) {
    note.kind = CompilerNote::Kind::width_dropped;
    note.reason = "inefficient: no faster than the narrower program";
    return note;
  }
  return std::nullopt;
}

}  // namespace

std::string_view stageName(ShaderStage stage) {
  for (const auto& [s, name] : kStageNames)
    if (s == stage) return name;
  return "unknown";
}

ShaderStage parseStageName(std::string_view name) {
  for (const auto& [s, n] : kStageNames)
    if (n == name) return s;
  throw UsageError("unknown shader stage " + quoteValue(name) +
                   "; use vertex, tess_control, tess_evaluation, geometry, fragment or binning");
}

std::string_view statName(Stat s) {
  for (const auto& [k, name] : kStatNames)
    if (k == s) return name;
  return "unknown";
}

double ShaderStats::get(Stat s) const { return this->*member(s); }

void ShaderStats::set(Stat s, double value) {
  this->*member(s) = value;
  reported |= 1u << static_cast<int>(s);
}

std::string simdName(int simd) { return simd == kVec4 ? "vec4" : std::to_string(simd); }

std::optional<CompilerNote> parseCompilerNote(std::string_view message) {
  const Scanner s{trimmed(message)};
  if (auto stats = statsLine(s)) return stats;
  if (auto width = widthNote(s)) return width;
  Scanner r = s;
  if (r.literal("Recompiling ")) return CompilerNote{CompilerNote::Kind::recompile, {}, 0, std::string(trimmed(r.rest))};
  if (s.rest.find(" shader triggered register spilling") != std::string_view::npos)
    return CompilerNote{CompilerNote::Kind::spilled, {}, 0, std::string(s.rest.substr(0, s.rest.find('.')))};
  return std::nullopt;
}

}  // namespace texbench

namespace texbench {
namespace {

// Gallium's pipe_shader_type in Mesa 22.3 (the order of gl_shader_stage).
std::optional<ShaderStage> galliumStage(std::int64_t type) {
  switch (type) {
    case 0: return ShaderStage::vertex;
    case 1: return ShaderStage::tess_control;
    case 2: return ShaderStage::tess_evaluation;
    case 3: return ShaderStage::geometry;
    case 4: return ShaderStage::fragment;
    default: return std::nullopt;
  }
}

}  // namespace

std::optional<NouveauNote> parseNouveauNote(std::string_view message) {
  NouveauNote note;
  std::string_view rest = trimmed(message);
  bool has_type = false, has_gpr = false, has_inst = false;
  while (!rest.empty()) {
    const std::size_t colon = rest.find(": ");
    if (colon == std::string_view::npos || colon == 0) return std::nullopt;
    const std::string_view key = rest.substr(0, colon);
    rest.remove_prefix(colon + 2);
    const std::size_t comma = std::min(rest.find(", "), rest.size());
    const std::string_view text = rest.substr(0, comma);
    rest.remove_prefix(std::min(comma + 2, rest.size()));
    if (key.find_first_of(" ,:") != std::string_view::npos) return std::nullopt;
    note.pairs.emplace_back(std::string(key), std::string(text));
    Scanner v{text};
    std::int64_t n = 0;
    if (!v.number(n) || !v.rest.empty()) return std::nullopt;  // every value is a count
    ShaderStats& st = note.stats;
    if (key == "type") {
      const auto stage = galliumStage(n);
      if (!stage) return std::nullopt;
      st.stage = *stage;
      has_type = true;
    } else if (key == "gpr") {
      st.set(Stat::registers, static_cast<double>(n));
      has_gpr = true;
    } else if (key == "inst") {
      st.set(Stat::instructions, static_cast<double>(n));
      has_inst = true;
    } else if (key == "local") {
      st.set(Stat::spills, static_cast<double>(n));
    } else if (key == "bytes") {
      st.set(Stat::code_bytes, static_cast<double>(n));
    } else if (key == "loops") {
      st.set(Stat::loops, static_cast<double>(n));
    }
  }
  if (!has_type || !has_gpr || !has_inst) return std::nullopt;
  note.stats.simd = 32;
  return note;
}

}  // namespace texbench
