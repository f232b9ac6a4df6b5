#include "suite/summary.hpp"

#include <algorithm>
#include <string>

#include "timing/statistics.hpp"

namespace texbench {

std::string_view statusName(Status s) {
  switch (s) {
    case Status::failed: return "failed";
    case Status::skipped: return "skipped";
    case Status::ok: break;
  }
  return "ok";
}

std::optional<Status> parseStatus(std::string_view text) {
  for (const Status s : {Status::ok, Status::failed, Status::skipped})
    if (statusName(s) == text) return s;
  return std::nullopt;
}
bool reportsGpu(const ConfigResult& r) {
  return r.timing_source == "gpu-query";
}

namespace {

constexpr int kResamples = 2000;

int repetitionOf(const ConfigResult& r, std::size_t i) {
  return i < r.repetition.size() ? r.repetition[i] : 0;
}

}  // namespace

std::vector<std::vector<std::span<const double>>> roundBlocks(const RepetitionSplit& split) {
  std::vector<std::vector<std::span<const double>>> out;
  for (std::size_t k = 0; k < split.spans.size(); ++k) {
    const std::span<const double> x = split.spans[k];
    const std::span<const int> r = split.rounds[k];
    std::vector<std::span<const double>> blocks;
    std::size_t begin = 0;
    for (std::size_t i = 1; i <= x.size(); ++i)
      if (i == x.size() || r[i] != r[begin]) {
        blocks.push_back(x.subspan(begin, i - begin));
        begin = i;
      }
    if (!blocks.empty()) out.push_back(std::move(blocks));
  }
  return out;
}

RepetitionSplit splitByRepetition(const ConfigResult& r) {
  RepetitionSplit out;
  const bool gpu = reportsGpu(r);
  out.values.reserve(r.cpu_ms.size());
  std::vector<std::size_t> starts;
  int current = -1;
  for (std::size_t i = 0; i < r.cpu_ms.size(); ++i) {
    if (const int rep = repetitionOf(r, i); rep != current) {
      current = rep;
      starts.push_back(out.values.size());
    }
    out.values.push_back(gpu ? r.gpu_ms[i] : r.cpu_ms[i]);
  }
  starts.push_back(out.values.size());
  const bool rounds = !r.round.empty() && r.round.size() == r.cpu_ms.size();
  if (rounds) out.round_values = r.round;
  for (std::size_t k = 0; k + 1 < starts.size(); ++k) {
    out.spans.emplace_back(out.values.data() + starts[k], starts[k + 1] - starts[k]);
    out.rounds.push_back(rounds ? std::span<const int>(out.round_values.data() + starts[k], starts[k + 1] - starts[k])
                                : std::span<const int>());
  }
  return out;
}

void summarise(ConfigResult& r, std::uint64_t seed) {
  if (r.cpu_ms.empty()) return;
  r.gpu_ms.resize(r.cpu_ms.size(), -1);
  std::vector<double> gpu;
  for (double g : r.gpu_ms)
    if (g >= 0) gpu.push_back(g);
  r.cpu_median_ms = median(r.cpu_ms);
  r.gpu_median_ms = gpu.empty() ? -1 : median(gpu);
  // GPU time is reported only when every frame has it; else the wall clock, said so.
  if (reportsGpu(r) && gpu.size() != r.cpu_ms.size()) r.timing_source = "cpu-wall";
  const RepetitionSplit split = splitByRepetition(r);
  const std::vector<double>& x = split.values;
  r.median_ms = median(x);
  r.mean_ms = mean(x);
  r.min_ms = minimum(x);
  r.p5_ms = percentile(x, 5);
  r.p95_ms = percentile(x, 95);
  r.p99_ms = percentile(x, 99);
  r.stddev_ms = x.size() > 1 ? stddev(x) : 0;
  r.cv = x.size() > 1 ? cv(x) : 0;
  r.mad_ms = mad(x);
  r.outliers = tukeyOutliers(x).total();
  r.repetitions = static_cast<int>(split.spans.size());
  std::vector<double> rep_medians;
  for (const auto& s : split.spans) rep_medians.push_back(median(s));
  r.repetition_cv = rep_medians.size() > 1 ? cv(rep_medians) : 0;
  // Resampled where the variation is: launches, then rounds (a round's frames share the
  // machine's moment), then frames; frames alone only where no round is known.
  const Interval ci = !split.round_values.empty() ? nestedMedianCi(roundBlocks(split), 0.95, kResamples, seed)
                      : split.spans.size() > 1    ? clusteredMedianCi(split.spans, 0.95, kResamples, seed)
                                                  : bootstrapMedianCi(x, 0.95, kResamples, seed);
  r.ci_low_ms = ci.low;
  r.ci_high_ms = ci.high;
}

std::vector<std::vector<double>> roundRatios(const ConfigResult& base, const ConfigResult& r) {
  std::vector<std::vector<double>> out;
  const RepetitionSplit a = splitByRepetition(base), b = splitByRepetition(r);
  if (a.round_values.empty() || b.round_values.empty()) return out;
  // A group's members come from the same launches: repetition k of one is repetition k of the other.
  for (std::size_t k = 0; k < a.spans.size() && k < b.spans.size(); ++k) {
    auto ratios = pairedBlockRatios(a.spans[k], a.rounds[k], b.spans[k], b.rounds[k]);
    if (!ratios.empty()) out.push_back(std::move(ratios));
  }
  return out;
}

void pairRatios(std::vector<ConfigResult>& group, std::uint64_t seed) {
  if (group.size() < 2 || group.front().spec.group < 0) return;
  const ConfigResult& base = group.front();
  if (base.status != Status::ok || base.median_ms <= 0) return;
  const RepetitionSplit a = splitByRepetition(base);
  for (ConfigResult& r : group) {
    if (r.status != Status::ok || r.cpu_ms.empty()) continue;
    if (&r == &base) {
      r.ratio = r.ratio_ci_low = r.ratio_ci_high = 1;
      continue;
    }
    const auto rounds = roundRatios(base, r);
    if (!rounds.empty()) {
      // Paired round by round; with repetitions, launches resampled first.
      const std::vector<std::span<const double>> clusters(rounds.begin(), rounds.end());
      std::vector<double> all;
      for (const auto& c : rounds) all.insert(all.end(), c.begin(), c.end());
      r.ratio = median(all);
      const Interval ci = clusteredMedianCi(clusters, 0.95, kResamples, seed);
      r.ratio_ci_low = ci.low;
      r.ratio_ci_high = ci.high;
      continue;
    }
    // Samples without rounds (measured apart): the ratio of medians, resampled independently.
    const RepetitionSplit b = splitByRepetition(r);
    r.ratio = r.median_ms / base.median_ms;
    const Interval ci = a.spans.size() > 1 && a.spans.size() == b.spans.size()
                            ? clusteredRatioCi(a.spans, b.spans, 0.95, kResamples, seed)
                            : bootstrapRatioCi(a.values, b.values, 0.95, kResamples, seed);
    r.ratio_ci_low = ci.low;
    r.ratio_ci_high = ci.high;
  }
}

ConfigResult combineRepetitions(std::vector<ConfigResult> launches, std::uint64_t seed) {
  ConfigResult out = launches.front();
  out.cpu_ms.clear();
  out.gpu_ms.clear();
  out.repetition.clear();
  out.round.clear();
  std::vector<double> compile;
  int skipped = 0;
  for (std::size_t k = 0; k < launches.size(); ++k) {
    const ConfigResult& l = launches[k];
    if (l.status == Status::failed && out.status != Status::failed) {
      out.status = Status::failed;
      out.error = "repetition " + std::to_string(k + 1) + ": " + l.error;
    }
    skipped += l.status == Status::skipped ? 1 : 0;
    if (l.compile_ms > 0) compile.push_back(l.compile_ms);
    if (l.status != Status::ok) continue;
    out.load_avg = std::max(out.load_avg, l.load_avg);  // the busiest launch's
    out.other_cpu = std::max(out.other_cpu, l.other_cpu);
    out.other_cpu_own = std::max(out.other_cpu_own, l.other_cpu_own);
    if (k > 0) out.rounds_dropped += l.rounds_dropped;
    if (k > 0 && l.rounds_disturbed >= 0) out.rounds_disturbed = std::max(out.rounds_disturbed, 0) + l.rounds_disturbed;
    out.cpu_ms.insert(out.cpu_ms.end(), l.cpu_ms.begin(), l.cpu_ms.end());
    for (std::size_t i = 0; i < l.cpu_ms.size(); ++i) out.gpu_ms.push_back(i < l.gpu_ms.size() ? l.gpu_ms[i] : -1);
    out.repetition.insert(out.repetition.end(), l.cpu_ms.size(), static_cast<int>(k));
    if (l.round.size() == l.cpu_ms.size()) out.round.insert(out.round.end(), l.round.begin(), l.round.end());
    // A frame that differs between launches of the same config is a bug worth seeing.
    if (out.status == Status::ok && l.image_hash != out.image_hash) {
      out.status = Status::failed;
      out.error = "repetition " + std::to_string(k + 1) + " drew a different image (hash " + l.image_hash +
                  " against " + out.image_hash + ")";
    }
  }
  if (skipped == static_cast<int>(launches.size())) out.status = Status::skipped;
  if (out.round.size() != out.cpu_ms.size()) out.round.clear();  // some launch had none
  if (!compile.empty()) out.compile_ms = median(compile);
  out.ratio = out.ratio_ci_low = out.ratio_ci_high = 0;
  if (out.status == Status::ok) summarise(out, seed);
  return out;
}

}  // namespace texbench
