#include "gate/comparison.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>
#include <set>

#include "core/errors.hpp"

namespace texbench {
namespace {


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

PairDesign pairDesign(const RunData& run) {
  PairDesign d;
  if (!run.meta.contains("ab") || !run.meta["ab"].is_object()) return d;
  const auto& ab = run.meta["ab"];
  if (ab.contains("schedule") && ab["schedule"].is_object()) d.cpu_swapped = ab["schedule"].value("mode", "") == "duet";
  if (ab.contains("stopping") && ab["stopping"].is_object() && ab["stopping"].contains("looks") &&
      ab["stopping"]["looks"].is_array())
    d.looks = std::max<int>(1, static_cast<int>(ab["stopping"]["looks"].size()));
  return d;
}

std::optional<double> pairThreshold(const RunData& base, const RunData& current) {
  if (pairId(base).empty() || pairId(base) != pairId(current)) return std::nullopt;
  const auto& ab = base.meta["ab"];
  if (!ab.contains("stopping") || !ab["stopping"].is_object()) return std::nullopt;
  const auto& t = ab["stopping"].contains("threshold") ? ab["stopping"]["threshold"] : nlohmann::ordered_json();
  if (!t.is_number() || !(t.get<double>() > 0 && t.get<double>() < 1)) return std::nullopt;
  return t.get<double>();
}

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
  for (Verdict v : fail_on)
    if (count(v) > 0) return true;
  return count(Verdict::regressed) > 0 || count(Verdict::image_changed) > 0 || count(Verdict::failed) > 0;
}

std::vector<Verdict> parseFailOn(const std::string& list) {
  std::vector<Verdict> out;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = list.find(',', start);
    const std::string word = list.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
    const std::optional<Verdict> v = verdictNamed(word);
    if (!v || (*v != Verdict::regressed && *v != Verdict::slower && *v != Verdict::inconclusive))
      throw UsageError("--fail-on " + quoteValue(word, 60) +
                       " is not a verdict it takes; use regressed, slower or inconclusive (a comma list)");
    if (std::find(out.begin(), out.end(), *v) == out.end()) out.push_back(*v);
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return out;
}

namespace {

using ResultIndex = std::map<std::string, const ConfigResult*>;

// Where a run's threads ran: llvmpipe's rasteriser threads and how many CPUs it kept to
// (meta.json settings lp_threads and cpus; --cpus auto pins a run on a busy machine, and one
// core's frames take about twice as long as two's).
std::string placementText(const nlohmann::ordered_json& meta) {
  const auto settings = meta.find("settings");
  if (settings == meta.end() || !settings->is_object()) return "as the environment had it";
  const auto threads = settings->find("lp_threads");
  const auto cpus = settings->find("cpus");
  const std::size_t n = cpus != settings->end() && cpus->is_array() ? cpus->size() : 0;
  const std::string t = threads != settings->end() && threads->is_number_integer()
                            ? std::to_string(threads->get<int>()) + " llvmpipe threads"
                            : "llvmpipe's own thread count";
  return t + (n == 0 ? " on every CPU" : " on " + std::to_string(n) + (n == 1 ? " CPU" : " CPUs"));
}

// The techniques both runs measured whose content hash differs (meta.json "techniques"): two
// versions of one technique, compared on purpose by `ab --base-techniques/--current-techniques`
// or not, but never as if they were one.
std::vector<std::string> changedTechniques(const nlohmann::ordered_json& base, const nlohmann::ordered_json& current) {
  std::vector<std::string> out;
  const auto b = base.find("techniques"), c = current.find("techniques");
  if (b == base.end() || c == current.end() || !b->is_object() || !c->is_object()) return out;
  for (const auto& [name, was] : b->items()) {
    const auto now = c->find(name);
    if (now == c->end() || !was.is_object() || !now->is_object()) continue;
    const std::string h0 = metaText(was, "hash"), h1 = metaText(*now, "hash");
    if (h0 == h1) continue;
    const std::string f0 = metaText(was, "folder"), f1 = metaText(*now, "folder");
    out.push_back(name + " (" + (f0 == f1 ? f0 + " " : "") + h0.substr(0, 8) + (f0 == f1 ? "" : " in " + f0) + " -> " +
                  h1.substr(0, 8) + (f0 == f1 ? "" : " in " + f1) + ")");
  }
  return out;
}

// Stage 1: the keys that must agree. Throws unless mismatches are allowed; returns those allowed.
std::vector<std::string> checkLikeWithLike(const RunData& base, const RunData& current, bool allow_mismatch) {
  std::vector<std::string> mismatches;
  if (const std::string a = placementText(base.meta), b = placementText(current.meta); a != b) {
    const std::string what = "placement (" + b + " against the base's " + a + ")";
    if (!allow_mismatch)
      throw UsageError("the runs differ in " + what + "; frame times of a pinned run and an unpinned one differ "
                       "(--cpus auto pins on a busy machine): measure both alike, e.g. with --cpus all, or pass "
                       "--allow-mismatch");
    mismatches.push_back(what);
  }
  for (const char* key : {"renderer", "version", "backend", "width", "height"}) {
    const std::string a = metaText(base.meta, key), b = metaText(current.meta, key);
    if (a == b) continue;
    const std::string what = std::string(key == std::string("version") ? "driver" : key) + " " + quoteValue(b, 120) +
                             " against the base's " + quoteValue(a, 120);
    if (!allow_mismatch)
      throw UsageError("the runs differ in " + what + "; compare like with like, or pass --allow-mismatch");
    mismatches.push_back(what);
  }
  return mismatches;
}

// The --normalize-to config's frames in both runs, split as each rule takes them (absent when
// not normalising).
struct Reference {
  std::optional<RepetitionSplit> base, current;
  std::optional<Launches> base_launches, current_launches;
};

// Stage 2: the reference, once for every config. Throws when it is not measured in both.
Reference reference(const ResultIndex& base, const ResultIndex& current, const std::string& name) {
  Reference ref;
  if (name.empty()) return ref;
  const ConfigResult *a = find(base, name), *b = find(current, name);
  if (!a || !b || a->status != Status::ok || b->status != Status::ok || a->cpu_ms.empty() || b->cpu_ms.empty())
    throw UsageError("--normalize-to '" + name + "' is not a config measured in both runs; pick one from either results.csv");
  ref.base = splitByRepetition(*a);
  ref.current = splitByRepetition(*b);
  ref.base_launches = launchesOf(*ref.base);
  ref.current_launches = launchesOf(*ref.current);
  return ref;
}

// Stage 3, one config: what it is (added, failed) or its ratio's estimate, by pairs of launches
// where the runs are the two sides of one `texbench ab` with the same launches, else by the
// frames or launches of each run.
ConfigComparison estimateConfig(const ConfigResult& c, const ConfigResult* b, const std::optional<PairDesign>& paired,
                                const Reference& ref, const GateSettings& gate, std::uint64_t seed) {
  ConfigComparison row;
  row.name = c.spec.name;
  if (!b) {
    row.verdict = Verdict::added;
    row.note = "not in the base run";
    return row;
  }
  const bool base_untimed = b->status != Status::ok || b->cpu_ms.empty();
  if (base_untimed && (c.status != Status::ok || c.cpu_ms.empty())) {
    // Untimed on both sides is no new config. Failing now is broken, whatever the base did: the
    // gate's business. Skipped now (the stack lacks what it needs: softpipe and tessellation)
    // is no failure of the change: said as such, and it does not fail the gate.
    const std::string why = std::string(statusName(c.status)) + (c.error.empty() ? "" : ": " + c.error);
    row.verdict = c.status == Status::failed ? Verdict::failed : Verdict::skipped;
    row.note = b->status == c.status ? "in both runs: " + why
                                     : why + " (in the base run: " + std::string(statusName(b->status)) + ")";
    return row;
  }
  if (base_untimed) {
    row.verdict = Verdict::added;
    row.note = "the base run has no timing (" + std::string(statusName(b->status)) + ")";
    return row;
  }
  row.base_ms = b->median_ms;
  if (c.status != Status::ok || c.cpu_ms.empty()) {
    row.verdict = Verdict::failed;
    row.note = std::string(statusName(c.status)) + ": " + c.error;
    return row;
  }
  row.current_ms = c.median_ms;
  const RepetitionSplit sb = splitByRepetition(*b), sc = splitByRepetition(c);
  const Clusters* rb = ref.base ? &ref.base->spans : nullptr;
  const Clusters* rc = ref.current ? &ref.current->spans : nullptr;
  const bool pairs = paired && sb.spans.size() >= 2 && sb.spans.size() == sc.spans.size() &&
                     (!rb || (rb->size() == sb.spans.size() && rc->size() == sb.spans.size()));
  row.estimate = pairs ? estimatePairedRatio(launchesOf(sb), launchesOf(sc),
                                             ref.base_launches ? &*ref.base_launches : nullptr,
                                             ref.current_launches ? &*ref.current_launches : nullptr, gate.level, *paired)
                       : estimateRatio(sb.spans, sc.spans, rb, rc, gate, seed);
  return row;
}

// Stage 4: runs made apart differ by more than their frames show. Every interval is widened
// before any verdict: by the spread the configs themselves reveal; or, where nothing in the
// evidence can show it (single launches, fewer configs than the spread needs, no reference
// config), by the drift allowance, since frames of one launch cannot back a verdict on runs
// made apart. Pairs of launches show that variation themselves, and their drift cancels: their
// intervals are left as they are.
void widenBySpread(Comparison& out, std::vector<ConfigComparison>& rows, const std::vector<std::size_t>& estimated,
                   const ComparisonOptions& o) {
  std::vector<RatioEstimate> raw;
  for (std::size_t i : estimated)
    if (rows[i].estimate->unit != SamplingUnit::pairs) raw.push_back(*rows[i].estimate);
  out.between_run_spread = betweenRunSpread(raw);
  const bool unmeasured = raw.size() < kMinConfigsForSpread && o.normalize_to.empty() && o.drift_cv > 0;
  for (std::size_t i : estimated) {
    RatioEstimate& e = *rows[i].estimate;
    if (e.unit == SamplingUnit::pairs) continue;
    double tau = out.between_run_spread;
    if (unmeasured && e.unit == SamplingUnit::frames) {
      tau = out.drift_allowance = driftAllowance(o.drift_cv);
      ++out.drift_widened;
    }
    e = withSpread(e, tau, o.gate.level);
  }
}

// Stage 5: the verdicts, corrected over every estimated config at once (rule.hpp's judgeAll).
// A frame that draws something else is no improvement, however fast.
void judgeRows(std::vector<ConfigComparison>& rows, const std::vector<std::size_t>& estimated,
              const ComparisonOptions& o) {
  std::vector<RatioEstimate> estimates;
  for (std::size_t i : estimated) estimates.push_back(*rows[i].estimate);
  const std::vector<Judged> judged = judgeAll(estimates, o.gate.alpha, o.gate.threshold);
  for (std::size_t k = 0; k < estimated.size(); ++k) {
    ConfigComparison& row = rows[estimated[k]];
    row.verdict = judged[k].verdict;
    row.why = verdictReason(*row.estimate, row.verdict, judged[k].slower, judged[k].faster, o.gate.threshold);
    if (row.image_psnr_db && *row.image_psnr_db < o.image_tolerance_db) {
      char buf[96];
      std::snprintf(buf, sizeof buf, "frame differs from the base: PSNR %.1f dB (tolerance %.0f dB)",
                    *row.image_psnr_db, o.image_tolerance_db);
      row.note = buf;
      row.verdict = Verdict::image_changed;
      row.why = row.note + "; its timing: " + row.why;
    }
  }
}

// Stage 6: the figures over all configs, the rows slowest first (configs without a ratio last).
void summariseComparison(Comparison& out, std::vector<ConfigComparison> rows, const std::vector<std::size_t>& estimated) {
  double log_sum = 0;
  std::set<SamplingUnit> units;
  for (std::size_t i : estimated) {
    log_sum += std::log(rows[i].estimate->ratio);
    units.insert(rows[i].estimate->unit);
  }
  out.geomean_ratio = estimated.empty() ? 1 : std::exp(log_sum / static_cast<double>(estimated.size()));
  if (units.size() == 1) out.unit = *units.begin();
  if (units.size() > 1) out.unit = SamplingUnit::mixed;
  std::stable_sort(rows.begin(), rows.end(), [](const ConfigComparison& a, const ConfigComparison& b) {
    if (a.estimate.has_value() != b.estimate.has_value()) return a.estimate.has_value();
    return a.estimate && a.estimate->ratio > b.estimate->ratio;
  });
  for (const ConfigComparison& row : rows) ++out.counts[row.verdict];
  out.configs = std::move(rows);
}

}  // namespace

Comparison compareRuns(const RunData& base, const RunData& current, const ComparisonOptions& o,
                       const std::map<std::string, double>& image_psnr) {
  requireSchema(base);
  requireSchema(current);
  Comparison out;
  out.fail_on = o.fail_on;
  out.mismatches = checkLikeWithLike(base, current, o.allow_mismatch);
  out.changed_techniques = changedTechniques(base.meta, current.meta);
  const ResultIndex base_index = resultsByName(base), current_index = resultsByName(current);
  const Reference ref = reference(base_index, current_index, o.normalize_to);
  out.normalized_to = o.normalize_to;
  // Measured together by one `texbench ab`: repetition r of each side is a pair of launches.
  // Its design (--duet's CPU orders, the looks of the verdict rule) is the base's meta, which the
  // pair id ties to the current's.
  std::optional<PairDesign> paired;
  if (!pairId(base).empty() && pairId(base) == pairId(current)) paired = pairDesign(base);
  out.pair_design = paired;

  std::vector<ConfigComparison> rows;
  std::vector<std::size_t> estimated;
  std::uint64_t seed = o.gate.seed;
  for (const ConfigResult& c : current.results) {
    const ConfigResult* b = find(base_index, c.spec.name);
    if (c.status == Status::ok) {
      // The busier side's load on the CPUs it ran on (the machine's, for runs before that).
      out.busy.add(-1, std::max(busyFigure(c.other_cpu, c.other_cpu_own),
                                b ? busyFigure(b->other_cpu, b->other_cpu_own) : -1.0));
      ++out.measured;
    }
    rows.push_back(estimateConfig(c, b, paired, ref, o.gate, seed));
    if (!rows.back().estimate) continue;
    ++seed;
    if (const auto it = image_psnr.find(c.spec.name); it != image_psnr.end()) rows.back().image_psnr_db = it->second;
    estimated.push_back(rows.size() - 1);
  }
  for (const ConfigResult& b : base.results) {
    if (find(current_index, b.spec.name)) continue;
    ConfigComparison row;
    row.name = b.spec.name;
    row.verdict = Verdict::missing;
    row.base_ms = b.median_ms;
    row.note = "not in the current run";
    rows.push_back(std::move(row));
  }
  // Two runs stopped before any config finished have nothing to compare: an empty table is
  // no evidence, and exit 0 would pass a gate that measured nothing.
  if (rows.empty()) {
    throw UsageError("neither run holds a config (" + base.dir + ": " + metaText(base.meta, "status") + ", " +
                     current.dir + ": " + metaText(current.meta, "status") + "): nothing to compare");
  }
  widenBySpread(out, rows, estimated, o);
  judgeRows(rows, estimated, o);
  summariseComparison(out, std::move(rows), estimated);
  return out;
}

}  // namespace texbench
