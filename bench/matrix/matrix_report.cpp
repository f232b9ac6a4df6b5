#include "matrix/matrix_report.hpp"

#include <cstdio>
#include <sstream>

#include "report/csv.hpp"

namespace texbench {
namespace {

std::string num(double v, const char* format) {
  return formatNumber(v, format);
}

nlohmann::ordered_json estimateJson(const Estimate& e) {
  if (!e.present) return nullptr;
  return {{"value", e.value}, {"ci_low", e.low}, {"ci_high", e.high}};
}

// "1.13 [1.10, 1.16]", or "" where absent.
std::string withInterval(const Estimate& e) {
  return e.present ? num(e.value, "%.3g") + " [" + num(e.low, "%.3g") + ", " + num(e.high, "%.3g") + "]" : "";
}

std::string joined(const std::vector<std::string>& v) {
  std::string s;
  for (const std::string& x : v) s += (s.empty() ? "" : ", ") + x;
  return s;
}

// "holds on A, B; opposite on C; unclear on D; untested on E".
std::string whereItHolds(const Finding& f) {
  std::string s;
  const auto part = [&s](const char* what, const std::vector<std::string>& who) {
    if (who.empty()) return;
    s += (s.empty() ? "" : "; ") + std::string(what) + " on " + joined(who);
  };
  part("holds", f.holds);
  part("opposite", f.opposite);
  part("unclear", f.unclear);
  part("untested", f.untested);
  return s;
}

std::string cellText(const MatrixCell& c) {
  if (!c.ok()) return c.status;
  std::string s = num(c.median_ms, "%.3g") + " ms";
  if (c.relative.present) s += ", x" + num(c.relative.value, "%.3g");
  if (c.ratio.present) s += ", ratio " + withInterval(c.ratio);
  return s;
}

std::size_t count(const Matrix& m, const char* verdict) {
  std::size_t n = 0;
  for (const Finding& f : m.findings) n += f.verdict == verdict;
  return n;
}

std::string headline(const Matrix& m) {
  std::string labels;
  for (const MatrixRenderer& r : m.renderers) labels += (labels.empty() ? "" : ", ") + r.label;
  return std::to_string(m.rows.size()) + " configs on " + std::to_string(m.renderers.size()) +
         " renderers (" + labels + "); relative costs are over " + m.reference + " of the same run; " +
         num(m.level * 100, "%.0f") + "% intervals";
}

std::string findingsSummary(const Matrix& m) {
  return std::to_string(m.findings.size()) + " findings: " + std::to_string(count(m, "all")) + " hold on all, " +
         std::to_string(count(m, "some")) + " on some, " + std::to_string(count(m, "none")) + " on none";
}

}  // namespace

nlohmann::ordered_json matrixJson(const Matrix& m) {
  nlohmann::ordered_json renderers = nlohmann::ordered_json::array();
  for (const MatrixRenderer& r : m.renderers) {
    renderers.push_back({{"label", r.label}, {"dir", r.dir}, {"renderer", r.renderer}, {"backend", r.backend},
                         {"driver", r.driver}, {"timing_source", r.timing_source}, {"size", r.size},
                         {"suite", r.suite}});
  }
  nlohmann::ordered_json configs = nlohmann::ordered_json::array();
  for (const MatrixRow& row : m.rows) {
    nlohmann::ordered_json cells = nlohmann::ordered_json::array();
    for (const MatrixCell& c : row.cells) {
      cells.push_back({{"status", c.status}, {"median_ms", c.median_ms}, {"ci_low_ms", c.ci_low_ms},
                       {"ci_high_ms", c.ci_high_ms}, {"relative", estimateJson(c.relative)},
                       {"ratio", estimateJson(c.ratio)}, {"rank", c.rank}});
    }
    configs.push_back({{"name", row.name}, {"technique", row.technique}, {"form", row.form},
                       {"group_first", row.group_first}, {"ranked", row.ranked}, {"renderers", cells}});
  }
  nlohmann::ordered_json agreement = nlohmann::ordered_json::array();
  for (const Agreement& g : m.agreement) {
    agreement.push_back({{"a", m.renderers[g.a].label}, {"b", m.renderers[g.b].label}, {"configs", g.configs},
                         {"kendall_tau", estimateJson(g.tau)}});
  }
  nlohmann::ordered_json findings = nlohmann::ordered_json::array();
  for (const Finding& f : m.findings) {
    nlohmann::ordered_json per = nlohmann::ordered_json::array();
    for (const Estimate& e : f.per_renderer) per.push_back(estimateJson(e));
    findings.push_back({{"statement", f.statement}, {"kind", f.kind}, {"source", f.source}, {"a", f.a}, {"b", f.b},
                        {"bound", f.bound}, {"above", f.above}, {"verdict", f.verdict}, {"holds", f.holds},
                        {"opposite", f.opposite}, {"unclear", f.unclear}, {"untested", f.untested},
                        {"per_renderer", per}});
  }
  return {{"schema_version", kMatrixSchemaVersion}, {"texbench_version", TEXBENCH_VERSION},
          {"level", m.level},                     {"reference", m.reference},
          {"renderers", renderers},               {"configs", configs},
          {"agreement", agreement},               {"findings", findings},
          {"notes", m.notes}};
}

std::string matrixCsv(const Matrix& m) {
  std::string s = csvRow({"config", "technique", "form", "renderer", "status", "median_ms", "ci_low_ms", "ci_high_ms",
                          "relative", "relative_ci_low", "relative_ci_high", "ratio", "ratio_ci_low", "ratio_ci_high",
                          "rank"});
  const auto est = [](const Estimate& e, std::vector<std::string>& f) {
    for (double v : {e.value, e.low, e.high}) f.push_back(e.present ? num(v, "%.6g") : "");
  };
  for (const MatrixRow& row : m.rows) {
    for (std::size_t k = 0; k < m.renderers.size(); ++k) {
      const MatrixCell& c = row.cells[k];
      std::vector<std::string> f{row.name, row.technique, row.form, m.renderers[k].label, c.status};
      for (double v : {c.median_ms, c.ci_low_ms, c.ci_high_ms}) f.push_back(c.ok() ? num(v, "%.6g") : "");
      est(c.relative, f);
      est(c.ratio, f);
      f.push_back(c.rank > 0 ? std::to_string(c.rank) : "");
      s += csvRow(f);
    }
  }
  return s;
}

std::string matrixMarkdown(const Matrix& m) {
  std::ostringstream out;
  out << "# Renderers side by side\n\n" << headline(m) << ".\n\n";
  out << "| renderer | backend | driver | clock | size | run |\n|---|---|---|---|---|---|\n";
  for (const MatrixRenderer& r : m.renderers)
    out << "| " << r.label << " | " << r.backend << " | " << (r.driver.empty() ? "default" : r.driver) << " | "
        << r.timing_source << " | " << r.size << " | `" << r.dir << "` |\n";
  out << "\n## Findings\n\n" << findingsSummary(m) << ".\n\n| holds on | statement | where | source |\n|---|---|---|---|\n";
  for (const Finding& f : m.findings)
    out << "| " << f.verdict << " | " << f.statement << " | " << whereItHolds(f) << " | " << f.source << " |\n";
  out << "\n## Rank agreement (Kendall's tau-b of the techniques' costs)\n\n| renderers | configs | tau [interval] |\n"
         "|---|---|---|\n";
  for (const Agreement& g : m.agreement)
    out << "| " << m.renderers[g.a].label << " ~ " << m.renderers[g.b].label << " | " << g.configs << " | "
        << (g.tau.present ? withInterval(g.tau) : "too few configs") << " |\n";
  out << "\n## Configs\n\nEach cell: median, cost relative to the reference, and a loop form's ratio to its "
         "group's first form with its interval.\n\n| config |";
  for (const MatrixRenderer& r : m.renderers) out << " " << r.label << " |";
  out << "\n|---|";
  for (std::size_t k = 0; k < m.renderers.size(); ++k) out << "---|";
  out << "\n";
  for (const MatrixRow& row : m.rows) {
    out << "| `" << row.name << "` |";
    for (const MatrixCell& c : row.cells) out << " " << cellText(c) << " |";
    out << "\n";
  }
  if (!m.notes.empty()) {
    out << "\n## Notes\n\n";
    for (const std::string& n : m.notes) out << "- " << n << "\n";
  }
  return out.str();
}

std::string matrixText(const Matrix& m) {
  std::ostringstream out;
  out << headline(m) << "\n";
  for (const MatrixRenderer& r : m.renderers)
    out << "  " << r.label << ": " << r.timing_source << ", " << r.size << ", " << r.dir << "\n";
  out << "\n" << findingsSummary(m) << "\n";
  for (const Finding& f : m.findings) {
    char tag[16];
    std::snprintf(tag, sizeof tag, "[%-4s]", f.verdict.c_str());
    out << "  " << tag << " " << f.statement << " (" << whereItHolds(f) << ")\n";
  }
  out << "\nrank agreement (Kendall's tau-b)\n";
  for (const Agreement& g : m.agreement)
    out << "  " << m.renderers[g.a].label << " ~ " << m.renderers[g.b].label << ": "
        << (g.tau.present ? withInterval(g.tau) : "too few configs") << " over " << g.configs << " configs\n";
  out << "\nconfigs (median, cost relative to " << m.reference << ", loop-form ratio)\n";
  for (const MatrixRow& row : m.rows) {
    out << "  " << row.name << "\n";
    for (std::size_t k = 0; k < row.cells.size(); ++k)
      out << "      " << m.renderers[k].label << ": " << cellText(row.cells[k]) << "\n";
  }
  for (const std::string& n : m.notes) out << "note: " << n << "\n";
  return out.str();
}

}  // namespace texbench
