#include "compile/compiler_notes.hpp"

#include <array>
#include <charconv>
#include <utility>

#include "core/errors.hpp"

namespace texbench {
namespace {

constexpr std::array<std::pair<ShaderStage, std::string_view>, 5> kStageNames{{
    {ShaderStage::vertex, "vertex"},
    {ShaderStage::tess_control, "tess_control"},
    {ShaderStage::tess_evaluation, "tess_evaluation"},
    {ShaderStage::geometry, "geometry"},
    {ShaderStage::fragment, "fragment"},
}};
// Mesa's _mesa_shader_stage_to_abbrev.
constexpr std::array<std::pair<ShaderStage, std::string_view>, 5> kStageAbbrevs{{
    {ShaderStage::vertex, "VS"},
    {ShaderStage::tess_control, "TCS"},
    {ShaderStage::tess_evaluation, "TES"},
    {ShaderStage::geometry, "GS"},
    {ShaderStage::fragment, "FS"},
}};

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
                   "; use vertex, tess_control, tess_evaluation, geometry or fragment");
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
