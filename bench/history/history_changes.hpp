#pragma once
// A stored history judged: its commits put in order, each series' points per commit turned into
// levels, change points found in every series (change_points.hpp) and grouped by the commit they
// start at, and the window a CI job asks about (--since) marked. Pure: stored rows in, plain
// findings out; the reporters and the page read HistoryAnalysis.
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "history/change_points.hpp"
#include "history/history_db.hpp"

namespace texbench {

// The commits in history order: by their place in the repository's history where git knows
// them (`positions`, commit id -> index), else in the order they were first added; a commit git
// does not know keeps its place among the others in the order added.
struct OrderedCommit {
  std::string id, time;
  bool in_repository = false;
};
std::vector<OrderedCommit> orderCommits(const std::vector<StoredCommit>& commits,
                                        const std::map<std::string, long long>& positions);

struct HistoryQuery {
  std::string config;  // --config REGEX ("" every config)
  std::string since;   // --since COMMIT|DATE ("" the newest commit alone)
  bool include_busy = false;
  ChangeSettings settings;
};

// One series' level at one commit (its points there pooled), as the analysis and the page see it.
struct LevelAt {
  int commit = 0;  // index into HistoryAnalysis::commits
  double median_ms = 0, low_ms = 0, high_ms = 0;
  int points = 0;
  bool busy = false;  // every point there was measured busy
};

struct SeriesView {
  const StoredSeries* series = nullptr;
  const StoredStack* stack = nullptr;
  std::vector<LevelAt> levels;  // in commit order; busy ones only with include_busy
  double reference_ms = 0;      // the level of its first segment
};

struct SeriesChange {
  const SeriesView* view = nullptr;
  int before_commit = 0, after_commit = 0;  // indices into commits
  ChangePoint change;
  int series_at_commit = 0;  // changes found at the same after commit, this one included
  bool in_window = false;
  bool regression() const { return change.ratio > 1; }
};

// Its changes point into its own series: moved, never copied (a copy would point into the
// original).
struct HistoryAnalysis {
  HistoryAnalysis() = default;
  HistoryAnalysis(HistoryAnalysis&&) = default;
  HistoryAnalysis& operator=(HistoryAnalysis&&) = default;
  HistoryAnalysis(const HistoryAnalysis&) = delete;
  HistoryAnalysis& operator=(const HistoryAnalysis&) = delete;

  std::vector<OrderedCommit> commits;
  std::vector<SeriesView> series;      // those the query selected, with 1 level or more
  std::vector<SeriesChange> changes;   // reported ones, newest after-commit first
  std::vector<bool> in_window;         // per commit: --since takes it in
  std::string window;                  // what the window is, in words
  int busy_left_out = 0;               // points measured busy that the analysis did not take
  long long points = 0;                // points taken
  int regressions_in_window() const;
  long long window_points = 0;          // points taken at the window's commits
  long long window_busy_left_out = 0;   // points at the window's commits measured busy, left out
  int window_series_judged = 0;         // series with a point in the window and enough points to test
  // Why nothing in the window could be judged (all its points busy, no series measured there,
  // every series there too short to test); "" when something was judged. history changes
  // exits 3 on it: a pass must be a verdict.
  std::string unjudgedReason() const;
};

// Throws UsageError for a --since that names no commit of the history and is no date
// (YYYY-MM-DD or an ISO 8601 time), and for a bad --config pattern.
HistoryAnalysis analyseHistory(const StoredHistory& history, const std::map<std::string, long long>& positions,
                               const HistoryQuery& query);

// A point's standard error in log units, from its 95% interval.
double logStandardError(double low_ms, double high_ms);

}  // namespace texbench
