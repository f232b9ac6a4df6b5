#include "compile/compile_gate_report.hpp"

#include <cstdio>
#include <sstream>

#include "compile/compile_files.hpp"

namespace texbench {
namespace {

std::string percent(double a, double b) {
  if (a == 0) return b == 0 ? "(0.00%)" : "(new)";
  char buf[32];
  std::snprintf(buf, sizeof buf, "(%+.2f%%)", 100.0 * (b - a) / a);
  return buf;
}

// shader-db's report.py wording, one block a statistic.
void totals(std::ostream& out, const CompileComparison& c) {
  for (const StatTotals& t : c.totals) {
    out << "total " << t.stat << " in shared programs: " << figureText(t.shared_base) << " -> "
        << figureText(t.shared_current) << ' ' << percent(t.shared_base, t.shared_current) << '\n';
    out << t.stat << " in affected programs: " << figureText(t.affected_base) << " -> " << figureText(t.affected_current) << ' '
        << percent(t.affected_base, t.affected_current) << '\n';
    out << "helped: " << t.helped << "\nHURT: " << t.hurt << "\n\n";
  }
}

void verdictList(std::ostream& out, const CompileComparison& c, const std::string& verdict, bool markdown) {
  int n = 0;
  for (const CompileVerdict& v : c.configs) n += v.verdict == verdict;
  if (n == 0) return;
  out << (markdown ? "**" : "") << verdict << " (" << n << ")" << (markdown ? "**" : "") << ":\n";
  if (markdown) out << "\n| config | target | what changed |\n|---|---|---|\n";
  for (const CompileVerdict& v : c.configs) {
    if (v.verdict != verdict) continue;
    std::string reasons;
    for (const std::string& r : v.reasons) reasons += (reasons.empty() ? "" : "; ") + r;
    if (markdown)
      out << "| `" << v.name << "` | " << v.target << " | " << reasons << " |\n";
    else
      out << "  " << v.name << " on " << v.target << ": " << reasons << '\n';
  }
  out << '\n';
}

}  // namespace

std::string compileGateSummary(const CompileComparison& c) {
  return std::to_string(c.hurt) + " hurt, " + std::to_string(c.helped) + " helped, " + std::to_string(c.unchanged) +
         " unchanged (configs x targets)";
}

std::string compileGateText(const CompileComparison& c, const CompileGateContext& ctx, bool markdown) {
  std::ostringstream out;
  char th[32];
  std::snprintf(th, sizeof th, "%.3g%%", ctx.threshold * 100);
  if (markdown) {
    out << "### Compile gate: " << (c.failed() ? "**failed**" : "passed") << "\n\n"
        << compileGateSummary(c) << "; Mesa " << ctx.mesa_version << ", targets " << ctx.targets
        << "; a config is hurt when a program's cycle estimate rises by more than " << th
        << ", it spills more, or a SIMD width is dropped.\n\n";
  } else {
    out << "compile gate: " << ctx.base_dir << " -> " << ctx.current_dir << " (Mesa " << ctx.mesa_version
        << ", targets " << ctx.targets << ", threshold " << th << ")\n\n";
  }
  verdictList(out, c, "hurt", markdown);
  verdictList(out, c, "gone", markdown);
  verdictList(out, c, "helped", markdown);
  for (const std::string& n : c.notes) out << (markdown ? "- " : "note: ") << n << '\n';
  if (!c.notes.empty()) out << '\n';
  if (markdown) out << "<details><summary>shader-db totals</summary>\n\n```\n";
  totals(out, c);
  if (markdown) out << "```\n</details>\n";
  if (!markdown) out << "verdict: " << (c.failed() ? "FAILED: " : "passed: ") << compileGateSummary(c) << '\n';
  return out.str();
}

nlohmann::ordered_json compileGateJson(const CompileComparison& c, const CompileGateContext& ctx) {
  nlohmann::ordered_json configs = nlohmann::ordered_json::array();
  for (const CompileVerdict& v : c.configs)
    configs.push_back({{"name", v.name}, {"target", v.target}, {"verdict", v.verdict}, {"reasons", v.reasons},
                       {"cycles_ratio", v.cycles_ratio}});
  nlohmann::ordered_json totals = nlohmann::ordered_json::array();
  for (const StatTotals& t : c.totals)
    totals.push_back({{"stat", t.stat}, {"shared_base", figureJson(t.shared_base)}, {"shared_current", figureJson(t.shared_current)},
                      {"affected_base", figureJson(t.affected_base)}, {"affected_current", figureJson(t.affected_current)},
                      {"helped", t.helped}, {"hurt", t.hurt}});
  return {{"kind", "compile"},
          {"base", ctx.base_dir},
          {"current", ctx.current_dir},
          {"mesa_version", ctx.mesa_version},
          {"targets", ctx.targets},
          {"threshold", ctx.threshold},
          {"failed", c.failed()},
          {"hurt", c.hurt},
          {"helped", c.helped},
          {"unchanged", c.unchanged},
          {"totals", totals},
          {"configs", configs},
          {"notes", c.notes}};
}

}  // namespace texbench
