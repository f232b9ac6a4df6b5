#pragma once
// Where a series' level moved: E-Divisive means (Matteson and James, 2014) finds the best
// split of a segment by the energy distance between its two sides; a t-test on the two sides'
// weighted means decides whether the split is a change (as Apache Otava/Hunter test E-Divisive's
// candidates: deterministic and cheap where the original permutation test is neither, and it
// gives a p-value a reader can weigh), its p multiplied by the number of splits the search
// chose among (Hunter's plain t-test flags a few percent of pure-noise series). Accepted splits
// cut the segment and both sides are searched again; at the end every change is judged once
// more against its final neighbours.
// Pure: levels in, changes out (bench/history/history_changes.cpp feeds it a series).
#include <cstddef>
#include <span>
#include <vector>

namespace texbench {

// One point of a series: log of its level (ms) and the standard error of that log, from the
// run's own interval. The error weighs the point: one whose interval is wide moves a side's
// mean, and the test, less than one measured tightly.
struct LevelPoint {
  double y = 0;
  double se = 0;
};

struct ChangeSettings {
  double p_value = 0.001;   // a split is a change when the test's two-sided p is below this
  double min_change = 0.02; // and the levels differ by at least this much (ratio 1.02 or 1/1.02)
};

// A side's level: weighted mean of the log levels and its standard error, over n points.
struct SideLevel {
  double mean = 0, se = 0;
  int n = 0;
};

struct ChangePoint {
  std::size_t index = 0;  // the first point at the new level
  double p_value = 1;     // findChangePoints: adjusted for the search (Bonferroni over the splits tried)
  double p_test = 1;      // the t-test's own p at this split
  SideLevel before, after;
  double df = 0;          // the test's degrees of freedom
  double ratio = 1;       // after / before (exp of the difference of the log means)
  double ratio_low = 1, ratio_high = 1;  // its 95% interval
  bool reported = true;   // false: significant but below min_change (a segment boundary only)
};

// Every change in the series, in order, those below min_change included with reported = false
// (they still bound their neighbours' levels). Each side of a change holds two points or more,
// but the newest point may be a change alone. Needs 3 points or more; fewer give none.
std::vector<ChangePoint> findChangePoints(std::span<const LevelPoint> points, const ChangeSettings& settings);

// The test at one split of [begin, end): the two sides' weighted means, the t statistic's p and
// the ratio's interval. Exposed for the tests and for re-judging a change against neighbours.
ChangePoint testSplit(std::span<const LevelPoint> points, std::size_t begin, std::size_t split, std::size_t end);

// The split of [begin, end) E-Divisive means prefers (largest energy statistic) among those
// that leave two points or more on each side, or, with `newest_alone` (the segment ends at the
// series' newest point), the newest point alone; end when there is none.
std::size_t bestSplit(std::span<const LevelPoint> points, std::size_t begin, std::size_t end, bool newest_alone);
// How many splits bestSplit chooses among.
std::size_t splitsTried(std::size_t begin, std::size_t end, bool newest_alone);

}  // namespace texbench
