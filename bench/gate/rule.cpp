#include "gate/rule.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numeric>
#include <stdexcept>

#include "timing/distributions.hpp"
#include "timing/statistics.hpp"

namespace texbench {
namespace {

std::vector<double> replicates(const Clusters& c, bool by_repetition, int resamples, std::uint64_t seed) {
  if (by_repetition) return clusteredMedianReplicates(c, resamples, seed);
  // Frame level: the launches' frames as one sample.
  std::vector<double> pooled;
  for (const auto& s : c) pooled.insert(pooled.end(), s.begin(), s.end());
  const std::vector<std::span<const double>> one{std::span<const double>(pooled)};
  return clusteredMedianReplicates(one, resamples, seed);
}

double pooledMedian(const Clusters& c) {
  std::vector<double> pooled;
  for (const auto& s : c) pooled.insert(pooled.end(), s.begin(), s.end());
  return median(pooled);
}

}  // namespace

std::string_view unitName(SamplingUnit u) {
  switch (u) {
    case SamplingUnit::repetitions: return "repetitions";
    case SamplingUnit::pairs: return "pairs";
    case SamplingUnit::mixed: return "mixed";
    case SamplingUnit::frames: break;
  }
  return "frames";
}

RatioEstimate estimateRatio(const Clusters& base, const Clusters& current, const Clusters* ref_base,
                            const Clusters* ref_current, const GateSettings& s, std::uint64_t seed) {
  RatioEstimate e;
  // Repetitions are the unit only when both runs have several: one launch cannot show the
  // spread between launches, and mixing units would compare unlike intervals.
  bool by_repetition = base.size() >= 2 && current.size() >= 2;
  const bool normalise = ref_base && ref_current;
  if (normalise) by_repetition = by_repetition && ref_base->size() >= 2 && ref_current->size() >= 2;
  e.unit = by_repetition ? SamplingUnit::repetitions : SamplingUnit::frames;
  std::vector<double> b = replicates(base, by_repetition, s.resamples, seed);
  std::vector<double> c = replicates(current, by_repetition, s.resamples, seed ^ 0x5DEECE66Dull);
  e.ratio = pooledMedian(current) / pooledMedian(base);
  std::vector<double> logs(b.size());
  for (std::size_t i = 0; i < b.size(); ++i) logs[i] = std::log(c[i] / b[i]);
  if (normalise) {
    const std::vector<double> rb = replicates(*ref_base, by_repetition, s.resamples, seed ^ 0xB5ull);
    const std::vector<double> rc = replicates(*ref_current, by_repetition, s.resamples, seed ^ 0xC3ull);
    for (std::size_t i = 0; i < logs.size(); ++i) logs[i] -= std::log(rc[i] / rb[i]);
    e.ratio /= pooledMedian(*ref_current) / pooledMedian(*ref_base);
  }
  std::vector<double> ratios(logs.size());
  std::transform(logs.begin(), logs.end(), ratios.begin(), [](double l) { return std::exp(l); });
  const Interval ci = percentileInterval(ratios, s.level);
  e.low = ci.low;
  e.high = ci.high;
  const double m = std::accumulate(logs.begin(), logs.end(), 0.0) / static_cast<double>(logs.size());
  double sq = 0;
  for (double l : logs) sq += (l - m) * (l - m);
  const double se = std::sqrt(sq / static_cast<double>(logs.size() - 1));
  const double z = se > 0 ? std::log(e.ratio) / se : (e.ratio > 1 ? INFINITY : e.ratio < 1 ? -INFINITY : 0);
  e.p_slower = 1 - normalCdf(z);
  e.p_faster = normalCdf(z);
  e.log_se = se;
  return e;
}

double pairLogRatio(const LaunchFrames& base, const LaunchFrames& current) {
  if (base.rounds.size() == base.ms.size() && current.rounds.size() == current.ms.size() && !base.ms.empty()) {
    std::vector<double> r = pairedBlockRatios(base.ms, base.rounds, current.ms, current.rounds);
    if (r.size() >= 3) {
      for (double& x : r) x = std::log(x);
      return median(r);
    }
  }
  return std::log(median(current.ms) / median(base.ms));
}

namespace {

std::vector<double> pairLogRatios(const Launches& base, const Launches& current) {
  if (base.size() != current.size() || base.size() < 2)
    throw std::invalid_argument("paired runs need the same number of repetitions on both sides, at least 2");
  std::vector<double> d;
  for (std::size_t r = 0; r < base.size(); ++r) d.push_back(pairLogRatio(base[r], current[r]));
  return d;
}

// Yuen's interval over `d` (20% trimmed from kMinPairsToTrim values), `fitted` parameters taken
// out of them before (1: the mean; 2: the mean and --duet's CPU difference): the centre is the
// trimmed mean, with h values kept the standard error sqrt(SSW / (h (h - fitted))), SSW the
// winsorised sum of squares (with nothing trimmed and one parameter, sd / sqrt(n)), and h -
// fitted degrees of freedom.
PairedInterval yuenInterval(std::vector<double> d, double level, std::size_t fitted) {
  std::sort(d.begin(), d.end());
  const std::size_t n = d.size();
  const std::size_t g = n >= kMinPairsToTrim ? static_cast<std::size_t>(std::floor(0.2 * static_cast<double>(n))) : 0;
  const std::size_t h = n - 2 * g;
  PairedInterval out;
  for (std::size_t i = g; i < n - g; ++i) out.centre += d[i];
  out.centre /= static_cast<double>(h);
  // Winsorised: the g smallest set to the (g+1)-th, the g largest to the (n-g)-th.
  for (std::size_t i = 0; i < g; ++i) {
    d[i] = d[g];
    d[n - 1 - i] = d[n - 1 - g];
  }
  const double m = std::accumulate(d.begin(), d.end(), 0.0) / static_cast<double>(n);
  double ssw = 0;
  for (double x : d) ssw += (x - m) * (x - m);
  const double hd = static_cast<double>(h);
  out.df = hd - static_cast<double>(fitted);
  out.se = std::sqrt(ssw / (hd * out.df));
  out.half = studentTQuantile((1 + level) / 2, out.df) * out.se;
  return out;
}

}  // namespace

PairedInterval pairedInterval(std::span<const double> log_ratios, double level) {
  if (log_ratios.size() < 2) throw std::invalid_argument("a paired interval needs two pairs");
  return yuenInterval({log_ratios.begin(), log_ratios.end()}, level, 1);
}

PairedInterval pairedInterval(std::span<const double> log_ratios, double level, bool cpu_swapped) {
  if (!cpu_swapped || log_ratios.size() < 4) return pairedInterval(log_ratios, level);
  std::vector<double> order[2];
  for (std::size_t r = 0; r < log_ratios.size(); ++r) order[r % 2].push_back(log_ratios[r]);
  const double c = (median(order[0]) - median(order[1])) / 2;
  std::vector<double> left(log_ratios.begin(), log_ratios.end());
  for (std::size_t r = 0; r < left.size(); ++r) left[r] += r % 2 == 0 ? -c : c;
  return yuenInterval(std::move(left), level, 2);
}

RatioEstimate pairedEstimate(std::span<const double> d, const PairDesign& design, double level) {
  const double looks = std::max(1, design.looks);
  const PairedInterval p = pairedInterval(d, 1 - (1 - level) / looks, design.cpu_swapped);
  RatioEstimate e;
  e.unit = SamplingUnit::pairs;
  e.pairs = static_cast<int>(d.size());
  e.ratio = std::exp(p.centre);
  e.low = std::exp(p.centre - p.half);
  e.high = std::exp(p.centre + p.half);
  e.log_se = p.se;
  const double z = p.se > 0 ? p.centre / p.se : (p.centre > 0 ? INFINITY : p.centre < 0 ? -INFINITY : 0);
  e.p_slower = std::min(1.0, looks * (1 - studentTCdf(z, p.df)));
  e.p_faster = std::min(1.0, looks * studentTCdf(z, p.df));
  return e;
}

RatioEstimate estimatePairedRatio(const Launches& base, const Launches& current, const Launches* ref_base,
                                  const Launches* ref_current, double level, const PairDesign& design) {
  std::vector<double> d = pairLogRatios(base, current);
  if (ref_base && ref_current) {
    const std::vector<double> ref = pairLogRatios(*ref_base, *ref_current);
    if (ref.size() != d.size()) throw std::invalid_argument("the reference config has another number of pairs");
    for (std::size_t r = 0; r < d.size(); ++r) d[r] -= ref[r];
  }
  return pairedEstimate(d, design, level);
}

double betweenRunSpread(std::span<const RatioEstimate> estimates) {
  if (estimates.size() < kMinConfigsForSpread) return 0;
  std::vector<double> x, se2;
  for (const RatioEstimate& e : estimates) {
    x.push_back(std::log(e.ratio));
    se2.push_back(e.log_se * e.log_se);
  }
  const double m = median(x);
  std::vector<double> dev;
  for (double v : x) dev.push_back(std::abs(v - m));
  const double spread = 1.4826 * median(dev);
  return std::sqrt(std::max(0.0, spread * spread - median(se2)));
}

double driftAllowance(double cv) { return cv > 0 ? std::sqrt(2.0) * std::log1p(cv) : 0; }

RatioEstimate withSpread(const RatioEstimate& e, double tau, double level) {
  if (tau <= 0) return e;
  RatioEstimate out = e;
  const double se = std::sqrt(e.log_se * e.log_se + tau * tau);
  const double z = normalQuantile((1 + level) / 2);
  const double l = std::log(e.ratio);
  out.low = std::exp(l - z * se);
  out.high = std::exp(l + z * se);
  out.p_slower = 1 - normalCdf(l / se);
  out.p_faster = normalCdf(l / se);
  out.log_se = se;
  return out;
}

std::vector<bool> falseDiscoveryRejections(std::span<const double> p, double q) {
  std::vector<std::size_t> order(p.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return p[a] < p[b]; });
  const double m = static_cast<double>(p.size());
  std::size_t last = 0;  // how many smallest are rejected: the largest rank k that meets k q / m
  for (std::size_t k = 1; k <= order.size(); ++k)
    if (p[order[k - 1]] <= static_cast<double>(k) * q / m) last = k;
  std::vector<bool> rejected(p.size(), false);
  for (std::size_t k = 0; k < last; ++k) rejected[order[k]] = true;
  return rejected;
}

double twoSidedP(const RatioEstimate& e) { return std::min(1.0, 2 * std::min(e.p_slower, e.p_faster)); }

std::string_view verdictName(Verdict v) {
  switch (v) {
    case Verdict::regressed: return "regressed";
    case Verdict::slower: return "slower";
    case Verdict::improved: return "improved";
    case Verdict::faster: return "faster";
    case Verdict::unchanged: return "unchanged";
    case Verdict::inconclusive: return "inconclusive";
    case Verdict::missing: return "missing";
    case Verdict::added: return "new";
    case Verdict::image_changed: return "image-changed";
    case Verdict::failed: return "failed";
    case Verdict::skipped: return "skipped";
  }
  return "";
}

std::optional<Verdict> verdictNamed(std::string_view name) {
  for (Verdict v : {Verdict::regressed, Verdict::slower, Verdict::improved, Verdict::faster, Verdict::unchanged,
                    Verdict::inconclusive, Verdict::missing, Verdict::added, Verdict::image_changed, Verdict::failed,
                    Verdict::skipped})
    if (verdictName(v) == name) return v;
  return std::nullopt;
}

Verdict judge(const RatioEstimate& e, bool slower_rejected, bool faster_rejected, double threshold) {
  if (e.low > 1 + threshold && slower_rejected) return Verdict::regressed;
  if (e.high < 1 - threshold && faster_rejected) return Verdict::improved;
  // Inside half the band before "slower": a change too small to matter is no change, however
  // sure the interval is of it.
  if (e.low >= 1 - threshold / 2 && e.high <= 1 + threshold / 2) return Verdict::unchanged;
  if (e.low > 1 && slower_rejected) return Verdict::slower;
  if (e.high < 1 && faster_rejected) return Verdict::faster;
  return Verdict::inconclusive;
}

std::vector<Judged> judgeAll(std::span<const RatioEstimate> estimates, double alpha, double threshold) {
  std::vector<double> p;
  for (const RatioEstimate& e : estimates) p.push_back(twoSidedP(e));
  const std::vector<bool> changed = falseDiscoveryRejections(p, alpha);
  std::vector<Judged> out;
  for (std::size_t k = 0; k < estimates.size(); ++k) {
    Judged j;
    j.slower = changed[k] && estimates[k].ratio > 1;
    j.faster = changed[k] && estimates[k].ratio < 1;
    j.verdict = judge(estimates[k], j.slower, j.faster, threshold);
    out.push_back(j);
  }
  return out;
}

std::string verdictReason(const RatioEstimate& e, Verdict v, bool slower_rejected, bool faster_rejected,
                          double threshold) {
  char ci[64], up[16], down[16], half_up[16], half_down[16];
  std::snprintf(ci, sizeof ci, "the interval [%.3f, %.3f]", e.low, e.high);
  std::snprintf(up, sizeof up, "%.3f", 1 + threshold);
  std::snprintf(down, sizeof down, "%.3f", 1 - threshold);
  std::snprintf(half_up, sizeof half_up, "%.3f", 1 + threshold / 2);
  std::snprintf(half_down, sizeof half_down, "%.3f", 1 - threshold / 2);
  const std::string in = ci;
  switch (v) {
    case Verdict::regressed: return in + " lies above " + up + " and \"slower\" survives the correction";
    case Verdict::improved: return in + " lies below " + down + " and \"faster\" survives the correction";
    case Verdict::unchanged: return in + " lies within " + half_down + " to " + half_up;
    case Verdict::slower:
      return "a real slowdown of uncertain size: " + in + " lies above 1 (\"slower\" survives the correction) but "
             "reaches below " + up;
    case Verdict::faster:
      return "a real speed-up of uncertain size: " + in + " lies below 1 (\"faster\" survives the correction) but "
             "reaches above " + down;
    case Verdict::inconclusive: break;
    default: return "";
  }
  if (e.low > 1 + threshold && !slower_rejected)
    return in + " lies above " + up + ", but \"slower\" does not survive the correction over the configs compared";
  if (e.high < 1 - threshold && !faster_rejected)
    return in + " lies below " + down + ", but \"faster\" does not survive the correction over the configs compared";
  if (e.low > 1)
    return in + " lies above 1, but \"slower\" does not survive the correction over the configs compared";
  if (e.high < 1)
    return in + " lies below 1, but \"faster\" does not survive the correction over the configs compared";
  const bool past_up = e.high > 1 + threshold / 2, past_down = e.low < 1 - threshold / 2;
  return "too noisy to tell: " + in + " holds 1 and reaches past " +
         (past_up && past_down ? std::string(half_down) + " and " + half_up : past_up ? half_up : half_down);
}

}  // namespace texbench
