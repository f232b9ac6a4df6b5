#include "history/change_points.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <utility>

#include "timing/distributions.hpp"
#include "timing/statistics.hpp"

namespace texbench {
namespace {

// A floor on each point's variance (log units: a 0.0001% error): points recorded without an
// interval, all equal, must still weigh something finite.
constexpr double kVarianceFloor = 1e-12;

double variance(const LevelPoint& p) { return std::isfinite(p.se) && p.se > 0 ? p.se * p.se : 0.0; }

// Run-to-run scatter the points' own intervals do not hold (a run's interval is of its frames;
// the next run of the same commit lands elsewhere by more than that), for weighing the points
// while searching: from the successive differences, which a step in the level barely moves, and
// by medians, which one point far off (or one claiming a huge interval) does not move either.
// A difference of two points is normal with twice a point's variance; the median of a squared
// standard normal is 0.4549.
double extraVariance(std::span<const LevelPoint> p, std::size_t begin, std::size_t end) {
  if (end - begin < 2) return 0;
  std::vector<double> diffs, own;
  for (std::size_t i = begin + 1; i < end; ++i) diffs.push_back((p[i].y - p[i - 1].y) * (p[i].y - p[i - 1].y) / 2);
  for (std::size_t i = begin; i < end; ++i) own.push_back(variance(p[i]));
  return std::max(0.0, median(diffs) / 0.4549 - median(own));
}

// The weighted energy distance's sums: pairs within each side and across, with every pair
// weighted by its two points' weights, so a noisy point's distances count less.
double pairTerm(const LevelPoint& a, double wa, const LevelPoint& b, double wb) {
  return wa * wb * std::abs(a.y - b.y);
}

}  // namespace

std::size_t splitsTried(std::size_t begin, std::size_t end, bool newest_alone) {
  const std::size_t n = end - begin;
  return (n >= 4 ? n - 3 : 0) + (newest_alone && n >= 3 ? 1 : 0);
}

std::size_t bestSplit(std::span<const LevelPoint> p, std::size_t begin, std::size_t end, bool newest_alone) {
  if (splitsTried(begin, end, newest_alone) == 0) return end;
  const double extra = extraVariance(p, begin, end);
  std::vector<double> w(end - begin);
  for (std::size_t i = begin; i < end; ++i) w[i - begin] = 1.0 / (variance(p[i]) + extra + kVarianceFloor);
  auto weight = [&](std::size_t i) { return w[i - begin]; };

  // Left side [begin, split), right side [split, end); start with one point on the left and
  // move one point across per step, updating the sums with its distances to each side: O(n^2)
  // for the whole search, O(n) memory.
  double within_left = 0, within_right = 0, across = 0;
  double sum_left = weight(begin), sq_left = weight(begin) * weight(begin), sum_right = 0, sq_right = 0;
  for (std::size_t j = begin + 1; j < end; ++j) {
    sum_right += weight(j);
    sq_right += weight(j) * weight(j);
    across += pairTerm(p[begin], weight(begin), p[j], weight(j));
    for (std::size_t k = j + 1; k < end; ++k) within_right += pairTerm(p[j], weight(j), p[k], weight(k));
  }
  std::size_t best = end;
  double best_q = -1;
  for (std::size_t split = begin + 1; split < end; ++split) {
    if (split > begin + 1) {  // point split-1 crosses from the right side to the left
      const std::size_t m = split - 1;
      double to_left = 0, to_right = 0;
      for (std::size_t i = begin; i < m; ++i) to_left += pairTerm(p[i], weight(i), p[m], weight(m));
      for (std::size_t j = split; j < end; ++j) to_right += pairTerm(p[m], weight(m), p[j], weight(j));
      within_left += to_left;
      within_right -= to_right;
      across += to_right - to_left;
      sum_left += weight(m);
      sq_left += weight(m) * weight(m);
      sum_right -= weight(m);
      sq_right -= weight(m) * weight(m);
    }
    // Both sides of two points or more: one point is one run, and one run far off (a burst of
    // another process's load) is no new level. The newest point alone is the exception, so that
    // a commit just measured can be found slower at once (and an outlier there is one rerun away).
    const bool allowed = (split - begin >= 2 && end - split >= 2) || (newest_alone && split + 1 == end && split - begin >= 2);
    if (!allowed) continue;
    const double nl = static_cast<double>(split - begin), nr = static_cast<double>(end - split);
    const double pairs_left = (sum_left * sum_left - sq_left) / 2, pairs_right = (sum_right * sum_right - sq_right) / 2;
    double d_left = nl > 1 && pairs_left > 0 ? within_left / pairs_left : -1;
    double d_right = nr > 1 && pairs_right > 0 ? within_right / pairs_right : -1;
    // A side of one point has no pairs of its own: it borrows the other side's spread, else its
    // zero would favour cutting single points off the ends of every series.
    if (d_left < 0) d_left = std::max(d_right, 0.0);
    if (d_right < 0) d_right = std::max(d_left, 0.0);
    const double d_across = across / (sum_left * sum_right);
    const double q = nl * nr / (nl + nr) * (2 * d_across - d_left - d_right);
    if (q > best_q) {
      best_q = q;
      best = split;
    }
  }
  return best;
}

ChangePoint testSplit(std::span<const LevelPoint> p, std::size_t begin, std::size_t split, std::size_t end) {
  ChangePoint c;
  c.index = split;
  const std::size_t n = end - begin;
  if (split <= begin || split >= end || n < 3) return c;  // nothing to test: p stays 1
  // The variance every point gets on top of its own: DerSimonian and Laird's moment estimate,
  // pooled over the two sides (Cochran's Q about each side's mean, weighted by the points' own
  // intervals, beyond its n - 2 degrees of freedom). Weighted, so a point that claims a wide
  // interval neither hides the others' scatter nor adds its own.
  auto sums = [&](std::size_t a, std::size_t b, double extra) {
    double sw = 0, swy = 0, sw2 = 0;
    for (std::size_t i = a; i < b; ++i) {
      const double w = 1.0 / (variance(p[i]) + extra + kVarianceFloor);
      sw += w;
      swy += w * p[i].y;
      sw2 += w * w;
    }
    return std::array<double, 3>{sw, swy, sw2};
  };
  const double df = static_cast<double>(n - 2);
  double cochran = 0, c_sum = 0;
  for (const auto& [a, b] : {std::pair{begin, split}, std::pair{split, end}}) {
    const auto [sw, swy, sw2] = sums(a, b, 0);
    const double m = swy / sw;
    for (std::size_t i = a; i < b; ++i) cochran += (p[i].y - m) * (p[i].y - m) / (variance(p[i]) + kVarianceFloor);
    c_sum += sw - sw2 / sw;
  }
  const double extra = c_sum > 0 ? std::max(0.0, (cochran - df) / c_sum) : 0.0;
  auto side = [&](std::size_t a, std::size_t b) {
    const auto [sw, swy, sw2] = sums(a, b, extra);
    return SideLevel{swy / sw, std::sqrt(1.0 / sw), static_cast<int>(b - a)};
  };
  c.before = side(begin, split);
  c.after = side(split, end);
  c.df = df;
  const double diff = c.after.mean - c.before.mean;
  const double se = std::hypot(c.before.se, c.after.se);
  c.p_value = std::min(1.0, 2.0 * studentTCdf(-std::abs(diff) / se, df));
  const double q = studentTQuantile(0.975, df);
  c.ratio = std::exp(diff);
  c.ratio_low = std::exp(diff - q * se);
  c.ratio_high = std::exp(diff + q * se);
  return c;
}

namespace {

// The split was the best of the segment's splitsTried, so its p is that many tests' smallest:
// Bonferroni's bound over them. Without it a history of pure noise flags about one series in 50
// at 20 points and one in 25 at 500 (p < 0.001 nominal); with it, 1 in 1000 or fewer (measured,
// docs/commands/history.md).
ChangePoint searched(std::span<const LevelPoint> points, std::size_t begin, std::size_t split, std::size_t end) {
  ChangePoint c = testSplit(points, begin, split, end);
  c.p_test = c.p_value;
  const std::size_t tried = std::max<std::size_t>(1, splitsTried(begin, end, end == points.size()));
  c.p_value = std::min(1.0, c.p_value * static_cast<double>(tried));
  return c;
}

}  // namespace

std::vector<ChangePoint> findChangePoints(std::span<const LevelPoint> points, const ChangeSettings& settings) {
  const std::size_t n = points.size();
  std::vector<std::size_t> cuts;
  // Binary segmentation: a segment's best split, kept when significant, and both sides searched
  // again. Each kept split makes a segment smaller, so it ends after at most n splits.
  std::vector<std::pair<std::size_t, std::size_t>> todo{{0, n}};
  while (!todo.empty()) {
    const auto [begin, end] = todo.back();
    todo.pop_back();
    const std::size_t split = bestSplit(points, begin, end, end == n);
    if (split >= end || searched(points, begin, split, end).p_value >= settings.p_value) continue;
    cuts.push_back(split);
    todo.push_back({begin, split});
    todo.push_back({split, end});
  }
  std::sort(cuts.begin(), cuts.end());
  // Each change judged again between its final neighbours (a side measured on a segment that
  // held a second change was mixed); the weakest that no longer passes goes, and the rest are
  // judged again, until all pass.
  std::vector<ChangePoint> out;
  for (;;) {
    out.clear();
    std::size_t weakest = cuts.size();
    double weakest_p = settings.p_value;
    for (std::size_t k = 0; k < cuts.size(); ++k) {
      const std::size_t begin = k == 0 ? 0 : cuts[k - 1], end = k + 1 == cuts.size() ? n : cuts[k + 1];
      out.push_back(searched(points, begin, cuts[k], end));
      if (out.back().p_value >= weakest_p) {
        weakest_p = out.back().p_value;
        weakest = k;
      }
    }
    if (weakest == cuts.size()) break;
    cuts.erase(cuts.begin() + static_cast<std::ptrdiff_t>(weakest));
  }
  const double floor = std::log1p(settings.min_change);
  for (ChangePoint& c : out) c.reported = std::abs(std::log(c.ratio)) >= floor;
  return out;
}

}  // namespace texbench
