#pragma once
// The regression gate's decision rule, pure: samples in, a ratio with its interval, a p-value
// and a verdict out. `texbench compare` feeds it run directories; the tests feed it seeded
// synthetic samples with known shifts and measure its false-alarm rate and power.
#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace texbench {

// The threshold of a gate on pairs of launches from one `texbench ab` (its --threshold, and
// compare's default for such runs: ab records the one its pairs were spent on). Runs made apart
// keep GateSettings' 5%: their intervals are wider than any change of this size.
inline constexpr double kDefaultPairThreshold = 0.01;

struct GateSettings {
  double threshold = 0.05;  // a change smaller than this fraction is no change
  double alpha = 0.05;      // false discovery rate over the configs compared (Benjamini-Hochberg)
  double level = 0.95;      // the reported interval
  int resamples = 2000;
  std::uint64_t seed = 1;
};

// One config's samples in one run: one cluster per repetition (separate launches), or one.
using Clusters = std::vector<std::span<const double>>;

// What a ratio's interval resamples: the frames of one launch, whole launches (repetitions of
// a run), or pairs of launches (texbench ab). `mixed` names a comparison whose configs had
// different units, never one estimate.
enum class SamplingUnit { frames, repetitions, pairs, mixed };
std::string_view unitName(SamplingUnit u);  // "frames", "repetitions", "pairs", "mixed"

struct RatioEstimate {
  double ratio = 1;              // median(current) / median(base), normalised if asked
  double low = 1, high = 1;      // percentile-bootstrap interval at settings.level
  double p_slower = 1;           // one-sided p-value of "current is slower" (ratio > 1)
  double p_faster = 1;           // and of "current is faster"
  SamplingUnit unit = SamplingUnit::frames;
  int pairs = 0;                 // how many, when paired
  double log_se = 0;             // standard error of log(ratio): bootstrap's, or the pairs'
};

// Between-run spread. Frames of one process, even repetitions of one run, cannot show how much
// a config's median moves between runs made at different times; the scatter of the log ratios
// across all configs compared can. tau^2 = max(0, (1.4826 MAD)^2 - median(se^2)) over the
// configs' log ratios (a robust random-effects estimate; MAD about the median, so a change
// that moves every config alike is not absorbed into it). 0 with fewer than
// kMinConfigsForSpread configs: too few to tell a spread from a change.
inline constexpr std::size_t kMinConfigsForSpread = 8;
double betweenRunSpread(std::span<const RatioEstimate> estimates);

// The drift allowance: what stands in for the spread when the evidence cannot show it (single
// launches, too few configs to estimate it, no reference config). A config's median moving
// with coefficient of variation `cv` between runs made apart moves the log ratio of two such
// runs by sqrt(2) log(1 + cv) (one standard deviation). texbench's own figure here is
// kDriftCv: config medians varied 6.8% between runs (median CV over five runs, docs/gate.md).
inline constexpr double kDriftCv = 0.068;
double driftAllowance(double cv);

// The estimate with the spread added to its uncertainty: the interval becomes
// exp(log r +- z sqrt(se^2 + tau^2)) and the p-values follow. Unchanged when tau is 0.
RatioEstimate withSpread(const RatioEstimate& e, double tau, double level);

// Bootstraps each run's median independently (the runs were measured apart): two-level over
// repetitions when both runs have two or more, else over frames. With a reference config
// (`--normalize-to`), each replicate is divided by the reference's replicate ratio, so drift of
// the machine between the runs, which moves the reference too, cancels. The p-values come from
// the bootstrap standard error of the log ratio (a z-test), so they stay meaningful below
// 1/resamples, which the correction over hundreds of configs needs.
RatioEstimate estimateRatio(const Clusters& base, const Clusters& current, const Clusters* ref_base,
                            const Clusters* ref_current, const GateSettings& settings, std::uint64_t seed);

// Runs measured together by `texbench ab`: repetition r of each side was a pair of launches
// that ran at the same time taking turns, a block of frames each (core/turns.hpp), so round k
// of one side was drawn within a turn of round k of the other. A pair's log ratio d_r is the
// median over the rounds both drew of log(median of current's frames in round k / median of
// base's), free of the machine's changes slower than a turn (less the reference config's, with
// --normalize-to); without rounds, the log ratio of the launches' medians. The pairs are
// independent samples of what frames cannot show: launch-to-launch variation. A shared machine
// still catches a few pairs unevenly, so the centre is a 20% trimmed mean of the d_r and the
// interval Yuen's: t with h - 1 degrees of freedom (h pairs left after trimming) times the
// winsorised standard error. Below kMinPairsToTrim pairs nothing is trimmed (Student's paired t
// with n - 1 degrees of freedom): trimming one of five pairs each side left Yuen's t 2 degrees
// of freedom, whose 95% quantile (4.30 against 2.78 untrimmed) kept a 4.4% slowdown of pom,
// [1.025, 1.064] over 5 pairs, from passing the correction over 14 configs (docs/gate.md, "The
// verdicts"). The ratio is exp(centre); the p-values are the same test's.
inline constexpr std::size_t kMinPairsToTrim = 8;
struct PairedInterval {
  double centre = 0;  // trimmed mean of the log ratios
  double half = 0;    // half-width at the level asked, log scale
  double se = 0;      // the winsorised standard error of the centre
  double df = 1;      // degrees of freedom
};
PairedInterval pairedInterval(std::span<const double> log_ratios, double level);

// How one `texbench ab` measured its pairs, as its meta.json says (`ab.schedule`, `ab.stopping`).
struct PairDesign {
  // --duet: the two sides drew at the same time, each pinned to a CPU of its own, swapped pair
  // by pair (pair r's base on the first CPU where r is even, on the second where odd). A CPU's
  // own speed differs from the other's by up to 2% here, which falls on d_r with alternating
  // sign: it is taken out of the pairs before their interval (pairedInterval below).
  bool cpu_swapped = false;
  // The pair counts at which ab judged the configs and let those whose verdict was settled stop
  // (gate/sequential.hpp): a config's last look is one of `looks`, so each one-sided p-value is
  // multiplied by `looks` (Bonferroni over the looks: under no change, the chance that any look
  // gives p <= u / looks is at most u, however the stopping chose among them) and the interval is
  // taken at 1 - (1 - level) / looks. 1: the pairs were a fixed number, or stopped on the
  // interval's width, which does not depend on the ratio.
  int looks = 1;
};

// pairedInterval for --duet's pairs, whose CPU order alternates (even and odd positions): the
// CPUs' difference, half the difference of the two orders' medians (c), is taken out of every
// pair (d_r - c at even r, d_r + c at odd r), then Yuen's interval as above over what is left,
// with one degree of freedom less for c. With fewer than 2 pairs in an order: pairedInterval.
PairedInterval pairedInterval(std::span<const double> log_ratios, double level, bool cpu_swapped);

// The estimate from the pairs' log ratios as `design` says (the interval at the level the looks
// leave, the p-values multiplied by the looks).
RatioEstimate pairedEstimate(std::span<const double> log_ratios, const PairDesign& design, double level);

// One launch's frames of the reported clock and each frame's round (empty: unknown).
struct LaunchFrames {
  std::span<const double> ms;
  std::span<const int> rounds;
};
using Launches = std::vector<LaunchFrames>;

// d for one pair of launches, as above.
double pairLogRatio(const LaunchFrames& base, const LaunchFrames& current);

// Pairs are matched by position; both sides need the same number (at least 2).
RatioEstimate estimatePairedRatio(const Launches& base, const Launches& current, const Launches* ref_base,
                                  const Launches* ref_current, double level, const PairDesign& design = {});

// Benjamini and Hochberg's step-up procedure: which of the hypotheses with these p-values are
// rejected with the false discovery rate held at q (the largest k with p_(k) <= k q / m, and
// every smaller p). Where nothing changed at all the false discovery rate is the family-wise
// rate, so a gate on unchanged code flags anything with probability at most q, as with Holm's
// procedure; where some configs did change, it stops demanding of each the p a single
// change would need among m (Holm's q / m), which the few pairs of a quick `ab` (t with 3 to 7
// degrees of freedom) seldom give a change of 5% (docs/gate.md, "The verdicts").
std::vector<bool> falseDiscoveryRejections(std::span<const double> p_values, double q);

// A change in either direction, one p-value a config: twice the smaller one-sided p, at most 1.
double twoSidedP(const RatioEstimate& e);

enum class Verdict { regressed, slower, improved, faster, unchanged, inconclusive, missing, added, image_changed, failed, skipped };
std::string_view verdictName(Verdict v);  // "regressed", "slower", ..., "new", "image-changed", "failed", "skipped"
// The verdict a name stands for (verdictName's inverse), or none.
std::optional<Verdict> verdictNamed(std::string_view name);

// `slower_rejected` / `faster_rejected`: the config's change is significant after the correction
// over the configs compared (falseDiscoveryRejections of twoSidedP), in that direction.
// regressed: the whole interval above 1 + threshold and "slower" rejected;
// improved: the whole interval below 1 - threshold and "faster" rejected;
// unchanged: the whole interval inside [1 - threshold/2, 1 + threshold/2] (half the band, so
//   that a change as large as the threshold is called unchanged only if its interval misses
//   the truth by half the threshold, not merely if it misses it: about 2.5% of the time);
// slower: the interval above 1, "slower" rejected, but reaching below 1 + threshold
//   (a real slowdown whose size the interval cannot put past the threshold); faster likewise;
// inconclusive: anything else: the interval holds 1 and reaches past half the band (not enough
//   evidence either way), or it excludes 1 but the correction over the configs compared does
//   not let the change through (one unchanged config in twenty does that by chance).
Verdict judge(const RatioEstimate& e, bool slower_rejected, bool faster_rejected, double threshold);

// One gate decision: every config's verdict with the correction over them all (a change in
// either direction one hypothesis a config, twoSidedP, falseDiscoveryRejections at alpha, the
// direction the ratio's), and which direction was let through (for verdictReason).
struct Judged {
  Verdict verdict = Verdict::inconclusive;
  bool slower = false, faster = false;
};
std::vector<Judged> judgeAll(std::span<const RatioEstimate> estimates, double alpha, double threshold);

// Why judge() said what it did, in a sentence a reader of the report can check against the
// interval: above all, for "inconclusive", whether the interval holds no change and a change
// alike or holds a change that the correction over the configs does not let through.
std::string verdictReason(const RatioEstimate& e, Verdict v, bool slower_rejected, bool faster_rejected,
                          double threshold);

}  // namespace texbench
