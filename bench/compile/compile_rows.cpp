#include "compile/compile_result.hpp"

#include <algorithm>
#include <array>
#include <map>
#include <optional>
#include <tuple>

#include "compile/mobile_notes.hpp"
#include "core/errors.hpp"

namespace texbench {
namespace {

constexpr std::array<std::pair<CompileStatus, std::string_view>, 5> kStatusNames{{
    {CompileStatus::ok, "ok"},
    {CompileStatus::dropped, "dropped"},
    {CompileStatus::failed, "failed"},
    {CompileStatus::skipped, "skipped"},
    {CompileStatus::unreported, "unreported"},
}};

// The fragment stage's widths Intel's compiler tries, narrowest first (brw_compile_fs).
constexpr std::array<int, 3> kFragmentWidths{8, 16, 32};

struct Phase {
  std::map<std::pair<ShaderStage, int>, ShaderStats> stats;  // the last report of each wins
  std::map<std::pair<ShaderStage, int>, std::vector<std::pair<std::string, std::string>>> raw;
  std::vector<CompilerNote> widths;                          // failed, dropped, limited
};

// The driver whose lines a maker's GL ES target prints (targets.hpp), if it is a tiler's.
std::optional<TilerDriver> tilerOf(const std::string& vendor) {
  if (vendor == "qualcomm") return TilerDriver::freedreno;
  if (vendor == "arm") return TilerDriver::panfrost;
  if (vendor == "broadcom") return TilerDriver::v3d;
  if (vendor == "vivante") return TilerDriver::etnaviv;
  return std::nullopt;
}

Phase readPhase(const std::vector<std::string>& messages, const std::string& vendor, int wave) {
  Phase p;
  const std::optional<TilerDriver> tiler = tilerOf(vendor);
  for (const std::string& m : messages) {
    if (tiler) {
      if (std::optional<ProgramNote> n = parseTilerNote(m, *tiler)) {
        n->stats.simd = wave;
        p.stats[{n->stats.stage, wave}] = n->stats;
        p.raw[{n->stats.stage, wave}] = n->pairs;
      }
      continue;
    }
    if (vendor == "nvidia") {
      if (const std::optional<NouveauNote> n = parseNouveauNote(m)) {
        p.stats[{n->stats.stage, n->stats.simd}] = n->stats;
        p.raw[{n->stats.stage, n->stats.simd}] = n->pairs;
      }
      continue;
    }
    const std::optional<CompilerNote> n = parseCompilerNote(m);
    if (!n) continue;
    if (n->kind == CompilerNote::Kind::stats) {
      p.stats[{n->stats.stage, n->stats.simd}] = n->stats;
      std::string line = m;
      while (!line.empty() && (line.back() == '\n' || line.back() == '\r')) line.pop_back();
      p.raw[{n->stats.stage, n->stats.simd}] = {{"line", line}};
    }
    else if (n->kind == CompilerNote::Kind::width_failed || n->kind == CompilerNote::Kind::width_dropped ||
             n->kind == CompilerNote::Kind::width_limited)
      p.widths.push_back(*n);
  }
  return p;
}

bool hasStage(const Phase& p, ShaderStage s) {
  return std::any_of(p.stats.begin(), p.stats.end(), [s](const auto& e) { return e.first.first == s; });
}


// Why the fragment program has no `width`: the compiler's own note where it gave one, else the
// rule of brw_compile_fs that skips a width (a narrower program spilled, or SIMD16 failed).
std::string droppedReason(const Phase& p, int width) {
  for (const CompilerNote& n : p.widths)
    if ((n.kind == CompilerNote::Kind::width_failed || n.kind == CompilerNote::Kind::width_dropped) && n.simd == width)
      return (n.kind == CompilerNote::Kind::width_failed ? "failed to compile: " : "") + n.reason;
  for (const CompilerNote& n : p.widths)
    if (n.kind == CompilerNote::Kind::width_limited && n.simd < width)
      return "limited to SIMD" + std::to_string(n.simd) + ": " + n.reason;
  for (int narrower : kFragmentWidths) {
    if (narrower >= width) break;
    const auto it = p.stats.find({ShaderStage::fragment, narrower});
    if (it != p.stats.end() && it->second.spills > 0)
      return "not tried: the SIMD" + std::to_string(narrower) + " program spills";
    if (it == p.stats.end() && narrower > 8) return "not tried: SIMD" + std::to_string(narrower) + " was dropped";
  }
  return "not compiled (the compiler gave no reason)";
}

}  // namespace

// A row of this config on this target, before it says which program or what became of it.
CompileRow configRow(const CompiledConfig& c, const std::string& target, const std::string& vendor) {
  CompileRow r;
  r.name = c.name;
  r.technique = c.technique;
  r.form = c.form;
  r.linear_steps = c.linear_steps;
  r.binary_steps = c.binary_steps;
  r.target = target;
  r.vendor = vendor;
  return r;
}

CompileRow stageRow(const CompiledConfig& c, const std::string& target, const std::string& vendor, int pass,
                    ShaderStage stage) {
  CompileRow r = configRow(c, target, vendor);
  r.pass = pass;
  r.stage = std::string(stageName(stage));
  return r;
}

std::vector<bool> primaryPrograms(const std::vector<CompileRow>& rows) {
  // One pass: the narrowest width a (config, target, pass, stage) compiled, the first of equals;
  // vec4 (Gen7's vertex back end) counts as the widest, so a real width stands for its stage.
  const auto width = [](const CompileRow& r) { return r.stats.simd == kVec4 ? 1 << 20 : r.stats.simd; };
  std::map<std::tuple<std::string, std::string, int, std::string>, std::size_t> best;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const CompileRow& r = rows[i];
    if (r.status != CompileStatus::ok || !r.has_stats) continue;
    auto [it, fresh] = best.try_emplace({r.name, r.target, r.pass, r.stage}, i);
    if (!fresh && width(r) < width(rows[it->second])) it->second = i;
  }
  std::vector<bool> out(rows.size(), false);
  for (const auto& [key, i] : best) out[i] = true;
  return out;
}

bool isPrimaryProgram(const CompileRow& row, const std::vector<CompileRow>& rows) {
  const std::vector<bool> primary = primaryPrograms(rows);
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const CompileRow& r = rows[i];
    if (&r == &row) return primary[i];
    if (primary[i] && r.name == row.name && r.target == row.target && r.pass == row.pass && r.stage == row.stage)
      return r.simd == row.simd && row.status == CompileStatus::ok && row.has_stats;
  }
  return false;
}

std::string_view compileStatusName(CompileStatus s) {
  for (const auto& [v, name] : kStatusNames)
    if (v == s) return name;
  return "unknown";
}

CompileStatus parseCompileStatus(std::string_view word) {
  for (const auto& [v, name] : kStatusNames)
    if (name == word) return v;
  throw UsageError("unknown compile status " + quoteValue(word) + "; one of ok, dropped, failed, skipped, unreported");
}

std::vector<CompileRow> compileRows(const CompiledConfig& c, const std::string& target,
                                    const std::vector<PassNotes>& notes, const std::string& vendor, int wave) {
  std::vector<CompileRow> rows;
  const auto baseRow = [&](const CompiledConfig& cc, const std::string& t, int pass, ShaderStage stage) {
    return stageRow(cc, t, vendor, pass, stage);
  };
  for (std::size_t pass = 0; pass < c.pass_stages.size(); ++pass) {
    const Phase built = pass < notes.size() ? readPhase(notes[pass].built, vendor, wave) : Phase{};
    const Phase drawn = pass < notes.size() ? readPhase(notes[pass].drawn, vendor, wave) : Phase{};
    // A tiler's binning program comes with the vertex stage it was made from: a stage of its own
    // after the pass's own, where the compiler reported one.
    std::vector<ShaderStage> stages = c.pass_stages[pass];
    if (hasStage(drawn, ShaderStage::binning) || hasStage(built, ShaderStage::binning)) stages.push_back(ShaderStage::binning);
    for (ShaderStage stage : stages) {
      const Phase& p = hasStage(drawn, stage) ? drawn : built;
      const auto first = static_cast<std::ptrdiff_t>(rows.size());
      bool any = false;
      for (const auto& [key, st] : p.stats) {
        if (key.first != stage) continue;
        CompileRow r = baseRow(c, target, static_cast<int>(pass), stage);
        r.simd = simdName(key.second);
        r.has_stats = true;
        r.stats = st;
        if (const auto raw = p.raw.find(key); raw != p.raw.end()) r.compiler_stats = raw->second;
        rows.push_back(std::move(r));
        any = true;
      }
      if (!any) {
        CompileRow r = baseRow(c, target, static_cast<int>(pass), stage);
        r.status = CompileStatus::unreported;
        r.note = "the compiler reported no program for this stage";
        rows.push_back(std::move(r));
        continue;
      }
      if (stage != ShaderStage::fragment || vendor != "intel") continue;
      for (int width : kFragmentWidths) {
        if (p.stats.count({stage, width}) > 0) continue;
        CompileRow r = baseRow(c, target, static_cast<int>(pass), stage);
        r.simd = simdName(width);
        r.status = CompileStatus::dropped;
        r.note = droppedReason(p, width);
        rows.push_back(std::move(r));
      }
      // The widths in one order whatever order the compiler reported them in.
      std::stable_sort(rows.begin() + first, rows.end(), [](const CompileRow& a, const CompileRow& b) {
        return std::stoi(a.simd) < std::stoi(b.simd);
      });
    }
  }
  return rows;
}

CompileRow configFailureRow(const CompiledConfig& c, const std::string& target, CompileStatus status,
                            const std::string& reason, const std::string& vendor) {
  CompileRow r = configRow(c, target, vendor);
  r.status = status;
  r.note = reason;
  return r;
}

}  // namespace texbench
