#include "compile/compile_gate.hpp"

#include <cstdio>
#include <map>
#include <set>
#include <tuple>

#include "compile/compile_files.hpp"
#include "compile/vendor_cost.hpp"

namespace texbench {
namespace {

using ProgramKey = std::tuple<std::string, std::string, int, std::string, std::string>;  // name target pass stage simd
using ConfigKey = std::pair<std::string, std::string>;                                  // name target

ProgramKey keyOf(const CompileRow& r) { return {r.name, r.target, r.pass, r.stage, r.simd}; }

std::string where(const ProgramDelta& d) {
  return d.stage + (d.simd.empty() ? "" : " SIMD" + d.simd) + (d.pass > 0 ? " (pass " + std::to_string(d.pass) + ")" : "");
}

std::string change(const char* what, double a, double b) {
  const std::string text = std::string(what) + " " + figureText(a) + " -> " + figureText(b);
  if (a <= 0) return text;
  char buf[32];
  std::snprintf(buf, sizeof buf, " (%+.2f%%)", 100.0 * (b - a) / a);
  return text + buf;
}

bool failedConfig(const CompileRow& r) { return r.status == CompileStatus::failed || r.status == CompileStatus::skipped; }

// Judges one program: what hurts (the gate's rule) and what helps, as reasons.
void judge(const ProgramDelta& d, const CompileGateOptions& o, std::vector<std::string>& hurt, std::vector<std::string>& helped) {
  const CompileRow& b = d.base;
  const CompileRow& c = d.current;
  if (failedConfig(c) && !failedConfig(b)) {
    hurt.push_back("no longer builds: " + c.note);
    return;
  }
  if (failedConfig(b) && !failedConfig(c)) {
    helped.push_back("builds now");
    return;
  }
  if (b.status == CompileStatus::ok && c.status == CompileStatus::dropped) {
    hurt.push_back(where(d) + " dropped (" + c.note + ")");
    return;
  }
  if (b.status == CompileStatus::dropped && c.status == CompileStatus::ok) {
    helped.push_back(where(d) + " compiled now");
    return;
  }
  // The compiler no longer says what it made of a program it reported before: judged as lost, not
  // passed in silence.
  if (b.status == CompileStatus::ok && c.status == CompileStatus::unreported) {
    hurt.push_back(where(d) + " no longer reported (" + c.note + ")");
    return;
  }
  if (!b.has_stats || !c.has_stats) return;
  // Each vendor's own figure (vendor_cost.hpp): Intel's cycles, AMD's throughput, NVIDIA's instructions.
  const CostFigure figure = costFigure(b.vendor.empty() ? "intel" : b.vendor);
  const std::string unit(figure.unit);
  if (b.stats.has(figure.stat) && c.stats.has(figure.stat)) {
    const double bv = b.stats.get(figure.stat), cv = c.stats.get(figure.stat);
    const double bc = bv, cc = cv;
    if (cc > bc * (1 + o.threshold)) hurt.push_back(where(d) + " " + change(unit.c_str(), bv, cv));
    else if (cc < bc * (1 - o.threshold)) helped.push_back(where(d) + " " + change(unit.c_str(), bv, cv));
  }
  if (c.stats.spills > b.stats.spills) hurt.push_back(where(d) + " " + change("spills", b.stats.spills, c.stats.spills));
  else if (c.stats.spills < b.stats.spills) helped.push_back(where(d) + " " + change("spills", b.stats.spills, c.stats.spills));
  // Fewer waves a SIMD hides less latency: a loss of occupancy hurts (AMD reports it).
  if (b.stats.has(Stat::occupancy) && c.stats.has(Stat::occupancy)) {
    if (c.stats.occupancy < b.stats.occupancy)
      hurt.push_back(where(d) + " " + change("waves per SIMD", b.stats.occupancy, c.stats.occupancy));
    else if (c.stats.occupancy > b.stats.occupancy)
      helped.push_back(where(d) + " " + change("waves per SIMD", b.stats.occupancy, c.stats.occupancy));
  }
}

// Totals over the programs both runs compiled and whose compiler gave the figure: a statistic no
// program reports (cycles on AMD alone) is left out rather than shown as zeros.
std::vector<StatTotals> totalsOf(const std::vector<ProgramDelta>& programs) {
  std::vector<StatTotals> out;
  // shader-db's order for Intel's six, then the figures the other compilers bring.
  for (Stat stat : {Stat::instructions, Stat::cycles, Stat::loops, Stat::spills, Stat::fills, Stat::sends, Stat::registers,
                    Stat::code_bytes, Stat::occupancy, Stat::latency, Stat::throughput}) {
    StatTotals t{std::string(statName(stat))};
    bool any = false;
    for (const ProgramDelta& d : programs) {
      if (!d.in_base || !d.in_current || !d.base.has_stats || !d.current.has_stats) continue;
      if (!d.base.stats.has(stat) || !d.current.stats.has(stat)) continue;
      any = true;
      const double a = d.base.stats.get(stat), b = d.current.stats.get(stat);
      t.shared_base += a;
      t.shared_current += b;
      if (a == b) continue;
      t.affected_base += a;
      t.affected_current += b;
      // More is better for occupancy alone.
      const bool better = stat == Stat::occupancy ? b > a : b < a;
      (better ? t.helped : t.hurt) += 1;
    }
    if (any) out.push_back(t);
  }
  return out;
}

}  // namespace

CompileComparison compareCompileRuns(const std::vector<CompileRow>& base, const std::vector<CompileRow>& current,
                                     const CompileGateOptions& o) {
  CompileComparison out;
  std::map<ProgramKey, std::size_t> index;
  std::vector<ConfigKey> config_order;
  std::set<ConfigKey> in_base, in_current;
  const auto add = [&](const CompileRow& r, bool is_base) {
    const ProgramKey k = keyOf(r);
    auto [it, fresh] = index.try_emplace(k, out.programs.size());
    if (fresh) out.programs.push_back({r.name, r.target, r.stage, r.simd, r.pass, {}, {}, false, false});
    ProgramDelta& d = out.programs[it->second];
    (is_base ? d.base : d.current) = r;
    (is_base ? d.in_base : d.in_current) = true;
    const ConfigKey ck{r.name, r.target};
    if (!in_base.count(ck) && !in_current.count(ck)) config_order.push_back(ck);
    (is_base ? in_base : in_current).insert(ck);
  };
  for (const CompileRow& r : base) add(r, true);
  for (const CompileRow& r : current) add(r, false);

  std::map<ConfigKey, CompileVerdict> verdicts;
  for (const ConfigKey& ck : config_order) {
    CompileVerdict v{ck.first, ck.second, "unchanged", {}, 1};
    if (!in_current.count(ck)) v.verdict = "gone";
    if (!in_base.count(ck)) v.verdict = "new";
    verdicts[ck] = v;
  }
  std::map<ConfigKey, std::vector<std::string>> hurt, helped;
  std::set<ProgramKey> primary;  // the base's primary programs, found in one pass
  const std::vector<bool> is_primary = primaryPrograms(base);
  for (std::size_t i = 0; i < base.size(); ++i)
    if (is_primary[i]) primary.insert(keyOf(base[i]));
  for (const ProgramDelta& d : out.programs) {
    const ConfigKey ck{d.name, d.target};
    // A program the baseline compiled and the current run, which still has the config, no longer
    // has: a width a Vulkan driver stopped making (it writes no dropped row), or a stage gone.
    if (d.in_base && !d.in_current && d.base.status == CompileStatus::ok && in_current.count(ck)) {
      hurt[ck].push_back(where(d) + " no longer compiled");
      continue;
    }
    if (!d.in_base && d.in_current && d.current.status == CompileStatus::ok && in_base.count(ck)) {
      helped[ck].push_back(where(d) + " compiled now");
      continue;
    }
    if (!d.in_base || !d.in_current) continue;
    judge(d, o, hurt[ck], helped[ck]);
    const Stat cost = costFigure(d.base.vendor.empty() ? "intel" : d.base.vendor).stat;
    if (d.stage == "fragment" && d.pass == 0 && primary.count(keyOf(d.base)) && d.current.has_stats &&
        d.base.stats.get(cost) > 0 && d.current.stats.has(cost))
      verdicts[ck].cycles_ratio = static_cast<double>(d.current.stats.get(cost)) / static_cast<double>(d.base.stats.get(cost));
  }
  for (const ConfigKey& ck : config_order) {
    CompileVerdict& v = verdicts[ck];
    if (v.verdict == "unchanged" && !hurt[ck].empty()) {
      v.verdict = "hurt";
      v.reasons = hurt[ck];
    } else if (v.verdict == "unchanged" && !helped[ck].empty()) {
      v.verdict = "helped";
      v.reasons = helped[ck];
    }
    // A config the baseline compiled and the current run lacks stopped compiling, as far as the gate
    // can tell: it fails, as a timing compare fails a config that stopped working.
    if (v.verdict == "gone") v.reasons = {"in the baseline, missing from the current run"};
    if (v.verdict == "hurt" || v.verdict == "gone") ++out.hurt;
    else if (v.verdict == "helped") ++out.helped;
    else if (v.verdict == "unchanged") ++out.unchanged;
    if (v.verdict == "new" || v.verdict == "gone")
      out.notes.push_back(v.name + " on " + v.target + (v.verdict == "new" ? ": only in the current run" : ": only in the baseline"));
    out.configs.push_back(v);
  }
  out.totals = totalsOf(out.programs);
  return out;
}

}  // namespace texbench
