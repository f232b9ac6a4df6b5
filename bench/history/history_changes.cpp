#include "history/history_changes.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <optional>
#include <set>
#include <tuple>

#include "core/errors.hpp"
#include "core/pattern.hpp"

namespace texbench {
namespace {

// The key a commit id is looked up by among git's: builds record 12 hex digits, git gives 40.
std::string shortId(const std::string& id) {
  const bool hex = id.size() >= 12 && std::all_of(id.begin(), id.end(), [](char c) { return std::isxdigit(static_cast<unsigned char>(c)); });
  return hex ? id.substr(0, 12) : id;
}

// Seconds since the epoch of "YYYY-MM-DD", "YYYY-MM-DDTHH:MM:SS" with "Z", "+HH:MM" or
// "-HH:MM" (or none: UTC), as git's %cI and meta.json's date write them.
std::optional<long long> parseTime(const std::string& t) {
  int y = 0, mo = 0, d = 0, h = 0, mi = 0, s = 0, used = 0;
  if (std::sscanf(t.c_str(), "%4d-%2d-%2d%n", &y, &mo, &d, &used) != 3 || used != 10) return std::nullopt;
  std::size_t at = 10;
  long long offset = 0;
  if (at < t.size()) {
    if (t[at] != 'T' || std::sscanf(t.c_str() + at + 1, "%2d:%2d:%2d%n", &h, &mi, &s, &used) != 3 || used != 8)
      return std::nullopt;
    at += 9;
    if (at < t.size() && t[at] == 'Z') {
      ++at;
    } else if (at < t.size() && (t[at] == '+' || t[at] == '-')) {
      int oh = 0, om = 0;
      if (std::sscanf(t.c_str() + at + 1, "%2d:%2d%n", &oh, &om, &used) != 2 || used != 5) return std::nullopt;
      offset = (t[at] == '+' ? 1 : -1) * (oh * 3600LL + om * 60LL);
      at += 6;
    }
    if (at != t.size()) return std::nullopt;
  }
  if (mo < 1 || mo > 12 || d < 1 || d > 31 || h > 23 || mi > 59 || s > 60) return std::nullopt;
  std::tm tm{};
  tm.tm_year = y - 1900;
  tm.tm_mon = mo - 1;
  tm.tm_mday = d;
  tm.tm_hour = h;
  tm.tm_min = mi;
  tm.tm_sec = s;
  return static_cast<long long>(timegm(&tm)) - offset;
}

// A series' points at one commit pooled into one level: the mean of their logs, and an error
// that holds both their own intervals and how far apart they landed.
struct Pooled {
  LevelAt level;
  LevelPoint point;
};
Pooled pool(const std::vector<const StoredPoint*>& points, int commit) {
  double sum = 0, own = 0;
  bool busy = true;
  for (const StoredPoint* p : points) {
    sum += std::log(p->median_ms);
    const double se = logStandardError(p->ci_low_ms, p->ci_high_ms);
    own += se * se;
    busy = busy && p->busy;
  }
  const double k = static_cast<double>(points.size());
  const double mean = sum / k;
  double spread = 0;
  for (const StoredPoint* p : points) spread += (std::log(p->median_ms) - mean) * (std::log(p->median_ms) - mean);
  const double var = (own / k + (points.size() > 1 ? spread / (k - 1) : 0.0)) / k;
  const double se = std::sqrt(var);
  Pooled out;
  out.point = {mean, se};
  out.level = {commit, std::exp(mean), std::exp(mean - 1.96 * se), std::exp(mean + 1.96 * se),
               static_cast<int>(points.size()), busy};
  return out;
}

// The window --since opens: from a commit of the history on (an id or a prefix of four or more
// characters that names one commit), or every commit dated on or after a date.
void openWindow(HistoryAnalysis& a, const std::string& since) {
  const std::size_t n = a.commits.size();
  a.in_window.assign(n, false);
  if (n == 0) {
    if (!since.empty() && !parseTime(since))
      throw UsageError("--since " + quoteValue(since) + ": the history holds no commit yet, and it is no date");
    return;
  }
  if (since.empty()) {
    a.in_window.back() = true;
    a.window = "the newest commit, " + a.commits.back().id;
    return;
  }
  std::vector<std::size_t> named;
  // A full 40-digit hash names the commit its 12 digits name (builds record 12).
  const std::string key = shortId(since);
  for (std::size_t i = 0; i < n; ++i)
    if (a.commits[i].id == key || (key.size() >= 4 && a.commits[i].id.rfind(key, 0) == 0)) named.push_back(i);
  if (named.size() > 1 && std::none_of(named.begin(), named.end(), [&](std::size_t i) { return a.commits[i].id == key; }))
    throw UsageError("--since " + quoteValue(since) + " names " + std::to_string(named.size()) +
                     " commits of the history; give more of the id");
  if (!named.empty()) {
    std::size_t from = named.front();
    for (std::size_t i : named)
      if (a.commits[i].id == key) from = i;
    for (std::size_t i = from; i < n; ++i) a.in_window[i] = true;
    a.window = "commits from " + a.commits[from].id + " on";
    return;
  }
  const std::optional<long long> date = parseTime(since);
  if (!date)
    throw UsageError("--since " + quoteValue(since) +
                     " is neither a commit of the history nor a date (YYYY-MM-DD or YYYY-MM-DDTHH:MM:SSZ); "
                     "`texbench history list` shows the commits");
  for (std::size_t i = 0; i < n; ++i) {
    const std::optional<long long> t = parseTime(a.commits[i].time);
    a.in_window[i] = t && *t >= *date;
  }
  a.window = "commits dated " + since + " or later";
}

}  // namespace

double logStandardError(double low_ms, double high_ms) {
  if (!(low_ms > 0) || !(high_ms >= low_ms)) return 0;
  return (std::log(high_ms) - std::log(low_ms)) / (2 * 1.96);
}

int HistoryAnalysis::regressions_in_window() const {
  return static_cast<int>(std::count_if(changes.begin(), changes.end(),
                                        [](const SeriesChange& c) { return c.in_window && c.regression(); }));
}

std::vector<OrderedCommit> orderCommits(const std::vector<StoredCommit>& commits,
                                        const std::map<std::string, long long>& positions) {
  std::vector<OrderedCommit> out;
  std::vector<std::size_t> known_slots;
  std::vector<std::pair<long long, std::size_t>> known;  // (position, commit)
  for (std::size_t i = 0; i < commits.size(); ++i) {
    const auto it = positions.find(shortId(commits[i].id));
    out.push_back({commits[i].id, commits[i].time, it != positions.end()});
    if (it != positions.end()) {
      known_slots.push_back(i);
      known.push_back({it->second, i});
    }
  }
  // The slots git's commits took in the order added are refilled in git's order; the others stay.
  std::sort(known.begin(), known.end());
  std::vector<OrderedCommit> ordered = out;
  for (std::size_t k = 0; k < known.size(); ++k) ordered[known_slots[k]] = out[known[k].second];
  return ordered;
}

std::string HistoryAnalysis::unjudgedReason() const {
  if (window_series_judged > 0) return "";
  if (window_points == 0 && window_busy_left_out > 0)
    return "every point there (" + std::to_string(window_busy_left_out) +
           ") was measured busy on its own CPUs; measure again on a quieter runner, or --include-busy takes them";
  if (window_points == 0) return "no series was measured at those commits";
  return "every series measured there has fewer than 3 commits; file more runs";
}

HistoryAnalysis analyseHistory(const StoredHistory& h, const std::map<std::string, long long>& positions,
                               const HistoryQuery& q) {
  HistoryAnalysis a;
  a.commits = orderCommits(h.commits, positions);
  std::map<std::string, int> commit_index;
  for (std::size_t i = 0; i < a.commits.size(); ++i) commit_index[a.commits[i].id] = static_cast<int>(i);
  openWindow(a, q.since);
  const std::optional<Pattern> pattern = q.config.empty() ? std::nullopt : std::optional<Pattern>(Pattern("--config", q.config));

  std::map<long long, const StoredStack*> stacks;
  for (const StoredStack& s : h.stacks) stacks[s.id] = &s;
  // Each series' points by commit index.
  std::map<long long, std::map<int, std::vector<const StoredPoint*>>> by_series;
  std::map<long long, int> busy_left;
  std::set<long long> selected;  // the series --config takes
  for (const StoredSeries& s : h.series)
    if (!pattern || pattern->search(s.config)) selected.insert(s.id);
  for (const StoredPoint& p : h.points) {
    const auto commit = commit_index.find(p.commit);
    if (commit == commit_index.end())
      throw UsageError("the history is damaged: a run is filed under commit " + quoteValue(p.commit) +
                       ", which it does not list; restore it from a copy");
    if (p.busy && !q.include_busy) {
      ++busy_left[p.series];
      if (a.in_window[static_cast<std::size_t>(commit->second)] && selected.count(p.series))
        ++a.window_busy_left_out;
      continue;
    }
    by_series[p.series][commit->second].push_back(&p);
  }
  std::vector<const StoredSeries*> order;
  for (const StoredSeries& s : h.series)
    if (!pattern || pattern->search(s.config)) order.push_back(&s);
  std::sort(order.begin(), order.end(), [](const StoredSeries* x, const StoredSeries* y) {
    return std::tie(x->technique, x->config, x->stack) < std::tie(y->technique, y->config, y->stack);
  });
  a.series.reserve(order.size());  // the changes point into it
  std::vector<std::vector<ChangePoint>> found;
  for (const StoredSeries* s : order) {
    a.busy_left_out += busy_left[s->id];
    const auto it = by_series.find(s->id);
    if (it == by_series.end()) continue;
    const auto stack = stacks.find(s->stack);
    if (stack == stacks.end())
      throw UsageError("the history is damaged: series " + quoteValue(s->config) + " is of a stack it does not list");
    SeriesView v{s, stack->second, {}, 0};
    std::vector<LevelPoint> levels;
    for (const auto& [commit, points] : it->second) {
      const Pooled p = pool(points, commit);
      v.levels.push_back(p.level);
      levels.push_back(p.point);
      a.points += static_cast<long long>(points.size());
      if (a.in_window[static_cast<std::size_t>(commit)]) a.window_points += static_cast<long long>(points.size());
    }
    found.push_back(findChangePoints(levels, q.settings));
    // findChangePoints tests a series of 3 commits or more (the newest may change alone).
    if (levels.size() >= 3 && std::any_of(it->second.begin(), it->second.end(), [&](const auto& c) {
          return a.in_window[static_cast<std::size_t>(c.first)];
        }))
      ++a.window_series_judged;
    double first = 0;
    const std::size_t first_end = found.back().empty() ? levels.size() : found.back().front().index;
    for (std::size_t i = 0; i < first_end; ++i) first += levels[i].y;
    v.reference_ms = std::exp(first / static_cast<double>(first_end));
    a.series.push_back(std::move(v));
  }
  std::map<int, int> at_commit;
  for (std::size_t i = 0; i < a.series.size(); ++i) {
    for (const ChangePoint& c : found[i]) {
      if (!c.reported) continue;
      SeriesChange sc;
      sc.view = &a.series[i];
      sc.before_commit = a.series[i].levels[c.index - 1].commit;
      sc.after_commit = a.series[i].levels[c.index].commit;
      sc.change = c;
      sc.in_window = a.in_window[static_cast<std::size_t>(sc.after_commit)];
      ++at_commit[sc.after_commit];
      a.changes.push_back(sc);
    }
  }
  for (SeriesChange& c : a.changes) c.series_at_commit = at_commit[c.after_commit];
  std::stable_sort(a.changes.begin(), a.changes.end(),
                   [](const SeriesChange& x, const SeriesChange& y) { return x.after_commit > y.after_commit; });
  return a;
}

}  // namespace texbench
