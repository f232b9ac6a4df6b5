#include "gate/compare_report.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace texbench {
namespace {

std::string fmt(const char* f, double v) {
  char buf[48];
  std::snprintf(buf, sizeof buf, f, v);
  return buf;
}

// The timing verdicts that fail this gate, regressed first (--fail-on adds to it).
std::vector<std::string_view> failsOn(const Comparison& c) {
  std::vector<std::string_view> out{verdictName(Verdict::regressed)};
  for (Verdict v : c.fail_on)
    if (v != Verdict::regressed) out.push_back(verdictName(v));
  return out;
}

// What --duet and the verdict rule's looks change in the paired interval, for the method line.
std::string pairDesignText(const Comparison& c) {
  if (!c.pair_design) return "";
  std::string t;
  if (c.pair_design->cpu_swapped)
    t += "; both sides drawn at the same time on a CPU each, swapped pair by pair (--duet), the CPUs' difference "
         "taken out of the pairs";
  if (c.pair_design->looks > 1)
    t += "; the pairs stopped at one of " + std::to_string(c.pair_design->looks) +
         " looks, so each interval and p-value is corrected for them (Bonferroni)";
  return t;
}

std::string method(const Comparison& c, const ComparisonOptions& o) {
  const std::string level = fmt("%.0f%%", o.gate.level * 100);
  const bool pairs = c.unit == SamplingUnit::pairs;
  std::string m = pairs
                      ? "ratio current/base: exp of the 20% trimmed mean of the pairs' log ratios (each the "
                        "median over their common rounds; untrimmed below " + std::to_string(kMinPairsToTrim) + " pairs), " + level +
                            " Yuen's t interval over pairs of launches (texbench ab)" + pairDesignText(c)
                      : "ratio current/base of medians, " + level + " bootstrap CI over " +
                            std::string(unitName(c.unit.value_or(SamplingUnit::frames)));
  m += "; threshold " + fmt("%g%%", o.gate.threshold * 100) + ", false discovery rate " + fmt("%g", o.gate.alpha) +
       " over the configs (Benjamini-Hochberg)";
  if (c.drift_widened > 0)
    m += "; drift allowance added (" + fmt("%.1f%%", o.drift_cv * 100) + " between-run CV)";
  else if (!pairs)
    m += "; between-run spread " + fmt("%.2f%%", (std::exp(c.between_run_spread) - 1) * 100) + " added";
  if (!c.normalized_to.empty()) m += "; normalized to " + c.normalized_to;
  if (!c.fail_on.empty()) {
    m += "; fails on ";
    for (const std::string_view v : failsOn(c)) m.append(v == "regressed" ? "" : ", ").append(v);
  }
  for (const std::string& x : c.mismatches) m += "; mismatch allowed: " + x;
  for (const std::string& x : c.changed_techniques) m += "; technique changed: " + x;
  return m;
}

// Why the intervals are wide when the drift allowance was added, and what answers sharper.
std::string driftNote(const Comparison& c, const ComparisonOptions& o) {
  if (c.drift_widened == 0) return "";
  return "note: nothing here shows how far a config moves between launches (" + std::to_string(c.drift_widened) +
         " configs timed by single launches, fewer than " + std::to_string(kMinConfigsForSpread) +
         " to estimate the between-run spread, no --normalize-to), so their intervals are widened by the drift "
         "allowance: config medians vary " + fmt("%.1f%%", o.drift_cv * 100) +
         " between runs on texbench's machines (--drift-allowance). For a sharper answer measure both builds with "
         "`texbench ab`, or both runs with --repetitions 3, or pass --normalize-to a config of both.";
}

std::string interval(double low, double high) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "[%.4f, %.4f]", low, high);
  return buf;
}

std::vector<std::string> cells(const ConfigComparison& r) {
  std::string psnr = !r.image_psnr_db ? "" : std::isinf(*r.image_psnr_db) ? "same" : fmt("%.1f dB", *r.image_psnr_db);
  if (!r.estimate) return {r.name, std::string(verdictName(r.verdict)), "", "", r.base_ms > 0 ? fmt("%.3f", r.base_ms) : "",
                           r.current_ms > 0 ? fmt("%.3f", r.current_ms) : "", psnr, r.note};
  const RatioEstimate& e = *r.estimate;
  return {r.name,
          std::string(verdictName(r.verdict)),
          fmt("%.4f", e.ratio),
          interval(e.low, e.high),
          fmt("%.3f", r.base_ms),
          fmt("%.3f", r.current_ms),
          psnr,
          r.note};
}

const std::vector<std::string> kHeader = {"config", "verdict", "ratio", "95% CI", "base_ms", "current_ms", "image", "note"};

}  // namespace

std::string compareSummary(const Comparison& c) {
  std::string s;
  // Led by what a reader must act on: the regressions, then the slowdowns of uncertain size.
  for (Verdict v : {Verdict::regressed, Verdict::slower, Verdict::image_changed, Verdict::failed, Verdict::improved,
                    Verdict::faster, Verdict::unchanged, Verdict::inconclusive, Verdict::missing, Verdict::added,
                    Verdict::skipped}) {
    const auto it = c.counts.find(v);
    if (it == c.counts.end()) continue;
    if (!s.empty()) s.append(", ");
    s.append(verdictName(v)).append(" ").append(std::to_string(it->second));
  }
  return s + "; geometric mean ratio " + fmt("%.4f", c.geomean_ratio);
}

std::string compareText(const Comparison& c, const ComparisonOptions& o, bool markdown) {
  std::vector<std::vector<std::string>> rows;
  for (const ConfigComparison& r : c.configs) rows.push_back(cells(r));
  std::string out;
  if (markdown) {
    out += "**texbench compare**: " + compareSummary(c) + "\n\n";
    const auto line = [](const std::vector<std::string>& f) {
      std::string l = "|";
      for (const std::string& x : f) {
        std::string cell;
        for (char ch : x) cell += ch == '|' ? std::string("\\|") : std::string(1, ch);
        l.append(" ").append(cell).append(" |");
      }
      return l + "\n";
    };
    out += line(kHeader);
    out += "|---|---|---:|---|---:|---:|---|---|\n";
    for (const auto& r : rows) out += line(r);
    out.append("\n").append(method(c, o)).append(".\n");
    if (c.drift_widened > 0) out.append("\n").append(driftNote(c, o)).append("\n");
    if (c.busy.busy > 0) out.append("\n").append(c.busy.warning(c.measured)).append("\n");
    return out;
  }
  std::vector<std::size_t> width(kHeader.size());
  for (std::size_t i = 0; i < kHeader.size(); ++i) width[i] = kHeader[i].size();
  for (const auto& r : rows)
    for (std::size_t i = 0; i < r.size(); ++i) width[i] = std::max(width[i], r[i].size());
  const auto line = [&](const std::vector<std::string>& f) {
    std::string l;
    for (std::size_t i = 0; i < f.size(); ++i) {
      l += f[i];
      if (i + 1 < f.size()) l += std::string(width[i] - f[i].size() + 2, ' ');
    }
    while (!l.empty() && l.back() == ' ') l.pop_back();
    return l + "\n";
  };
  out += line(kHeader);
  for (const auto& r : rows) out += line(r);
  out.append("\n").append(compareSummary(c)).append("\n").append(method(c, o)).append("\n");
  if (c.drift_widened > 0) out.append(driftNote(c, o)).append("\n");
  if (c.busy.busy > 0) out.append(c.busy.warning(c.measured)).append("\n");
  return out;
}

nlohmann::ordered_json compareJson(const Comparison& c, const ComparisonOptions& o) {
  nlohmann::ordered_json j;
  j["summary"] = compareSummary(c);
  j["failed"] = c.failed();
  j["fail_on"] = failsOn(c);
  j["geomean_ratio"] = c.geomean_ratio;
  j["unit"] = c.unit ? std::string(unitName(*c.unit)) : std::string();
  j["threshold"] = o.gate.threshold;
  j["alpha"] = o.gate.alpha;
  j["level"] = o.gate.level;
  j["normalized_to"] = c.normalized_to;
  // How the pairs were measured: --duet's swapped CPUs, and the looks the intervals are corrected for.
  j["duet"] = c.pair_design && c.pair_design->cpu_swapped;
  j["looks"] = c.pair_design ? c.pair_design->looks : 1;
  j["between_run_spread"] = std::exp(c.between_run_spread) - 1;
  j["drift_allowance"] = c.drift_widened > 0 ? o.drift_cv : 0.0;  // the between-run CV it stands for
  j["drift_widened"] = c.drift_widened;
  j["drift_note"] = driftNote(c, o);
  j["mismatches"] = c.mismatches;
  j["changed_techniques"] = c.changed_techniques;
  j["busy_configs"] = c.busy.busy;
  j["busy_worst_other_cpu"] = c.busy.worst;
  j["busy_note"] = c.busy.warning(c.measured);
  nlohmann::ordered_json counts = nlohmann::ordered_json::object();
  for (const auto& [v, n] : c.counts) counts[std::string(verdictName(v))] = n;
  j["counts"] = counts;
  j["configs"] = nlohmann::ordered_json::array();
  for (const ConfigComparison& r : c.configs) {
    nlohmann::ordered_json e{{"name", r.name}, {"verdict", verdictName(r.verdict)}};
    if (r.estimate) {
      e["ratio"] = r.estimate->ratio;
      e["ci_low"] = r.estimate->low;
      e["ci_high"] = r.estimate->high;
      e["p_slower"] = r.estimate->p_slower;
      e["p_faster"] = r.estimate->p_faster;
      if (r.estimate->unit == SamplingUnit::pairs) e["pairs"] = r.estimate->pairs;
    }
    e["base_ms"] = r.base_ms;
    e["current_ms"] = r.current_ms;
    if (r.image_psnr_db) e["image_psnr_db"] = std::isinf(*r.image_psnr_db) ? nlohmann::ordered_json("inf") : nlohmann::ordered_json(*r.image_psnr_db);
    e["note"] = r.note;
    e["why"] = r.why;
    j["configs"].push_back(e);
  }
  return j;
}

}  // namespace texbench
