#include "history/history_report.hpp"

#include <cmath>
#include <cstdio>
#include <ctime>
#include <map>
#include <set>

#include "core/errors.hpp"
#include "core/fnv_hash.hpp"
#include "timing/distributions.hpp"
#include "report/machine.hpp"

namespace texbench {
namespace {

using Json = nlohmann::ordered_json;

// Fixed digits, as a reader compares times; a value too large for that (a hand-edited 1e308)
// with an exponent, not cut off at the buffer's end.
std::string fixed(double v, int digits) {
  if (!(std::fabs(v) < 1e9)) return numberText(v);
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  return buf;
}

std::string pValue(double p) {
  char buf[32];
  std::snprintf(buf, sizeof buf, p < 0.001 ? "%.1e" : "%.4f", p);
  return buf;
}

std::string direction(const SeriesChange& c) { return c.regression() ? "regression" : "improvement"; }

// A side's level in ms with its 95% interval, by Student's t at the test's degrees of freedom
// (the ratio's interval uses the same), not the normal's 1.96: a side of few points is wide.
struct LevelMs {
  double ms, low, high;
};
LevelMs levelMs(const SideLevel& side, double df) {
  const double q = df > 0 ? studentTQuantile(0.975, df) : 0;
  return {std::exp(side.mean), std::exp(side.mean - q * side.se), std::exp(side.mean + q * side.se)};
}
std::string levelText(const SideLevel& side, double df) {
  const LevelMs l = levelMs(side, df);
  return fixed(l.ms, 4) + " ms [" + fixed(l.low, 4) + ", " + fixed(l.high, 4) + "]";
}

// A markdown table cell: its own pipes escaped (stack labels are written with them).
std::string cell(const std::string& text) {
  std::string out;
  for (const char c : text) {
    if (c == '|' || c == '`') out += '\\';
    out += c;
  }
  return out;
}

std::string commitsCovered(const HistoryAnalysis& a) {
  if (a.commits.empty()) return "no commits";
  return std::to_string(a.commits.size()) + " commit" + (a.commits.size() == 1 ? "" : "s") + " (" +
         a.commits.front().id + " .. " + a.commits.back().id + ")";
}

// The changes grouped by the commit they start at, newest first (a.changes is in that order).
std::vector<std::vector<const SeriesChange*>> findings(const HistoryAnalysis& a) {
  std::vector<std::vector<const SeriesChange*>> out;
  for (const SeriesChange& c : a.changes) {
    if (out.empty() || out.back().front()->after_commit != c.after_commit) out.emplace_back();
    out.back().push_back(&c);
  }
  return out;
}

std::string findingHead(const HistoryAnalysis& a, const std::vector<const SeriesChange*>& f) {
  int slower = 0, faster = 0;
  double lo = 1e300, hi = 0;
  for (const SeriesChange* c : f) {
    (c->regression() ? slower : faster) += 1;
    lo = std::min(lo, c->change.ratio);
    hi = std::max(hi, c->change.ratio);
  }
  std::string head = a.commits[static_cast<std::size_t>(f.front()->after_commit)].id + " (after " +
                     a.commits[static_cast<std::size_t>(f.front()->before_commit)].id + "): ";
  if (slower) head += std::to_string(slower) + " series slower";
  if (slower && faster) head += ", ";
  if (faster) head += std::to_string(faster) + " faster";
  head += " (x" + fixed(lo, 3) + (hi > lo ? " .. x" + fixed(hi, 3) : "") + ")";
  if (f.front()->in_window) head += " [in the window]";
  return head;
}

}  // namespace

std::string seriesId(const StoredStack& stack, const StoredSeries& series) {
  Fnv1a h;
  h.add(stack.key);
  h.addByte(0);
  h.add(series.config);
  return h.hex();
}

std::string changesText(const HistoryAnalysis& a, const std::string& db, const HistoryQuery& q, bool markdown) {
  std::string out;
  const int regressions = a.regressions_in_window();
  const std::string settings = "changes of " + fixed(q.settings.min_change * 100, 1) + "% or more at p < " +
                               pValue(q.settings.p_value) + " (E-Divisive means; a t-test on the sides' levels weighted by each point's interval, bounded for the search)";
  const std::string facts = db + ": " + commitsCovered(a) + ", " + std::to_string(a.series.size()) + " series, " +
                            std::to_string(a.points) + " points" +
                            (a.busy_left_out ? ", " + std::to_string(a.busy_left_out) +
                                                   " points measured busy left out (--include-busy takes them)"
                                             : "");
  const std::string verdict =
      regressions        ? std::to_string(regressions) + " series regressed in the window (" + a.window + ")"
      : a.window_series_judged ? "no regression starts in the window (" + a.window + ")"
                         : "nothing was judged in the window (" + a.window + "): " + a.unjudgedReason();
  const auto groups = findings(a);
  if (markdown) {
    const char* heading = regressions ? "regression" : a.unjudgedReason().empty() ? "no regression" : "nothing judged";
    out += std::string("### texbench history: ") + heading + "\n\n";
    out += facts + ".  \n" + settings + ".  \n**" + verdict + "**.\n\n";
    if (groups.empty()) return out + "No change points found.\n";
    out += "| commit | after | config | stack | before | after | ratio | p | |\n|---|---|---|---|---|---|---|---|---|\n";
    for (const auto& f : groups)
      for (const SeriesChange* c : f)
        out += "| " + cell(a.commits[static_cast<std::size_t>(c->after_commit)].id) + " | " +
               cell(a.commits[static_cast<std::size_t>(c->before_commit)].id) + " | " + cell(c->view->series->config) +
               " | " + cell(c->view->stack->label) + " | " + levelText(c->change.before, c->change.df) + " | " +
               levelText(c->change.after, c->change.df) + " | x" + fixed(c->change.ratio, 3) + " [" +
               fixed(c->change.ratio_low, 3) + ", " + fixed(c->change.ratio_high, 3) + "] | " +
               pValue(c->change.p_value) + " | " + (c->regression() ? "slower" : "faster") +
               (c->in_window ? " (window)" : "") + " |\n";
    return out;
  }
  out += facts + "\n" + settings + "\n";
  if (groups.empty()) {
    out += "no change points found\n";
  } else {
    out += std::to_string(a.changes.size()) + " change" + (a.changes.size() == 1 ? "" : "s") + " at " +
           std::to_string(groups.size()) + " commit" + (groups.size() == 1 ? "" : "s") + ", newest first:\n";
    for (const auto& f : groups) {
      out += "  " + findingHead(a, f) + "\n";
      for (const SeriesChange* c : f)
        out += std::string("    ") + (c->regression() ? "slower " : "faster ") + "x" + fixed(c->change.ratio, 3) +
               " [" + fixed(c->change.ratio_low, 3) + ", " + fixed(c->change.ratio_high, 3) + "]  p " +
               pValue(c->change.p_value) + "  " + c->view->series->config + "  " +
               levelText(c->change.before, c->change.df) + " -> " +
               levelText(c->change.after, c->change.df) + "  (" + c->view->stack->label + ")\n";
    }
  }
  out += verdict + "\n";
  return out;
}

Json changesJson(const HistoryAnalysis& a, const std::string& db, const HistoryQuery& q) {
  Json changes = Json::array();
  for (const SeriesChange& c : a.changes) {
    const ChangePoint& p = c.change;
    changes.push_back({{"series", seriesId(*c.view->stack, *c.view->series)},
                       {"config", c.view->series->config},
                       {"technique", c.view->series->technique},
                       {"stack", c.view->stack->label},
                       {"before_commit", a.commits[static_cast<std::size_t>(c.before_commit)].id},
                       {"after_commit", a.commits[static_cast<std::size_t>(c.after_commit)].id},
                       {"ratio", p.ratio},
                       {"ratio_low", p.ratio_low},
                       {"ratio_high", p.ratio_high},
                       {"p_value", p.p_value},
                       {"direction", direction(c)},
                       {"level_before_ms", levelMs(p.before, p.df).ms},
                       {"level_before_low_ms", levelMs(p.before, p.df).low},
                       {"level_before_high_ms", levelMs(p.before, p.df).high},
                       {"level_after_ms", levelMs(p.after, p.df).ms},
                       {"level_after_low_ms", levelMs(p.after, p.df).low},
                       {"level_after_high_ms", levelMs(p.after, p.df).high},
                       {"points_before", p.before.n},
                       {"points_after", p.after.n},
                       {"series_at_commit", c.series_at_commit},
                       {"in_window", c.in_window}});
  }
  Json commits = Json::array();
  for (std::size_t i = 0; i < a.commits.size(); ++i)
    commits.push_back({{"id", a.commits[i].id}, {"time", a.commits[i].time}, {"in_window", static_cast<bool>(a.in_window[i])}});
  return {{"database", db},
          {"method", "E-Divisive means; each split tested by a t-test on the two sides' levels weighted by each point's interval"},
          {"min_change", q.settings.min_change},
          {"p_value", q.settings.p_value},
          {"window", a.window},
          {"commits", commits},
          {"series", a.series.size()},
          {"points", a.points},
          {"busy_left_out", a.busy_left_out},
          {"regressions_in_window", a.regressions_in_window()},
          {"window_points", a.window_points},
          {"window_busy_left_out", a.window_busy_left_out},
          {"window_series_judged", a.window_series_judged},
          {"judged", a.unjudgedReason().empty()},
          {"unjudged_reason", a.unjudgedReason()},
          {"changes", changes}};
}

namespace {

// What both listings count: runs per commit, points per series, points measured busy.
struct Tally {
  std::map<std::string, int> runs_at;
  std::map<const SeriesView*, int> points;
  long long busy = 0;
};
Tally tally(const StoredHistory& h, const HistoryAnalysis& a) {
  Tally t;
  for (const StoredRun& r : h.runs) ++t.runs_at[r.commit];
  for (const SeriesView& v : a.series)
    for (const LevelAt& l : v.levels) t.points[&v] += l.points;
  for (const StoredPoint& p : h.points) t.busy += p.busy;
  return t;
}

}  // namespace

std::string listText(const StoredHistory& h, const HistoryAnalysis& a, const std::string& db) {
  Tally t = tally(h, a);
  std::map<std::string, int>& runs_at = t.runs_at;
  std::string out = db + ": " + std::to_string(h.runs.size()) + " runs, " + commitsCovered(a) + ", " +
                    std::to_string(h.series.size()) + " series on " + std::to_string(h.stacks.size()) + " stack" +
                    (h.stacks.size() == 1 ? "" : "s") + ", " + std::to_string(h.points.size()) + " points (" +
                    std::to_string(t.busy) + " measured busy)\n";
  out += "commits, in history order (" + std::string(a.commits.empty() || !a.commits.front().in_repository
                                                         ? "as added where git does not know them"
                                                         : "git's order where it knows them") + "):\n";
  for (const OrderedCommit& c : a.commits)
    out += "  " + c.id + "  " + (c.time.empty() ? "(no time)" : c.time) + "  " + std::to_string(runs_at[c.id]) +
           " run" + (runs_at[c.id] == 1 ? "" : "s") + (c.in_repository ? "" : "  (not in this repository)") + "\n";
  for (const StoredStack& s : h.stacks) {
    out += "stack " + s.label + ":\n";
    for (const SeriesView& v : a.series) {
      if (v.stack != &s) continue;
      out += "  " + v.series->config + "  " + std::to_string(t.points.at(&v)) + " points at " +
             std::to_string(v.levels.size()) + " commits\n";
    }
  }
  return out;
}

Json listJson(const StoredHistory& h, const HistoryAnalysis& a, const std::string& db) {
  Tally t = tally(h, a);
  Json commits = Json::array();
  for (const OrderedCommit& c : a.commits)
    commits.push_back({{"id", c.id}, {"time", c.time}, {"runs", t.runs_at[c.id]}, {"in_repository", c.in_repository}});
  Json series = Json::array();
  for (const SeriesView& v : a.series) {
    const int points = t.points.at(&v);
    series.push_back({{"series", seriesId(*v.stack, *v.series)},
                      {"config", v.series->config},
                      {"technique", v.series->technique},
                      {"stack", v.stack->label},
                      {"points", points},
                      {"commits", v.levels.size()}});
  }
  Json runs = Json::array();
  for (const StoredRun& r : h.runs)
    runs.push_back({{"run_id", r.run_id}, {"commit", r.commit}, {"commit_given", r.commit_given}, {"date", r.date},
                    {"host", r.host}, {"source", r.source}});
  return {{"database", db}, {"runs", runs}, {"commits", commits}, {"series", series},
          {"points", h.points.size()}, {"busy_points", t.busy}};
}

Json pageData(const HistoryAnalysis& a, const std::string& db, const HistoryQuery& q) {
  Json commits = Json::array();
  for (std::size_t i = 0; i < a.commits.size(); ++i)
    commits.push_back({{"id", a.commits[i].id}, {"time", a.commits[i].time}, {"index", i}});
  Json stacks = Json::array();
  std::map<const StoredStack*, std::string> stack_ids;
  for (const SeriesView& v : a.series) {
    if (stack_ids.count(v.stack)) continue;
    stack_ids[v.stack] = "k" + std::to_string(stack_ids.size() + 1);
    stacks.push_back({{"id", stack_ids[v.stack]}, {"label", v.stack->label}});
  }
  Json series = Json::array();
  for (const SeriesView& v : a.series) {
    Json points = Json::array();
    for (const LevelAt& l : v.levels)
      points.push_back(Json::array({l.commit, l.median_ms, l.low_ms, l.high_ms, l.busy ? 1 : 0}));
    series.push_back({{"id", seriesId(*v.stack, *v.series)},
                      {"config", v.series->config},
                      {"technique", v.series->technique},
                      {"stack", stack_ids[v.stack]},
                      {"reference_ms", v.reference_ms},
                      {"points", points}});
  }
  Json changes = changesJson(a, db, q)["changes"];
  for (std::size_t i = 0; i < a.changes.size(); ++i) {
    changes[i]["stack"] = stack_ids[a.changes[i].view->stack];
    changes[i]["after_index"] = a.changes[i].after_commit;
  }
  return {{"title", db},
          {"generated", utcNowIso()},
          {"min_change", q.settings.min_change},
          {"p_value", q.settings.p_value},
          {"busy_left_out", a.busy_left_out},
          {"window", a.window},
          {"commits", commits},
          {"stacks", stacks},
          {"series", series},
          {"changes", changes}};
}

}  // namespace texbench
