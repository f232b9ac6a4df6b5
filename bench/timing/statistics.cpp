#include "timing/statistics.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>
#include <vector>

namespace texbench {
namespace {

void requireSamples(std::span<const double> s, std::size_t n, const char* what) {
  if (s.size() < n)
    throw std::invalid_argument(std::string(what) + " needs at least " + std::to_string(n) + " samples");
}

std::vector<double> sorted(std::span<const double> s) {
  std::vector<double> v(s.begin(), s.end());
  std::sort(v.begin(), v.end());
  return v;
}

double percentileOfSorted(const std::vector<double>& v, double p) {
  const double rank = std::clamp(p, 0.0, 100.0) / 100.0 * static_cast<double>(v.size() - 1);
  const auto lo = static_cast<std::size_t>(std::floor(rank));
  const std::size_t hi = std::min(lo + 1, v.size() - 1);
  return v[lo] + (v[hi] - v[lo]) * (rank - static_cast<double>(lo));
}

// Median of a scratch vector, reordering it (nth_element): the bootstrap's inner loop.
double medianInPlace(std::vector<double>& v) {
  const std::size_t mid = v.size() / 2;
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(mid), v.end());
  const double upper = v[mid];
  if (v.size() % 2 == 1) return upper;
  return (*std::max_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(mid)) + upper) / 2.0;
}

void resample(std::span<const double> from, std::vector<double>& into, SplitMix64& rng) {
  into.resize(from.size());
  for (double& x : into) x = from[rng.below(from.size())];
}

Interval quantiles(std::vector<double>& stats, double level) {
  std::sort(stats.begin(), stats.end());
  return {percentileOfSorted(stats, (1 - level) / 2 * 100), percentileOfSorted(stats, (1 + level) / 2 * 100)};
}

}  // namespace

double median(std::span<const double> samples) {
  requireSamples(samples, 1, "median");
  std::vector<double> v(samples.begin(), samples.end());
  return medianInPlace(v);
}

LineFit fitLine(std::span<const double> x, std::span<const double> y) {
  if (x.size() != y.size()) throw std::invalid_argument("fitLine: x and y differ in length");
  if (x.size() < 2) throw std::invalid_argument("fitLine needs at least 2 points");
  const double mx = mean(x), my = mean(y);
  double sxx = 0, sxy = 0, syy = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    sxx += (x[i] - mx) * (x[i] - mx);
    sxy += (x[i] - mx) * (y[i] - my);
    syy += (y[i] - my) * (y[i] - my);
  }
  if (sxx == 0) throw std::invalid_argument("fitLine: every x is the same");
  LineFit f;
  f.slope = sxy / sxx;
  f.intercept = my - f.slope * mx;
  // Residual sum of squares of the least-squares line: syy - slope * sxy.
  f.r2 = syy > 0 ? 1.0 - std::max(0.0, syy - f.slope * sxy) / syy : 1.0;
  return f;
}

double kendallTauB(std::span<const double> x, std::span<const double> y) {
  if (x.size() != y.size()) throw std::invalid_argument("kendallTauB needs two samples of one length");
  requireSamples(x, 2, "kendallTauB");
  double concordant = 0, discordant = 0, ties_x = 0, ties_y = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    for (std::size_t j = i + 1; j < x.size(); ++j) {
      const double dx = x[i] - x[j], dy = y[i] - y[j];
      if (dx == 0) ties_x += 1;
      if (dy == 0) ties_y += 1;
      if (dx == 0 || dy == 0) continue;
      (dx * dy > 0 ? concordant : discordant) += 1;
    }
  }
  const double n = static_cast<double>(x.size()), pairs = n * (n - 1) / 2;
  const double denominator = std::sqrt((pairs - ties_x) * (pairs - ties_y));
  return denominator > 0 ? (concordant - discordant) / denominator : std::nan("");
}

double mean(std::span<const double> samples) {
  requireSamples(samples, 1, "mean");
  return std::accumulate(samples.begin(), samples.end(), 0.0) / static_cast<double>(samples.size());
}

double minimum(std::span<const double> samples) {
  requireSamples(samples, 1, "minimum");
  return *std::min_element(samples.begin(), samples.end());
}

double stddev(std::span<const double> samples) {
  requireSamples(samples, 2, "stddev");
  const double m = mean(samples);
  double sq = 0;
  for (double x : samples) sq += (x - m) * (x - m);
  return std::sqrt(sq / static_cast<double>(samples.size() - 1));
}

double cv(std::span<const double> samples) {
  const double m = mean(samples);
  return m != 0 ? stddev(samples) / m : 0.0;
}

double percentile(std::span<const double> samples, double p) {
  requireSamples(samples, 1, "percentile");
  return percentileOfSorted(sorted(samples), p);
}

double mad(std::span<const double> samples) {
  const double m = median(samples);
  std::vector<double> dev;
  dev.reserve(samples.size());
  for (double x : samples) dev.push_back(std::abs(x - m));
  return medianInPlace(dev);
}

Outliers tukeyOutliers(std::span<const double> samples) {
  requireSamples(samples, 1, "tukeyOutliers");
  const std::vector<double> v = sorted(samples);
  const double q1 = percentileOfSorted(v, 25), q3 = percentileOfSorted(v, 75), iqr = q3 - q1;
  Outliers o;
  for (double x : v) {
    if (x < q1 - 3 * iqr)
      ++o.low_extreme;
    else if (x < q1 - 1.5 * iqr)
      ++o.low_mild;
    else if (x > q3 + 3 * iqr)
      ++o.high_extreme;
    else if (x > q3 + 1.5 * iqr)
      ++o.high_mild;
  }
  return o;
}

std::uint64_t SplitMix64::next() {
  std::uint64_t z = (state_ += 0x9E3779B97F4A7C15ull);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

std::size_t SplitMix64::below(std::size_t n) {
  // The top 53 bits as a double in [0, 1): portable, and unbiased enough for resampling
  // (n is at most millions: bias below 2^-30).
  const double unit = static_cast<double>(next() >> 11) * 0x1.0p-53;
  return std::min(n - 1, static_cast<std::size_t>(unit * static_cast<double>(n)));
}

Interval bootstrapMedianCi(std::span<const double> samples, double level, int resamples, std::uint64_t seed) {
  requireSamples(samples, 1, "bootstrapMedianCi");
  SplitMix64 rng(seed);
  std::vector<double> scratch, medians;
  medians.reserve(static_cast<std::size_t>(resamples));
  for (int i = 0; i < resamples; ++i) {
    resample(samples, scratch, rng);
    medians.push_back(medianInPlace(scratch));
  }
  return quantiles(medians, level);
}

Interval bootstrapRatioCi(std::span<const double> a, std::span<const double> b, double level, int resamples,
                          std::uint64_t seed) {
  requireSamples(a, 1, "bootstrapRatioCi");
  requireSamples(b, 1, "bootstrapRatioCi");
  SplitMix64 rng(seed);
  std::vector<double> sa, sb, ratios;
  ratios.reserve(static_cast<std::size_t>(resamples));
  for (int i = 0; i < resamples; ++i) {
    resample(a, sa, rng);
    resample(b, sb, rng);
    const double ma = medianInPlace(sa);
    ratios.push_back(ma != 0 ? medianInPlace(sb) / ma : 0.0);
  }
  return quantiles(ratios, level);
}

namespace {

void requireClusters(const std::vector<std::span<const double>>& c, const char* what) {
  if (c.empty()) throw std::invalid_argument(std::string(what) + " needs at least one cluster");
  for (const auto& s : c) requireSamples(s, 1, what);
}

// One two-level resample into `pool`: cluster picks[k], then its frames with replacement.
void resampleClusters(const std::vector<std::span<const double>>& clusters, const std::vector<std::size_t>& picks,
                      std::vector<double>& pool, SplitMix64& rng) {
  pool.clear();
  for (std::size_t k : picks) {
    const std::span<const double> c = clusters[k];
    for (std::size_t i = 0; i < c.size(); ++i) pool.push_back(c[rng.below(c.size())]);
  }
}

void pickClusters(std::size_t n, std::vector<std::size_t>& picks, SplitMix64& rng) {
  picks.resize(n);
  for (std::size_t& k : picks) k = n == 1 ? 0 : rng.below(n);
}

}  // namespace

std::vector<double> clusteredMedianReplicates(const std::vector<std::span<const double>>& clusters,
                                              int resamples, std::uint64_t seed) {
  requireClusters(clusters, "clusteredMedianReplicates");
  SplitMix64 rng(seed);
  std::vector<std::size_t> picks;
  std::vector<double> pool, medians;
  medians.reserve(static_cast<std::size_t>(resamples));
  for (int i = 0; i < resamples; ++i) {
    pickClusters(clusters.size(), picks, rng);
    resampleClusters(clusters, picks, pool, rng);
    medians.push_back(medianInPlace(pool));
  }
  return medians;
}

Interval percentileInterval(std::vector<double>& replicates, double level) {
  if (replicates.empty()) throw std::invalid_argument("percentileInterval needs replicates");
  return quantiles(replicates, level);
}

Interval clusteredMedianCi(const std::vector<std::span<const double>>& clusters, double level, int resamples,
                           std::uint64_t seed) {
  std::vector<double> medians = clusteredMedianReplicates(clusters, resamples, seed);
  return quantiles(medians, level);
}

Interval nestedMedianCi(const std::vector<std::vector<std::span<const double>>>& launches, double level,
                        int resamples, std::uint64_t seed) {
  if (launches.empty()) throw std::invalid_argument("nestedMedianCi needs launches");
  for (const auto& l : launches) requireClusters(l, "nestedMedianCi");
  SplitMix64 rng(seed);
  std::vector<std::size_t> launch_picks, block_picks;
  std::vector<double> pool, part, medians;
  medians.reserve(static_cast<std::size_t>(resamples));
  for (int i = 0; i < resamples; ++i) {
    pickClusters(launches.size(), launch_picks, rng);
    pool.clear();
    for (std::size_t l : launch_picks) {
      pickClusters(launches[l].size(), block_picks, rng);
      resampleClusters(launches[l], block_picks, part, rng);
      pool.insert(pool.end(), part.begin(), part.end());
    }
    medians.push_back(medianInPlace(pool));
  }
  return quantiles(medians, level);
}

Interval clusteredRatioCi(const std::vector<std::span<const double>>& a,
                          const std::vector<std::span<const double>>& b, double level, int resamples,
                          std::uint64_t seed) {
  requireClusters(a, "clusteredRatioCi");
  requireClusters(b, "clusteredRatioCi");
  if (a.size() != b.size()) throw std::invalid_argument("clusteredRatioCi needs paired clusters");
  SplitMix64 rng(seed);
  std::vector<std::size_t> picks;
  std::vector<double> pa, pb, ratios;
  ratios.reserve(static_cast<std::size_t>(resamples));
  for (int i = 0; i < resamples; ++i) {
    pickClusters(a.size(), picks, rng);
    resampleClusters(a, picks, pa, rng);
    resampleClusters(b, picks, pb, rng);
    const double ma = medianInPlace(pa);
    ratios.push_back(ma != 0 ? medianInPlace(pb) / ma : 0.0);
  }
  return quantiles(ratios, level);
}

std::vector<double> pairedBlockRatios(std::span<const double> a, std::span<const int> a_block,
                                      std::span<const double> b, std::span<const int> b_block) {
  if (a.size() != a_block.size() || b.size() != b_block.size())
    throw std::invalid_argument("pairedBlockRatios needs a block for every sample");
  std::vector<double> out, block_a, block_b;
  std::size_t i = 0, j = 0;
  while (i < a.size() && j < b.size()) {
    if (a_block[i] < b_block[j]) {
      ++i;
    } else if (b_block[j] < a_block[i]) {
      ++j;
    } else {
      const int k = a_block[i];
      block_a.clear();
      block_b.clear();
      for (; i < a.size() && a_block[i] == k; ++i) block_a.push_back(a[i]);
      for (; j < b.size() && b_block[j] == k; ++j) block_b.push_back(b[j]);
      const double ma = medianInPlace(block_a);
      if (ma > 0) out.push_back(medianInPlace(block_b) / ma);
    }
  }
  return out;
}

Interval medianCiOrderStatistics(std::span<const double> samples, double z) {
  requireSamples(samples, 1, "medianCiOrderStatistics");
  std::vector<double> v(samples.begin(), samples.end());
  const double n = static_cast<double>(v.size());
  const double half = z * std::sqrt(n) / 2.0;
  const auto lo = static_cast<std::size_t>(std::clamp(std::floor(n / 2.0 - half), 0.0, n - 1));
  const auto hi = static_cast<std::size_t>(std::clamp(std::ceil(n / 2.0 + half), 0.0, n - 1));
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(lo), v.end());
  const double low = v[lo];
  std::nth_element(v.begin() + static_cast<std::ptrdiff_t>(lo), v.begin() + static_cast<std::ptrdiff_t>(hi),
                   v.end());
  return {low, v[hi]};
}

bool splitHalfStable(std::span<const double> samples, int window, double tolerance) {
  if (window < 2 || samples.size() < static_cast<std::size_t>(window)) return false;
  const auto last = samples.subspan(samples.size() - static_cast<std::size_t>(window));
  const std::size_t half = last.size() / 2;
  const double first = median(last.first(half)), second = median(last.subspan(half));
  const double base = std::max(std::abs(first), 1e-12);
  return std::abs(second - first) / base < tolerance;
}

}  // namespace texbench
