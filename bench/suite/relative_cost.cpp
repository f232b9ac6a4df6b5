#include "suite/relative_cost.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>
#include <span>
#include <utility>

#include "suite/summary.hpp"
#include "timing/statistics.hpp"

namespace texbench {
namespace {

constexpr int kRelativeResamples = 2000;
constexpr int kFitPasses = 50;
constexpr double kFitSettled = 1e-10;  // largest change of any log level between passes

// One config's blocks: (round index into the fit's rounds, log of the block's median), with the
// launch each came from.
struct Blocks {
  std::vector<std::size_t> round;
  std::vector<double> log_ms;
  std::vector<int> repetition;
};

bool measured(const ConfigResult& r) {
  return r.status == Status::ok && !r.cpu_ms.empty() && r.round.size() == r.cpu_ms.size();
}

// Every result's block medians, keyed by (repetition, round) into one ordered list of rounds.
std::vector<Blocks> collectBlocks(const std::vector<ConfigResult>& results, std::vector<RoundSpeed>& rounds) {
  std::map<std::pair<int, int>, std::vector<std::vector<double>>> per_round;  // key -> per result frames
  std::vector<std::map<std::pair<int, int>, std::vector<double>>> frames(results.size());
  std::map<std::pair<int, int>, std::size_t> index;
  for (std::size_t c = 0; c < results.size(); ++c) {
    if (!measured(results[c])) continue;
    const RepetitionSplit split = splitByRepetition(results[c]);
    for (std::size_t k = 0; k < split.spans.size(); ++k) {
      // A launch is its repetition number as the frames carry it (combineRepetitions numbers
      // them 0..R-1 in order, so span k is repetition k of every config alike).
      const int rep = static_cast<int>(k);
      for (std::size_t i = 0; i < split.spans[k].size(); ++i)
        frames[c][{rep, split.rounds[k][i]}].push_back(split.spans[k][i]);
    }
    for (const auto& [key, v] : frames[c]) index.emplace(key, 0);
  }
  rounds.clear();
  for (auto& [key, i] : index) {
    i = rounds.size();
    rounds.push_back({key.first, key.second, 0, 1});
  }
  std::vector<Blocks> out(results.size());
  for (std::size_t c = 0; c < results.size(); ++c) {
    for (auto& [key, v] : frames[c]) {
      const double m = median(v);
      if (!(m > 0)) continue;  // a zero-time block (a clock that read nothing) has no logarithm
      const std::size_t j = index.at(key);
      out[c].round.push_back(j);
      out[c].log_ms.push_back(std::log(m));
      out[c].repetition.push_back(key.first);
      ++rounds[j].configs;
    }
  }
  return out;
}

// The p-th percentile (0..100) of values weighted by their weights: the smallest value whose
// cumulative weight reaches p% of the total.
double weightedPercentile(std::vector<std::pair<double, double>> v, double p) {
  std::sort(v.begin(), v.end());
  double total = 0;
  for (const auto& [x, w] : v) total += w;
  double seen = 0;
  for (const auto& [x, w] : v) {
    seen += w;
    if (seen >= total * p / 100) return x;
  }
  return v.empty() ? 0.0 : v.back().first;
}

// The median of values weighted by their weights.
double weightedMedian(std::vector<std::pair<double, double>> v) { return weightedPercentile(std::move(v), 50); }

// Rounds joined by the configs they share: each group is levelled on its own median round.
std::vector<std::size_t> connectedRounds(const std::vector<Blocks>& blocks, std::size_t n) {
  std::vector<std::size_t> parent(n);
  std::iota(parent.begin(), parent.end(), 0);
  const auto find = [&](std::size_t x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  };
  for (const Blocks& b : blocks)
    for (std::size_t i = 1; i < b.round.size(); ++i) parent[find(b.round[i])] = find(b.round[0]);
  std::vector<std::size_t> out(n);
  for (std::size_t j = 0; j < n; ++j) out[j] = find(j);
  return out;
}

struct Fit {
  std::vector<double> a;  // per result, log level (NaN without blocks)
  std::vector<double> b;  // per round, log speed
};

Fit fit(const std::vector<Blocks>& blocks, std::size_t n_rounds, bool shared = true) {
  Fit f{std::vector<double>(blocks.size(), std::nan("")), std::vector<double>(n_rounds, 0.0)};
  if (!shared) {  // no moment in common: each config's level is its own, the speed stays 1
    for (std::size_t c = 0; c < blocks.size(); ++c)
      if (!blocks[c].round.empty()) f.a[c] = median(blocks[c].log_ms);
    return f;
  }
  const std::vector<std::size_t> group = connectedRounds(blocks, n_rounds);
  std::vector<double> scratch, sum(n_rounds), count(n_rounds);
  for (int pass = 0; pass < kFitPasses; ++pass) {
    double change = 0;
    for (std::size_t c = 0; c < blocks.size(); ++c) {
      if (blocks[c].round.empty()) continue;
      scratch.clear();
      for (std::size_t i = 0; i < blocks[c].round.size(); ++i)
        scratch.push_back(blocks[c].log_ms[i] - f.b[blocks[c].round[i]]);
      const double a = median(scratch);
      if (!std::isnan(f.a[c])) change = std::max(change, std::abs(a - f.a[c]));
      f.a[c] = a;
    }
    std::fill(sum.begin(), sum.end(), 0.0);
    std::fill(count.begin(), count.end(), 0.0);
    for (std::size_t c = 0; c < blocks.size(); ++c)
      for (std::size_t i = 0; i < blocks[c].round.size(); ++i) {
        sum[blocks[c].round[i]] += blocks[c].log_ms[i] - f.a[c];
        count[blocks[c].round[i]] += 1;
      }
    std::vector<double> b(n_rounds, 0.0);
    for (std::size_t j = 0; j < n_rounds; ++j) b[j] = count[j] > 0 ? sum[j] / count[j] : 0.0;
    // Centred on each group's median block (rounds weighted by the configs that drew in them):
    // 1 is the speed most blocks saw. A run's last rounds hold the few configs still sampling,
    // many short rounds, and a plain median of rounds would centre on them.
    std::map<std::size_t, std::vector<std::pair<double, double>>> by_group;
    for (std::size_t j = 0; j < n_rounds; ++j) by_group[group[j]].push_back({b[j], count[j]});
    std::map<std::size_t, double> centre;
    for (auto& [g, v] : by_group) centre[g] = weightedMedian(v);
    for (std::size_t j = 0; j < n_rounds; ++j) {
      b[j] -= centre[group[j]];
      change = std::max(change, std::abs(b[j] - f.b[j]));
    }
    f.b = std::move(b);
    if (pass > 0 && change < kFitSettled) break;
  }
  return f;
}

// exp of the median of v, with the interval a rerun's value falls in: the rounds resampled
// (launches first, then their rounds, where there are several: a launch's own level is
// variation a rerun sees), and the rerun's own resampling error added to this run's, as the
// difference of two independent replicates (so about sqrt(2) times a confidence interval's
// half-width: a rerun is as uncertain as this run).
void medianWithInterval(const std::vector<double>& v, const std::vector<int>& rep, std::uint64_t seed, double& mid,
                        double& low, double& high) {
  const double m = median(v);
  mid = std::exp(m);
  std::map<int, std::vector<double>> by_rep;
  for (std::size_t i = 0; i < v.size(); ++i) by_rep[rep[i]].push_back(v[i]);
  std::vector<std::span<const double>> clusters;
  for (const auto& [k, x] : by_rep) clusters.emplace_back(x);
  if (clusters.size() == 1) {
    // One launch: its rounds are the clusters (a block's value each), resampled as rounds.
    clusters.clear();
    for (const double& x : v) clusters.emplace_back(&x, 1);
  }
  const std::vector<double> r = clusteredMedianReplicates(clusters, kRelativeResamples, seed);
  std::vector<double> d(r.size());
  for (std::size_t i = 0; i < r.size(); ++i) d[i] = m + (r[i] - r[(i + r.size() / 2) % r.size()]);
  const Interval ci = percentileInterval(d, 0.95);
  low = std::exp(ci.low);
  high = std::exp(ci.high);
}

}  // namespace

RoundFit fitRounds(const std::vector<ConfigResult>& results) {
  RoundFit out;
  const std::vector<Blocks> blocks = collectBlocks(results, out.rounds);
  const Fit f = fit(blocks, out.rounds.size());
  for (std::size_t j = 0; j < out.rounds.size(); ++j) out.rounds[j].speed_index = std::exp(f.b[j]);
  out.level.assign(results.size(), -1);
  for (std::size_t c = 0; c < results.size(); ++c)
    if (!std::isnan(f.a[c])) out.level[c] = std::exp(f.a[c]);
  return out;
}

std::vector<RoundSpeed> relativeCosts(std::vector<ConfigResult>& results, int reference, std::uint64_t seed,
                                      bool shared_rounds) {
  for (ConfigResult& r : results) r.rel_cost = r.rel_ci_low = r.rel_ci_high = 0;
  std::vector<RoundSpeed> rounds;
  const std::vector<Blocks> blocks = collectBlocks(results, rounds);
  const Fit f = fit(blocks, rounds.size(), shared_rounds);
  for (std::size_t j = 0; j < rounds.size(); ++j) rounds[j].speed_index = std::exp(f.b[j]);

  const bool by_reference = reference >= 0 && static_cast<std::size_t>(reference) < results.size();
  std::vector<double> ref_log(rounds.size(), std::nan(""));
  if (by_reference) {
    const Blocks& rb = blocks[static_cast<std::size_t>(reference)];
    if (rb.round.empty()) return rounds;  // the reference was not measured: nothing to divide by
    for (std::size_t i = 0; i < rb.round.size(); ++i) ref_log[rb.round[i]] = rb.log_ms[i];
  }
  // Without a reference: the round's level in the fit, b(k), plus the mean of the configs'
  // levels, so that the run's relative costs have a geometric mean of 1. Where every config drew
  // in round k this is the round's geometric mean of the blocks up to one constant for the whole
  // run (the mean over configs of their medians of block / geometric mean, which the
  // normalisation takes out: a sanitizer build's noisy ten rounds put it at 8%).
  double mean_a = 0;
  int n = 0;
  for (double a : f.a)
    if (!std::isnan(a)) mean_a += a, ++n;
  mean_a = n > 0 ? mean_a / n : 0;

  std::vector<double> v;
  std::vector<int> rep;
  for (std::size_t c = 0; c < results.size(); ++c) {
    const Blocks& bc = blocks[c];
    if (bc.round.empty()) continue;
    v.clear();
    rep.clear();
    for (std::size_t i = 0; i < bc.round.size(); ++i) {
      const std::size_t j = bc.round[i];
      const double denominator = !shared_rounds ? (by_reference ? f.a[static_cast<std::size_t>(reference)] : mean_a)
                                 : by_reference ? ref_log[j]
                                                : f.b[j] + mean_a;
      if (std::isnan(denominator)) continue;  // the reference did not draw in this round
      v.push_back(bc.log_ms[i] - denominator);
      rep.push_back(bc.repetition[i]);
    }
    if (v.empty()) continue;
    ConfigResult& r = results[c];
    medianWithInterval(v, rep, seed, r.rel_cost, r.rel_ci_low, r.rel_ci_high);
  }
  if (!shared_rounds) rounds.clear();
  return rounds;
}

SpeedSummary summariseSpeed(const std::vector<RoundSpeed>& rounds) {
  SpeedSummary s;
  if (rounds.empty()) return s;
  std::vector<double> x;
  std::vector<std::pair<double, double>> weighted;
  for (const RoundSpeed& r : rounds) {
    x.push_back(r.speed_index);
    weighted.push_back({r.speed_index, static_cast<double>(std::max(r.configs, 1))});
  }
  s.rounds = static_cast<int>(x.size());
  s.min = minimum(x);
  s.max = *std::max_element(x.begin(), x.end());
  s.p5 = weightedPercentile(weighted, 5);
  s.p95 = weightedPercentile(weighted, 95);
  s.spread = s.p5 > 0 ? s.p95 / s.p5 - 1 : 0;
  return s;
}

}  // namespace texbench
