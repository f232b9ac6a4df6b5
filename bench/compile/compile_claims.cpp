#include "compile/compile_claims.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <set>
#include <sstream>
#include <tuple>

#include "compile/compile_files.hpp"
#include "compile/vendor_cost.hpp"

namespace texbench {
namespace {

// One fragment SIMD8 program per target, technique, budget and form.
using Budget = std::pair<int, int>;
using Key = std::tuple<std::string, std::string, Budget>;  // target technique budget

// What a technique's const form became over the budgets compiled.
struct ConstFacts {
  int budgets = 0, unrolled = 0, identical = 0;
  Budget unrolled_to{0, 0};
  bool looped = false;
  Budget loop_from{0, 0};
  double worst_cycles = 0;  // the largest |const / unrolled - 1| of the cycles where unrolled
};

struct Forms {
  std::map<std::string, const CompileRow*> by_form;
};

std::string budgetName(Budget b) { return b.second > 0 ? std::to_string(b.first) + "+" + std::to_string(b.second) : std::to_string(b.first); }

std::string ratio(double v) {
  char buf[16];
  std::snprintf(buf, sizeof buf, "%.2f", v);
  return buf;
}

// "holds" when every case says yes, "does not hold" when none does, "mixed" between.
std::string verdictOf(int yes, int cases) {
  if (cases == 0) return "cannot tell";
  return yes == cases ? "holds" : yes == 0 ? "does not hold" : "mixed";
}

}  // namespace

namespace {

// A const form "is the unrolled program" where the compiler left no loop in it; a compiler that does
// not count loops (ACO) is asked whether the program is the unrolled one's size, within 2%.
bool unrolledLike(const ShaderStats& c, const ShaderStats& unrolled) {
  if (c.has(Stat::loops)) return c.loops == 0;
  return std::abs(double(c.instructions) / double(unrolled.instructions) - 1) <= 0.02;
}

std::string costQuestion(const std::string& vendor) {
  if (vendor == "intel")
    return "a uniform-bound loop costs more cycles than the unrolled form (Mesa's estimate counts each "
           "loop as 10 iterations: compare at 10-step budgets; the unrolled figure is the straight-line one)";
  if (vendor == "amd")
    return "a uniform-bound loop costs more inverse throughput (ACO's estimate, cycles a wave) than the unrolled form";
  if (vendor == "arm")
    return "a uniform-bound loop costs more cycles than the unrolled form (Mesa's Mali estimate: the bound pipe's "
           "cycles a thread, each loop's body counted once)";
  if (vendor == "broadcom")
    return "a uniform-bound loop costs more cycles than the unrolled form (V3D's instructions and stalls, each "
           "loop's body counted once)";
  return "a uniform-bound loop costs more by the compiler's own estimate than the unrolled form";
}

// The words for a compiler that estimates nothing texbench reads.
std::string noEstimate(const std::string& vendor) {
  if (vendor == "qualcomm")
    return "this compiler gives no cost estimate texbench reads (Adreno's ir3: none): its figure is the instruction count";
  if (vendor == "vivante")
    return "this compiler gives no cost estimate texbench reads (etnaviv: none): its figure is the instruction count";
  return "this compiler gives no cost estimate texbench reads (nouveau: none): its figure is the instruction count";
}

}  // namespace

std::vector<CompileClaim> judgeCompileClaims(const std::vector<CompileRow>& rows) {
  std::map<Key, Forms> programs;
  std::vector<std::string> targets;
  std::map<std::string, std::string> vendors;
  const std::vector<bool> primary = primaryPrograms(rows);
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const CompileRow& r = rows[i];
    if (std::find(targets.begin(), targets.end(), r.target) == targets.end()) targets.push_back(r.target);
    vendors.try_emplace(r.target, r.vendor.empty() ? "intel" : r.vendor);
    if (r.stage != "fragment" || r.pass != 0 || r.linear_steps <= 0 || !primary[i]) continue;
    programs[{r.target, r.technique, {r.linear_steps, r.binary_steps}}].by_form.try_emplace(r.form, &r);
  }
  std::vector<CompileClaim> out;
  for (const std::string& target : targets) {
    const std::string& vendor = vendors[target];
    const CostFigure figure = costFigure(vendor);
    const bool estimates = figure.stat != Stat::instructions;  // nouveau estimates nothing
    int inst_yes = 0, inst_n = 0, cost_yes = 0, cost_n = 0, occ_yes = 0, occ_n = 0;
    std::string inst_fig, cost_fig, occ_fig;
    std::map<std::string, ConstFacts> consts;
    std::map<std::string, std::pair<Budget, bool>> spill_from;  // technique -> least spilling budget
    std::map<std::string, Budget> most;                          // technique -> largest budget compiled
    for (const auto& [key, f] : programs) {
      if (std::get<0>(key) != target) continue;
      const std::string& tech = std::get<1>(key);
      const Budget b = std::get<2>(key);
      const std::string label = tech + " " + budgetName(b);
      const auto u = f.by_form.find("uniform"), un = f.by_form.find("unrolled"), c = f.by_form.find("const");
      if (un != f.by_form.end()) {
        const ShaderStats& s = un->second->stats;
        most[tech] = std::max(most[tech], b);
        if (s.spills > 0 && !spill_from[tech].second) spill_from[tech] = {b, true};
      }
      if (u != f.by_form.end() && un != f.by_form.end()) {
        const ShaderStats &a = u->second->stats, &z = un->second->stats;
        ++inst_n;
        inst_yes += a.instructions > z.instructions;
        inst_fig += (inst_fig.empty() ? "" : ", ") + label + " " + ratio(double(a.instructions) / double(z.instructions));
        if (estimates && a.has(figure.stat) && z.has(figure.stat) && z.get(figure.stat) > 0) {
          ++cost_n;
          cost_yes += a.get(figure.stat) > z.get(figure.stat);
          cost_fig += (cost_fig.empty() ? "" : ", ") + label + " " +
                      ratio(double(a.get(figure.stat)) / double(z.get(figure.stat)));
        }
        if (a.has(Stat::occupancy) && z.has(Stat::occupancy)) {
          ++occ_n;
          occ_yes += z.occupancy < a.occupancy;
          occ_fig += (occ_fig.empty() ? "" : ", ") + label + " " + figureText(a.occupancy) + " -> " +
                     figureText(z.occupancy);
        }
      }
      if (c != f.by_form.end() && un != f.by_form.end()) {
        const ShaderStats &a = c->second->stats, &z = un->second->stats;
        ConstFacts& cf = consts[tech];
        if (unrolledLike(a, z)) {
          cf.unrolled_to = std::max(cf.unrolled_to, b);
          ++cf.unrolled;
          cf.identical += a.instructions == z.instructions && a.get(figure.stat) == z.get(figure.stat);
          if (z.get(figure.stat) > 0)
            cf.worst_cycles = std::max(cf.worst_cycles, std::abs(double(a.get(figure.stat)) / double(z.get(figure.stat)) - 1));
        } else if (!cf.looped || b < cf.loop_from) {
          cf.loop_from = b;
          cf.looped = true;
        }
        ++cf.budgets;
      }
    }
    const auto add = [&](std::string question, std::string verdict, std::string figures) {
      out.push_back({target, vendor, std::move(question), std::move(verdict), std::move(figures)});
    };
    add("a uniform-bound loop costs more instructions than the unrolled form", verdictOf(inst_yes, inst_n),
        inst_fig.empty() ? "no uniform and unrolled pair compiled" : "uniform/unrolled: " + inst_fig);
    if (estimates)
      add(costQuestion(vendor), verdictOf(cost_yes, cost_n),
          cost_fig.empty() ? "no uniform and unrolled pair compiled" : "uniform/unrolled: " + cost_fig);
    else
      add(costQuestion(vendor), "cannot tell", noEstimate(vendor));
    int const_yes = 0, const_n = 0;
    std::string const_fig;
    for (const auto& [tech, cf] : consts) {
      const_n += cf.budgets;
      const_yes += cf.unrolled;
      std::string fig = tech;
      if (cf.unrolled > 0) {
        char worst[32];
        std::snprintf(worst, sizeof worst, "%.2f%%", cf.worst_cycles * 100);
        fig += " unrolled up to " + budgetName(cf.unrolled_to) + " (the same program at " + std::to_string(cf.identical) +
               " of " + std::to_string(cf.unrolled) + " budgets, " + std::string(figure.unit) + " within " + worst + ")";
      }
      if (cf.looped) fig += std::string(cf.unrolled > 0 ? "," : "") + " a loop from " + budgetName(cf.loop_from);
      const_fig += (const_fig.empty() ? "" : "; ") + fig;
    }
    add("the compiler unrolls a const-bound loop into the unrolled form's program", verdictOf(const_yes, const_n),
        const_fig.empty() ? "no const and unrolled pair compiled" : const_fig);
    std::string spill_fig;
    int spilled = 0;
    for (const auto& [tech, b] : most) {
      const auto s = spill_from[tech];
      spill_fig += (spill_fig.empty() ? "" : ", ") + tech + (s.second ? " from " + budgetName(s.first) : " none up to " + budgetName(b));
      spilled += s.second;
    }
    add("unrolling spills registers within the budgets compiled",
        most.empty() ? "cannot tell" : spilled > 0 ? "holds" : "does not hold",
        spill_fig.empty() ? "no unrolled program compiled" : spill_fig);
    if (occ_n > 0)
      add("unrolling costs occupancy (fewer waves per SIMD than the uniform-bound loop)", verdictOf(occ_yes, occ_n),
          "waves per SIMD, uniform -> unrolled: " + occ_fig);
  }
  return out;
}

std::string compileClaimsText(const std::vector<CompileClaim>& claims, bool markdown) {
  std::ostringstream out;
  if (markdown) out << "| target | question | verdict | figures |\n|---|---|---|---|\n";
  for (const CompileClaim& c : claims) {
    if (markdown)
      out << "| " << c.target << " (" << c.vendor << ") | " << c.question << " | **" << c.verdict << "** | " << c.figures << " |\n";
    else
      out << c.target << " (" << c.vendor << ")  " << c.question << ": " << c.verdict << "\n    " << c.figures << '\n';
  }
  return out.str();
}

nlohmann::ordered_json compileClaimsJson(const std::vector<CompileClaim>& claims) {
  nlohmann::ordered_json list = nlohmann::ordered_json::array();
  for (const CompileClaim& c : claims)
    list.push_back({{"target", c.target}, {"vendor", c.vendor}, {"question", c.question}, {"verdict", c.verdict}, {"figures", c.figures}});
  return {{"kind", "compile"}, {"claims", list}};
}

}  // namespace texbench
