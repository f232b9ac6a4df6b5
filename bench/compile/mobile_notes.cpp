#include "compile/mobile_notes.hpp"

#include <array>
#include <charconv>
#include <cmath>
#include <string>
#include <utility>
#include <vector>

namespace texbench {
namespace {

struct StageWord {
  std::string_view word;
  ShaderStage stage;
};

// ir3_shader_stage and etna_shader_stage ("VERT", "BVERT" for the binning pass); panfrost and
// v3d print gl_shader_stage_name, with their own names for the split vertex programs.
constexpr std::array<StageWord, 14> kStages{{
    {"VERT", ShaderStage::vertex},
    {"BVERT", ShaderStage::binning},
    {"TCS", ShaderStage::tess_control},
    {"TES", ShaderStage::tess_evaluation},
    {"GEOM", ShaderStage::geometry},
    {"FRAG", ShaderStage::fragment},
    {"MESA_SHADER_VERTEX", ShaderStage::vertex},
    {"MESA_SHADER_VERTEX_BIN", ShaderStage::binning},
    {"MESA_SHADER_POSITION", ShaderStage::binning},
    {"MESA_SHADER_VARYING", ShaderStage::vertex},
    {"MESA_SHADER_TESS_CTRL", ShaderStage::tess_control},
    {"MESA_SHADER_TESS_EVAL", ShaderStage::tess_evaluation},
    {"MESA_SHADER_GEOMETRY", ShaderStage::geometry},
    {"MESA_SHADER_FRAGMENT", ShaderStage::fragment},
}};

std::string_view lineOf(std::string_view s) {
  while (!s.empty() && (s.back() == '\n' || s.back() == '\r' || s.back() == ' ')) s.remove_suffix(1);
  while (!s.empty() && s.front() == ' ') s.remove_prefix(1);
  return s;
}

// A value as these drivers print it: a count ("156") or Bifrost's "%f" ("2.375000"); >= 0 and
// finite, the whole text consumed.
std::optional<double> valueOf(std::string_view text) {
  double v = 0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v, std::chars_format::fixed);
  if (ec != std::errc() || end != text.data() + text.size() || !(v >= 0) || !std::isfinite(v)) return std::nullopt;
  return v;
}

// The column a driver's name goes to (instructions, loops, spills and fills are every driver's).
std::optional<Stat> statOf(std::string_view name, TilerDriver d) {
  if (name == "inst" || name == "instructions") return Stat::instructions;
  if (name == "loops") return Stat::loops;
  switch (d) {
    case TilerDriver::freedreno:
      if (name == "full") return Stat::registers;
      if (name == "waves") return Stat::occupancy;
      if (name == "dwords") return Stat::code_bytes;  // x 4 below
      break;
    case TilerDriver::panfrost:
      if (name == "cycles") return Stat::cycles;
      if (name == "bundles") return Stat::cycles;  // Midgard: VLIW bundles, one issued a cycle
      if (name == "registers") return Stat::registers;  // Midgard's work registers
      if (name == "threads") return Stat::occupancy;
      if (name == "quadwords") return Stat::code_bytes;  // x 16 below
      break;
    case TilerDriver::v3d:
      if (name == "inst-and-stalls") return Stat::cycles;
      if (name == "max-temps") return Stat::registers;
      if (name == "threads") return Stat::occupancy;
      break;
    case TilerDriver::etnaviv:
      if (name == "temps") return Stat::registers;
      break;
  }
  return std::nullopt;
}

double unitOf(Stat s, TilerDriver d) {
  if (s != Stat::code_bytes) return 1;
  return d == TilerDriver::freedreno ? 4 : d == TilerDriver::panfrost ? 16 : 1;
}

}  // namespace

std::optional<ProgramNote> parseTilerNote(std::string_view message, TilerDriver driver) {
  std::string_view rest = lineOf(message);
  const std::size_t colon = rest.find(" shader: ");
  if (colon == std::string_view::npos) return std::nullopt;
  const std::string_view word = rest.substr(0, colon);
  rest.remove_prefix(colon + 9);
  ProgramNote note;
  bool staged = false;
  for (const StageWord& s : kStages) {
    if (s.word == word) {
      note.stats.stage = s.stage;
      staged = true;
    }
  }
  if (!staged) return std::nullopt;  // a blend shader (MESA_SHADER_BLEND, PAN_SHADER_BLEND), a compute one
  ShaderStats& st = note.stats;
  while (!rest.empty()) {
    const std::size_t comma = std::min(rest.find(", "), rest.size());
    const std::string_view pair = rest.substr(0, comma);
    rest.remove_prefix(std::min(comma + 2, rest.size()));
    const std::size_t space = pair.find(' ');
    if (space == std::string_view::npos || space == 0 || space + 1 == pair.size()) return std::nullopt;
    const std::string_view value = pair.substr(0, space), name = pair.substr(space + 1);
    if (name.find(' ') != std::string_view::npos) return std::nullopt;  // "recompiling at draw time: ..."
    note.pairs.emplace_back(std::string(name), std::string(value));
    if (name == "spills:fills") {
      const std::size_t sep = value.find(':');
      if (sep == std::string_view::npos) return std::nullopt;
      const auto spills = valueOf(value.substr(0, sep)), fills = valueOf(value.substr(sep + 1));
      if (!spills || !fills) return std::nullopt;
      st.set(Stat::spills, *spills);
      st.set(Stat::fills, *fills);
      continue;
    }
    const std::optional<double> v = valueOf(value);
    if (!v) return std::nullopt;
    const std::optional<Stat> k = statOf(name, driver);
    if (!k || st.has(*k)) continue;  // the first of a name wins
    st.set(*k, *v * unitOf(*k, driver));
  }
  if (!st.has(Stat::instructions)) return std::nullopt;
  return note;
}

}  // namespace texbench
