#include "analysis/claims.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>

#include "timing/distributions.hpp"

namespace texbench {
namespace {

constexpr double kLevel = 0.95;

std::string fmt(double v, const char* f = "%.3g") {
  char buf[48];
  std::snprintf(buf, sizeof buf, f, v);
  return buf;
}

std::string interval(const Estimate& e) {
  return fmt(e.value) + " [" + fmt(e.low) + ", " + fmt(e.high) + "]";
}

bool ok(const ConfigResult& r) {
  return r.status == Status::ok && r.median_ms > 0;
}

// A config's name without its technique and without the given fields: configs that differ
// only in those share it.
std::string restOfName(const std::string& name, std::initializer_list<const char*> drop = {}) {
  std::string rest = name.substr(std::min(name.find(':'), name.size()));
  for (const char* field : drop) {
    const std::string key = std::string(":") + field + "=";
    const std::size_t at = rest.find(key);
    if (at == std::string::npos) continue;
    const std::size_t end = rest.find(':', at + 1);
    rest = rest.substr(0, at) + (end == std::string::npos ? "" : rest.substr(end));
  }
  return rest;
}

// Log ratios with their standard errors, combined: the geometric mean of the ratios, and an
// interval from their errors in quadrature (independent measurements).
struct Pooled {
  std::vector<double> logs, ses;
  std::vector<std::string> pairs;
  void add(const Estimate& e, const std::string& what) {
    if (!e.present) return;
    const double z = normalQuantile((1 + kLevel) / 2);
    logs.push_back(std::log(e.value));
    ses.push_back((std::log(e.high) - std::log(e.low)) / (2 * z));
    pairs.push_back(what + " " + interval(e));
  }
  Estimate estimate() const {
    if (logs.empty()) return {};
    double sum = 0, var = 0;
    for (std::size_t i = 0; i < logs.size(); ++i) sum += logs[i], var += ses[i] * ses[i];
    const double n = static_cast<double>(logs.size()), m = sum / n, se = std::sqrt(var) / n;
    const double z = normalQuantile((1 + kLevel) / 2);
    return {true, std::exp(m), std::exp(m - z * se), std::exp(m + z * se)};
  }
  std::string listed(std::size_t limit = 4) const {
    std::string out;
    for (std::size_t i = 0; i < pairs.size() && i < limit; ++i) out += (out.empty() ? "" : "; ") + pairs[i];
    if (pairs.size() > limit) out += "; and " + std::to_string(pairs.size() - limit) + " more";
    return out;
  }
};

// a's cost over b's: their relative costs where the run has them (the same rounds: what the
// machine did at each moment divides out), else their medians, measured apart.
Estimate ratio(const ConfigResult& a, const ConfigResult& b) {
  if (a.rel_cost > 0 && b.rel_cost > 0)
    return ratioOfMedians(a.rel_cost, a.rel_ci_low, a.rel_ci_high, b.rel_cost, b.rel_ci_low, b.rel_ci_high, kLevel);
  return ratioOfMedians(a.median_ms, a.ci_low_ms, a.ci_high_ms, b.median_ms, b.ci_low_ms, b.ci_high_ms,
                        kLevel);
}

// The verdict of an estimate against a bound: holds when the interval lies on the claim's side.
ClaimOnRun verdictAgainst(const Estimate& e, double bound, bool above, const std::string& figures) {
  ClaimOnRun c;
  c.estimate = e;
  c.figures = figures;
  if (above ? e.low > bound : e.high < bound)
    c.verdict = "holds";
  else if (above ? e.high < bound : e.low > bound)
    c.verdict = "does not hold";
  else
    c.verdict = "cannot tell";
  return c;
}

ClaimOnRun lacking(const std::string& what) {
  ClaimOnRun c;
  c.verdict = "cannot tell";
  c.missing = what;
  c.figures = "not measured: " + what;
  return c;
}

// a's configs against b's where they differ only in the technique (and the dropped fields).
Pooled pairsOf(const RunData& run, const std::string& a, const std::string& b,
               std::initializer_list<const char*> drop_a = {}) {
  std::map<std::string, const ConfigResult*> bs;
  for (const ConfigResult& r : run.results)
    if (r.spec.technique == b && ok(r)) bs.emplace(restOfName(r.spec.name), &r);
  Pooled p;
  for (const ConfigResult& r : run.results) {
    if (r.spec.technique != a || !ok(r)) continue;
    const auto it = bs.find(restOfName(r.spec.name, drop_a));
    if (it != bs.end()) p.add(ratio(r, *it->second), r.spec.name);
  }
  return p;
}

ClaimOnRun costWithin(const RunData& run, const std::string& a, const std::string& b, double bound,
                      bool above, std::initializer_list<const char*> drop_a = {}) {
  const Pooled p = pairsOf(run, a, b, drop_a);
  if (p.logs.empty()) return lacking("no " + a + " and " + b + " configs that differ only in the technique");
  return verdictAgainst(p.estimate(), bound, above,
                        a + "/" + b + " " + interval(p.estimate()) + ", geometric mean of " +
                            std::to_string(p.logs.size()) + " pair(s): " + p.listed());
}

Claim normalOverTexture(const std::vector<RunData>& runs) {
  Claim c{"normal-over-texture",
          "Normal mapping costs little over plain texture mapping",
          "normal / texture frame time, configs equal but for the technique, geometric mean over the pairs; "
          "holds when the 95% interval lies under 1.25 (under 25% more), does not hold when it lies above",
          {}};
  for (const RunData& run : runs) c.runs.push_back(costWithin(run, "normal", "texture", 1.25, false));
  return c;
}

Claim reliefOverPerPixel(const std::vector<RunData>& runs) {
  Claim c{
      "relief-over-per-pixel",
      "Relief mapping costs far more than the other per-pixel techniques",
      "relief / bump, relief / normal and relief / parallax frame time, configs equal but for the technique, "
      "geometric mean over all the pairs; holds when the interval lies above 1.5, does not hold when under",
      {}};
  for (const RunData& run : runs) {
    Pooled all;
    for (const char* other : {"bump", "normal", "parallax"}) {
      const Pooled p = pairsOf(run, "relief", other);
      for (std::size_t i = 0; i < p.logs.size(); ++i) {
        all.logs.push_back(p.logs[i]);
        all.ses.push_back(p.ses[i]);
        all.pairs.push_back(std::string("/") + other + ": " + p.pairs[i]);
      }
    }
    if (all.logs.empty()) {
      c.runs.push_back(
          lacking("no relief config with a bump, normal or parallax config equal but for the technique"));
      continue;
    }
    c.runs.push_back(verdictAgainst(all.estimate(), 1.5, true,
                                    "relief over the others " + interval(all.estimate()) +
                                        ", geometric mean of " + std::to_string(all.logs.size()) +
                                        " pair(s): " + all.listed()));
  }
  return c;
}

Claim reliefVsDisplacement(const std::vector<RunData>& runs) {
  Claim c{"relief-vs-displacement",
          "Relief mapping costs no more than displacement mapping on the mesh displacement needs",
          "relief on the plane / displacement on the run's densest plane at the same view and texture; holds "
          "when "
          "the interval lies under 1, does not hold when above",
          {}};
  for (const RunData& run : runs) {
    std::map<std::string, const ConfigResult*> densest;  // view|texture -> displacement
    for (const ConfigResult& r : run.results) {
      if (r.spec.technique != "displacement" || r.spec.mesh != "plane" || !ok(r)) continue;
      const std::string key = std::to_string(r.spec.view) + "|" + r.spec.texture;
      auto& d = densest[key];
      if (!d || r.triangles > d->triangles) d = &r;
    }
    // Relief as the thesis ran it: its default steps and form, no shadow, on the coarsest plane
    // (a per-pixel technique needs no more).
    std::map<std::string, const ConfigResult*> coarsest;
    for (const ConfigResult& r : run.results) {
      if (r.spec.technique != "relief" || r.spec.mesh != "plane" || !ok(r) || r.shadow ||
          r.spec.name.find(":steps=") != std::string::npos || r.spec.name.find(":form=") != std::string::npos)
        continue;
      auto& best = coarsest[std::to_string(r.spec.view) + "|" + r.spec.texture];
      if (!best || r.triangles < best->triangles) best = &r;
    }
    Pooled p;
    for (const auto& [key, relief] : coarsest) {
      const auto it = densest.find(key);
      if (it != densest.end())
        p.add(ratio(*relief, *it->second), relief->spec.name + " / " + it->second->spec.name);
    }
    if (p.logs.empty()) {
      c.runs.push_back(lacking("no relief and displacement configs on the plane at one view and texture"));
      continue;
    }
    c.runs.push_back(verdictAgainst(p.estimate(), 1.0, false,
                                    "relief/displacement " + interval(p.estimate()) + ", geometric mean of " +
                                        std::to_string(p.logs.size()) + " pair(s): " + p.listed()));
  }
  return c;
}

// Fidelity is one deterministic frame against its reference: no sampling interval. A claim on
// it is judged on the difference with a margin instead.
ClaimOnRun psnrDifference(double gain, const std::string& figures) {
  ClaimOnRun c;
  c.estimate = {true, gain, gain, gain};
  c.figures = figures + " (PSNR of one deterministic frame: no sampling interval)";
  c.verdict = gain >= 3 ? "holds" : gain < 1 ? "does not hold" : "cannot tell";
  return c;
}

// A technique's configs on the plane that have a finite PSNR (--fidelity), grouped by `key`; the
// largest group of two or more (empty when none): the series a fidelity claim compares within.
template <typename Key>
std::vector<const ConfigResult*> fidelitySeries(const RunData& run, const std::string& technique, Key key) {
  std::map<std::string, std::vector<const ConfigResult*>> by;
  for (const ConfigResult& r : run.results)
    if (r.spec.technique == technique && r.spec.mesh == "plane" && ok(r) && r.has_fidelity &&
        std::isfinite(r.psnr_db))
      by[key(r)].push_back(&r);
  std::vector<const ConfigResult*> best;
  for (const auto& [k, v] : by)
    if (v.size() >= 2 && v.size() > best.size()) best = v;
  return best;
}

Claim displacementNeedsDenseMesh(const std::vector<RunData>& runs) {
  Claim c{
      "displacement-needs-dense-mesh",
      "Displacement mapping needs a dense mesh",
      "displacement's fidelity (--fidelity PSNR against the height field as geometry) on the densest plane "
      "minus the coarsest, at one view and texture; holds at a gain of 3 dB or more, does not hold under 1 "
      "dB",
      {}};
  for (const RunData& run : runs) {
    const std::vector<const ConfigResult*> best = fidelitySeries(
        run, "displacement",
        [](const ConfigResult& r) { return std::to_string(r.spec.view) + "|" + r.spec.texture; });
    if (best.empty()) {
      c.runs.push_back(
          lacking("displacement on the plane at two or more tessellations with psnr_db (run --fidelity)"));
      continue;
    }
    const auto [lo, hi] = std::minmax_element(
        best.begin(), best.end(),
        [](const ConfigResult* a, const ConfigResult* b) { return a->triangles < b->triangles; });
    const double gain = (*hi)->psnr_db - (*lo)->psnr_db;
    c.runs.push_back(psnrDifference(
        gain, "PSNR " + fmt((*lo)->psnr_db, "%.1f") + " dB at " + std::to_string((*lo)->triangles) +
                  " triangles, " + fmt((*hi)->psnr_db, "%.1f") + " dB at " +
                  std::to_string((*hi)->triangles) + ": gain " + fmt(gain, "%.1f") + " dB; frame time x" +
                  fmt((*hi)->median_ms / (*lo)->median_ms)));
  }
  return c;
}

Claim uniformLoopsCostMore(const std::vector<RunData>& runs) {
  Claim c{
      "uniform-loops-cost-more",
      "Loop bounds given as uniforms keep the compiler from unrolling, and cost more than unrolled loops",
      "the uniform form's paired ratio to the unrolled form (measured interleaved, the run's ratio column), "
      "geometric mean over every such group; holds when the interval lies above 1, does not hold when under. "
      "The thesis's second half (such loops need Shader Model 3) is about 2006's hardware: every driver "
      "texbench runs on has them",
      {}};
  for (const RunData& run : runs) {
    std::map<int, const ConfigResult*> unrolled;  // group -> its unrolled member
    for (const ConfigResult& r : run.results)
      if (r.spec.group >= 0 && r.form == "unrolled" && ok(r)) unrolled.emplace(r.spec.group, &r);
    Pooled p;
    for (const ConfigResult& r : run.results) {
      if (r.form != "uniform" || !ok(r) || r.ratio <= 0 || !unrolled.count(r.spec.group)) continue;
      p.add({true, r.ratio, r.ratio_ci_low, r.ratio_ci_high}, r.spec.name);
    }
    if (p.logs.empty()) {
      c.runs.push_back(
          lacking("no paired group with an unrolled and a uniform form (form=unrolled|uniform)"));
      continue;
    }
    c.runs.push_back(verdictAgainst(p.estimate(), 1.0, true,
                                    "uniform/unrolled " + interval(p.estimate()) + ", geometric mean of " +
                                        std::to_string(p.logs.size()) + " group(s): " + p.listed()));
  }
  return c;
}

Claim parallaxErrorGrowsGrazing(const std::vector<RunData>& runs) {
  Claim c{
      "parallax-error-grazing",
      "Parallax mapping's error grows toward grazing views",
      "parallax's fidelity (--fidelity PSNR) on the plane at its smallest view angle minus its largest, one "
      "texture; holds at a loss of 3 dB or more, does not hold under 1 dB",
      {}};
  for (const RunData& run : runs) {
    std::vector<const ConfigResult*> v =
        fidelitySeries(run, "parallax", [](const ConfigResult& r) { return r.spec.texture; });
    if (v.empty()) {
      c.runs.push_back(lacking("parallax on the plane at two or more views with psnr_db (run --fidelity)"));
      continue;
    }
    std::sort(v.begin(), v.end(),
              [](const ConfigResult* a, const ConfigResult* b) { return a->spec.view < b->spec.view; });
    std::string list;
    for (const ConfigResult* r : v)
      list += (list.empty() ? "" : ", ") + fmt(r->psnr_db, "%.1f") + " dB at " + fmt(r->spec.view, "%g");
    c.runs.push_back(psnrDifference(v.front()->psnr_db - v.back()->psnr_db, "PSNR " + list + " degrees"));
  }
  return c;
}

Claim embossCheapBump(const std::vector<RunData>& runs) {
  Claim c{
      "emboss-cheap-bump",
      "Emboss bump mapping is a cheap bump mapping",
      "emboss / bump frame time, configs equal but for the technique, geometric mean over the pairs of each "
      "emboss form, judged on the cheaper form; holds when its interval lies under 1, does not hold when "
      "above",
      {}};
  for (const RunData& run : runs) {
    std::vector<ClaimOnRun> judged;  // one per form measured
    for (const char* form : {"one-pass", "multi-pass"}) {
      RunData one_form = run;  // emboss configs of this form only (and bump)
      std::erase_if(one_form.results,
                    [&](const ConfigResult& r) { return r.spec.technique == "emboss" && r.form != form; });
      ClaimOnRun j = costWithin(one_form, "emboss", "bump", 1.0, false, {"form"});
      if (!j.estimate.present) continue;
      j.figures = std::string(form) + " " + j.figures;
      judged.push_back(std::move(j));
    }
    if (judged.empty()) {
      c.runs.push_back(lacking("no emboss and bump configs that differ only in the technique"));
      continue;
    }
    const auto best = std::min_element(
        judged.begin(), judged.end(),
        [](const ClaimOnRun& a, const ClaimOnRun& b) { return a.estimate.value < b.estimate.value; });
    for (const ClaimOnRun& j : judged)
      if (&j != &*best) best->figures += "; the other form: " + j.figures;
    c.runs.push_back(*best);
  }
  return c;
}

}  // namespace

std::vector<Claim> judgeClaims(const std::vector<RunData>& runs) {
  return {normalOverTexture(runs),    reliefOverPerPixel(runs),
          reliefVsDisplacement(runs), displacementNeedsDenseMesh(runs),
          uniformLoopsCostMore(runs), parallaxErrorGrowsGrazing(runs),
          embossCheapBump(runs)};
}

}  // namespace texbench
