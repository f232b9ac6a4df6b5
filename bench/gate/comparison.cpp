#include "gate/comparison.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/errors.hpp"

namespace texbench {
namespace {

std::string metaText(const nlohmann::ordered_json& meta, const char* key) {
  if (!meta.contains(key)) return "";
  const auto& v = meta[key];
  return v.is_string() ? v.get<std::string>() : v.dump();
}

// The result of `name` in a run's index, or null.
const ConfigResult* find(const std::map<std::string, const ConfigResult*>& index, const std::string& name) {
  const auto it = index.find(name);
  return it == index.end() ? nullptr : it->second;
}

// The id `texbench ab` gives both of its run directories, or "".
std::string pairId(const RunData& run) {
  if (!run.meta.contains("ab") || !run.meta["ab"].is_object()) return "";
  const auto& ab = run.meta["ab"];
  return ab.contains("pair_id") && ab["pair_id"].is_string() ? ab["pair_id"].get<std::string>() : "";
}

}  // namespace

Launches launchesOf(const RepetitionSplit& split) {
  Launches out;
  for (std::size_t r = 0; r < split.spans.size(); ++r) out.push_back({split.spans[r], split.rounds[r]});
  return out;
}

bool Comparison::failed() const {
  const auto count = [&](Verdict v) {
    const auto it = counts.find(v);
    return it == counts.end() ? 0 : it->second;
  };
  return count(Verdict::regressed) > 0 || count(Verdict::image_changed) > 0 || count(Verdict::failed) > 0;
}

Comparison compareRuns(const RunData& base, const RunData& current, const ComparisonOptions& o,
                       const std::map<std::string, double>& image_psnr) {
  requireSchema(base);
  requireSchema(current);
  Comparison out;
  for (const char* key : {"renderer", "version", "backend", "width", "height"}) {
    const std::string a = metaText(base.meta, key), b = metaText(current.meta, key);
    if (a == b) continue;
    const std::string what = std::string(key == std::string("version") ? "driver" : key) + " '" + b +
                             "' against the base's '" + a + "'";
    if (!o.allow_mismatch)
      throw UsageError("the runs differ in " + what + "; compare like with like, or pass --allow-mismatch");
    out.mismatches.push_back(what);
  }

  const auto base_index = resultsByName(base), current_index = resultsByName(current);
  // Measured together by one `texbench ab`: repetition r of each side is a pair of launches.
  const bool paired = !pairId(base).empty() && pairId(base) == pairId(current);
  // Each run's frames of the reported clock, a cluster per repetition, as the rule takes them.
  std::optional<RepetitionSplit> ref_base, ref_current;
  if (!o.normalize_to.empty()) {
    const ConfigResult *a = find(base_index, o.normalize_to), *b = find(current_index, o.normalize_to);
    if (!a || !b || a->status != "ok" || b->status != "ok" || a->cpu_ms.empty() || b->cpu_ms.empty()) {
      throw UsageError("--normalize-to '" + o.normalize_to +
                       "' is not a config measured in both runs; pick one from either results.csv");
    }
    ref_base = splitByRepetition(*a);
    ref_current = splitByRepetition(*b);
    out.normalized_to = o.normalize_to;
  }
  // The reference's launches as the paired rule takes them, once for every config.
  std::optional<Launches> ref_launches_base, ref_launches_current;
  if (ref_base) ref_launches_base = launchesOf(*ref_base), ref_launches_current = launchesOf(*ref_current);

  // Estimates first: Holm needs every p-value before any verdict.
  std::vector<ConfigComparison> rows;
  std::vector<std::size_t> estimated;
  bool any_by_repetition = false, all_by_repetition = true, any_paired = false, all_paired = true;
  std::uint64_t seed = o.gate.seed;
  for (const ConfigResult& c : current.results) {
    ConfigComparison row;
    row.name = c.spec.name;
    const ConfigResult* b = find(base_index, c.spec.name);
    if (!b) {
      row.verdict = Verdict::added;
      row.note = "not in the base run";
    } else if (b->status != "ok" || b->cpu_ms.empty()) {
      row.verdict = Verdict::added;
      row.note = "the base run has no timing (" + b->status + ")";
    } else if (c.status != "ok" || c.cpu_ms.empty()) {
      row.verdict = Verdict::failed;
      row.note = c.status + ": " + c.error;
      row.base_ms = b->median_ms;
    } else {
      row.base_ms = b->median_ms;
      row.current_ms = c.median_ms;
      const RepetitionSplit sb = splitByRepetition(*b), sc = splitByRepetition(c);
      const Clusters* rb = ref_base ? &ref_base->spans : nullptr;
      const Clusters* rc = ref_current ? &ref_current->spans : nullptr;
      const bool pairs = paired && sb.spans.size() >= 2 && sb.spans.size() == sc.spans.size() &&
                         (!rb || (rb->size() == sb.spans.size() && rc->size() == sb.spans.size()));
      if (pairs) {
        row.estimate = estimatePairedRatio(launchesOf(sb), launchesOf(sc),
                                           ref_launches_base ? &*ref_launches_base : nullptr,
                                           ref_launches_current ? &*ref_launches_current : nullptr, o.gate.level);
      } else {
        row.estimate = estimateRatio(sb.spans, sc.spans, rb, rc, o.gate, seed);
      }
      ++seed;
      any_paired = any_paired || pairs;
      all_paired = all_paired && pairs;
      any_by_repetition = any_by_repetition || row.estimate->by_repetition;
      all_by_repetition = all_by_repetition && row.estimate->by_repetition;
      if (const auto it = image_psnr.find(c.spec.name); it != image_psnr.end()) row.image_psnr_db = it->second;
      estimated.push_back(rows.size());
    }
    rows.push_back(std::move(row));
  }
  for (const ConfigResult& b : base.results) {
    if (find(current_index, b.spec.name)) continue;
    ConfigComparison row;
    row.name = b.spec.name;
    row.verdict = Verdict::missing;
    row.note = "not in the current run";
    row.base_ms = b.median_ms;
    rows.push_back(std::move(row));
  }

  // Runs made apart differ by more than their frames show: widen every interval by the spread
  // the configs themselves reveal, before any verdict. Pairs of launches show that variation
  // themselves, and their drift cancels: their intervals are left as they are.
  std::vector<RatioEstimate> raw;
  for (std::size_t i : estimated)
    if (!rows[i].estimate->paired) raw.push_back(*rows[i].estimate);
  out.between_run_spread = betweenRunSpread(raw);
  for (std::size_t i : estimated)
    if (!rows[i].estimate->paired)
      rows[i].estimate = withSpread(*rows[i].estimate, out.between_run_spread, o.gate.level);

  std::vector<double> p_slower, p_faster;
  for (std::size_t i : estimated) {
    p_slower.push_back(rows[i].estimate->p_slower);
    p_faster.push_back(rows[i].estimate->p_faster);
  }
  const std::vector<bool> slower = holmRejections(p_slower, o.gate.alpha);
  const std::vector<bool> faster = holmRejections(p_faster, o.gate.alpha);
  double log_sum = 0;
  for (std::size_t k = 0; k < estimated.size(); ++k) {
    ConfigComparison& row = rows[estimated[k]];
    row.verdict = judge(*row.estimate, slower[k], faster[k], o.gate.threshold);
    log_sum += std::log(row.estimate->ratio);
    // A faster frame that draws something else is no improvement.
    if (row.image_psnr_db && *row.image_psnr_db < o.image_tolerance_db) {
      char buf[96];
      std::snprintf(buf, sizeof buf, "frame differs from the base: PSNR %.1f dB (tolerance %.0f dB)",
                    *row.image_psnr_db, o.image_tolerance_db);
      row.note = buf;
      row.verdict = Verdict::image_changed;
    }
  }
  out.geomean_ratio = estimated.empty() ? 1 : std::exp(log_sum / static_cast<double>(estimated.size()));
  out.unit = estimated.empty()                    ? ""
             : all_paired                         ? "pairs"
             : any_paired || (any_by_repetition && !all_by_repetition) ? "mixed"
             : all_by_repetition                  ? "repetitions"
                                                  : "frames";
  std::stable_sort(rows.begin(), rows.end(), [](const ConfigComparison& a, const ConfigComparison& b) {
    if (a.estimate.has_value() != b.estimate.has_value()) return a.estimate.has_value();
    return a.estimate && a.estimate->ratio > b.estimate->ratio;  // the slowest first
  });
  for (const ConfigComparison& row : rows) ++out.counts[row.verdict];
  out.configs = std::move(rows);
  return out;
}

}  // namespace texbench
