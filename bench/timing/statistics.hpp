#pragma once
// Statistics over samples as pure free functions (no GL, no clock), in the manner of
// google/benchmark's statistics: each takes a span of doubles and returns a number.
#include <cstdint>
#include <span>
#include <vector>

namespace texbench {

// Each throws std::invalid_argument on an empty span (stddev and cv need two samples).
double median(std::span<const double> samples);
double mean(std::span<const double> samples);
double minimum(std::span<const double> samples);
double stddev(std::span<const double> samples);  // sample standard deviation (n - 1)
double cv(std::span<const double> samples);      // stddev / mean
// Linear interpolation between closest ranks (numpy's default), p in [0, 100].
double percentile(std::span<const double> samples, double p);
double mad(std::span<const double> samples);  // median absolute deviation (unscaled)

// Tukey's fences: counts of samples beyond q1 - 1.5 IQR / q3 + 1.5 IQR (mild) and 3 IQR (extreme).
struct Outliers {
  int low_mild = 0, high_mild = 0, low_extreme = 0, high_extreme = 0;
  int total() const { return low_mild + high_mild + low_extreme + high_extreme; }
};
Outliers tukeyOutliers(std::span<const double> samples);

// Kendall's tau-b of paired observations (x[i], y[i]): (concordant - discordant pairs) over
// sqrt((n0 - ties in x)(n0 - ties in y)), n0 = n(n-1)/2; tau-b rather than tau-a so that tied
// values (equal costs, or configs drawn twice by a bootstrap) neither count for nor against.
// NaN when either side is constant; throws on fewer than 2 pairs or unequal lengths. O(n^2).
double kendallTauB(std::span<const double> x, std::span<const double> y);

// Ordinary least squares y = intercept + slope * x, with R^2 (1 - residual / total sum of
// squares; 1 when y is constant and fitted exactly). Throws on fewer than 2 points, unequal
// lengths, or x all equal (no slope to fit).
struct LineFit {
  double intercept = 0, slope = 0, r2 = 0;
};
LineFit fitLine(std::span<const double> x, std::span<const double> y);

// A small, fast, seedable generator (splitmix64): the same seed gives the same intervals on
// every platform, which std::mt19937 with std:: distributions does not promise.
class SplitMix64 {
 public:
  explicit SplitMix64(std::uint64_t seed) : state_(seed) {}
  std::uint64_t next();
  std::size_t below(std::size_t n);  // uniform in [0, n)
 private:
  std::uint64_t state_;
};

struct Interval {
  double low = 0;
  double high = 0;
};

// Percentile bootstrap of the median: `resamples` resamples with replacement, the (1 - level)/2
// and (1 + level)/2 quantiles of their medians.
Interval bootstrapMedianCi(std::span<const double> samples, double level, int resamples, std::uint64_t seed);

// The same for the ratio of medians of two samples (b over a), resampling each independently.
Interval bootstrapRatioCi(std::span<const double> a, std::span<const double> b, double level, int resamples,
                          std::uint64_t seed);

// Two-level (clustered) bootstrap for samples that come in clusters, such as the frames of
// separate process launches (repetitions): frames within one launch are correlated, so the
// frame-level bootstrap above understates the uncertainty between launches. Each resample draws
// clusters with replacement, then frames with replacement within each drawn cluster, and takes
// the median of the pool. `clusters` holds each cluster's samples. With one cluster this is the
// frame-level bootstrap.
Interval clusteredMedianCi(const std::vector<std::span<const double>>& clusters, double level, int resamples,
                           std::uint64_t seed);
// The bootstrap distribution behind clusteredMedianCi: `resamples` medians of two-level
// resamples (cluster, then samples), for callers that combine distributions (the gate divides
// one run's by another's).
std::vector<double> clusteredMedianReplicates(const std::vector<std::span<const double>>& clusters,
                                              int resamples, std::uint64_t seed);
// The (1 - level)/2 and (1 + level)/2 quantiles of a bootstrap distribution (reorders it).
Interval percentileInterval(std::vector<double>& replicates, double level);

// Three levels, for frames that come in blocks (interleaving rounds) within launches: each
// resample draws launches with replacement, then blocks with replacement within each drawn
// launch, then frames within each drawn block, and takes the median of the pool. The rounds of
// one launch see the machine at different moments, so their spread is variation a rerun sees
// and the frames of one block are not (docs/timing.md, "Honest intervals"). With one launch,
// blocks and frames; with one block a launch, clusteredMedianCi.
Interval nestedMedianCi(const std::vector<std::vector<std::span<const double>>>& launches, double level,
                        int resamples, std::uint64_t seed);

// The ratio of pooled medians (b over a) where a[k] and b[k] were measured together (the same
// launch, interleaved): clusters are drawn in pairs, the same k for both, so what the launch did
// to both cancels in the ratio as it does in the measurement.
Interval clusteredRatioCi(const std::vector<std::span<const double>>& a,
                          const std::vector<std::span<const double>>& b, double level, int resamples,
                          std::uint64_t seed);

// Paired blocks: a and b were sampled in alternating blocks (a's frames of block k and b's were
// drawn in the same round), `a_block[i]` naming the block of a[i], ascending, and likewise
// for b. Returns, for every block both have, median(b's frames in it) / median(a's), in block
// order. A slow drift of the machine moves both medians of a block alike and cancels here,
// which it does not in the ratio of the overall medians.
std::vector<double> pairedBlockRatios(std::span<const double> a, std::span<const int> a_block,
                                      std::span<const double> b, std::span<const int> b_block);

// The distribution-free interval of the median from order statistics (normal approximation
// of the binomial): O(n), cheap enough to decide when to stop sampling; the bootstrap gives the
// reported interval.
Interval medianCiOrderStatistics(std::span<const double> samples, double z = 1.96);

// pyperf's warm-up test, split-half form: the medians of the first and second halves of the
// last `window` samples differ by less than `tolerance` (relative). False with fewer samples,
// or a window under 2 (a window of 2 compares the last two samples).
bool splitHalfStable(std::span<const double> samples, int window, double tolerance);

}  // namespace texbench
