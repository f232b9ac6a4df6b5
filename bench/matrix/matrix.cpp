#include "matrix/matrix.hpp"

#include <cmath>
#include <filesystem>
#include <map>
#include <set>

#include "core/errors.hpp"
#include "matrix/findings.hpp"
#include "report/stack.hpp"
#include "timing/distributions.hpp"
#include "timing/statistics.hpp"

namespace texbench {
namespace {

std::string metaString(const RunData& run, const char* key) {
  const auto it = run.meta.find(key);
  return it != run.meta.end() && it->is_string() ? it->get<std::string>() : "";
}

// The last components of `dir`, as few as tell it from every other run's directory:
// "tuesday", or "tue/runs/llvmpipe-egl-0" where scripts/matrix named both runs alike.
std::string distinctPath(const std::string& dir, const std::vector<MatrixRenderer>& all) {
  const auto parts = [](const std::string& d) {
    std::vector<std::string> v;
    for (const auto& p : std::filesystem::path(d).lexically_normal())
      if (!p.empty() && p != "/") v.push_back(p.string());
    return v;
  };
  const std::vector<std::string> mine = parts(dir);
  for (std::size_t n = 1; n <= mine.size(); ++n) {
    const auto tail = [&](const std::vector<std::string>& v) {
      std::string t;
      for (std::size_t i = v.size() >= n ? v.size() - n : 0; i < v.size(); ++i)
        t += (t.empty() ? "" : "/") + v[i];
      return t;
    };
    bool unique = true;
    for (const MatrixRenderer& other : all)
      if (other.dir != dir && tail(parts(other.dir)) == tail(mine)) unique = false;
    if (unique) return tail(mine);
  }
  return dir;
}

// Names every run has, in the first run's order; the rest go to a note.
std::vector<std::string> commonNames(const std::vector<RunData>& runs, std::vector<std::string>& notes) {
  std::map<std::string, std::size_t> count;
  std::vector<std::string> order;
  for (const RunData& run : runs) {
    std::set<std::string> seen;
    for (const ConfigResult& r : run.results) {
      if (!seen.insert(r.spec.name).second) continue;
      if (count[r.spec.name]++ == 0) order.push_back(r.spec.name);
    }
  }
  std::vector<std::string> common, partial;
  for (const std::string& name : order) (count[name] == runs.size() ? common : partial).push_back(name);
  if (!partial.empty()) {
    std::string list;
    for (std::size_t i = 0; i < partial.size() && i < 8; ++i) list += (i ? ", " : "") + partial[i];
    if (partial.size() > 8) list += ", and " + std::to_string(partial.size() - 8) + " more";
    notes.push_back(std::to_string(partial.size()) + " config(s) not in every run left out: " + list);
  }
  return common;
}

void noteDifferences(const std::vector<MatrixRenderer>& rs, std::vector<std::string>& notes) {
  const auto differ = [&](auto field, const char* what, const char* why) {
    std::set<std::string> values;
    for (const MatrixRenderer& r : rs) values.insert(r.*field);
    if (values.size() < 2) return;
    std::string list;
    for (const MatrixRenderer& r : rs) list += (list.empty() ? "" : ", ") + r.label + " " + r.*field;
    notes.push_back(std::string("the runs differ in ") + what + " (" + list + "): " + why);
  };
  differ(&MatrixRenderer::size, "frame size",
         "relative costs still compare, but fragment-bound and vertex-bound configs scale apart");
  differ(&MatrixRenderer::suite, "suite", "only the configs they share are compared");
  differ(&MatrixRenderer::timing_source, "clock", "each run's own clock is its reported time");
}

const ConfigResult* lookup(const std::map<std::string, const ConfigResult*>& index, const std::string& name) {
  const auto it = index.find(name);
  return it == index.end() ? nullptr : it->second;
}

MatrixCell cellOf(const ConfigResult& r) {
  MatrixCell c;
  c.status = std::string(statusName(r.status));
  c.median_ms = r.median_ms;
  c.ci_low_ms = r.ci_low_ms;
  c.ci_high_ms = r.ci_high_ms;
  c.rel_cost = r.rel_cost;
  c.rel_ci_low = r.rel_ci_low;
  c.rel_ci_high = r.rel_ci_high;
  return c;
}

std::string chooseReference(const std::vector<MatrixRow>& rows, const std::string& asked) {
  const auto okEverywhere = [](const MatrixRow& row) {
    for (const MatrixCell& c : row.cells)
      if (!c.ok()) return false;
    return true;
  };
  if (!asked.empty()) {
    for (const MatrixRow& row : rows)
      if (row.name == asked && okEverywhere(row)) return asked;
    throw UsageError("--reference '" + asked +
                     "' is not a config every run measured ok; use a name from the runs' results.csv");
  }
  for (const char* technique : {"texture", "phong"})
    for (const MatrixRow& row : rows)
      if (row.technique == technique && okEverywhere(row)) return row.name;
  for (const MatrixRow& row : rows)
    if (okEverywhere(row)) return row.name;
  throw UsageError("no config was measured ok by every run; a matrix needs one as its reference");
}

void fillRelative(Matrix& m, double level) {
  std::size_t ref = 0;
  while (m.rows[ref].name != m.reference) ++ref;
  for (std::size_t k = 0; k < m.renderers.size(); ++k) {
    const MatrixCell& r = m.rows[ref].cells[k];
    for (MatrixRow& row : m.rows) {
      MatrixCell& c = row.cells[k];
      if (!c.ok()) continue;
      // Relative costs of one run share its rounds: their ratio has the machine's moments
      // divided out, which two medians measured apart do not.
      c.relative = c.rel_cost > 0 && r.rel_cost > 0
                       ? ratioOfMedians(c.rel_cost, c.rel_ci_low, c.rel_ci_high, r.rel_cost, r.rel_ci_low,
                                        r.rel_ci_high, level)
                       : ratioOfMedians(c.median_ms, c.ci_low_ms, c.ci_high_ms, r.median_ms, r.ci_low_ms,
                                        r.ci_high_ms, level);
    }
    m.rows[ref].cells[k].relative = {true, 1, 1, 1};
  }
}

void fillRanks(Matrix& m) {
  for (std::size_t k = 0; k < m.renderers.size(); ++k) {
    std::vector<std::pair<double, std::size_t>> order;
    for (std::size_t i = 0; i < m.rows.size(); ++i)
      if (m.rows[i].ranked && m.rows[i].cells[k].ok()) order.emplace_back(m.rows[i].cells[k].median_ms, i);
    std::sort(order.begin(), order.end());
    for (std::size_t r = 0; r < order.size(); ++r)
      m.rows[order[r].second].cells[k].rank = static_cast<int>(r + 1);
  }
}

// Each replicate draws every config's median from a normal on the log scale with its own
// standard error, then the configs with replacement, and takes tau-b of the two renderers' draws.
Agreement agreementOf(const Matrix& m, std::size_t a, std::size_t b, const MatrixOptions& o) {
  Agreement g{a, b, 0, {}};
  std::vector<double> xa, xb, sa, sb;
  for (const MatrixRow& row : m.rows) {
    const MatrixCell &ca = row.cells[a], &cb = row.cells[b];
    if (!row.ranked || !ca.ok() || !cb.ok()) continue;
    const double ea = logStandardError(ca.ci_low_ms, ca.ci_high_ms, o.level);
    const double eb = logStandardError(cb.ci_low_ms, cb.ci_high_ms, o.level);
    if (std::isnan(ea) || std::isnan(eb)) continue;  // precision unknown: left out of the ranking's test
    xa.push_back(std::log(ca.median_ms));
    xb.push_back(std::log(cb.median_ms));
    sa.push_back(ea);
    sb.push_back(eb);
  }
  g.configs = static_cast<int>(xa.size());
  if (xa.size() < 3) return g;  // two points always agree or disagree entirely: no information
  const double tau = kendallTauB(xa, xb);
  if (std::isnan(tau)) return g;  // one renderer gave every config the same time: no ranking
  g.tau.value = tau;
  SplitMix64 rng(o.seed * 0x9E3779B97F4A7C15ull + a * 1000 + b);
  const auto gaussian = [&rng] {
    // Box-Muller from two uniforms in (0, 1].
    const double u1 = (static_cast<double>(rng.next() >> 11) + 1) / 9007199254740993.0;
    const double u2 = static_cast<double>(rng.next() >> 11) / 9007199254740992.0;
    return std::sqrt(-2 * std::log(u1)) * std::cos(6.283185307179586 * u2);
  };
  // One draw per config and replicate: a config picked twice is one config, tied with itself
  // on both sides (which tau-b leaves out), not two configs in a random order.
  std::vector<double> taus, da(xa.size()), db(xa.size()), ra(xa.size()), rb(xa.size());
  for (int k = 0; k < o.resamples; ++k) {
    for (std::size_t i = 0; i < xa.size(); ++i) {
      da[i] = xa[i] + sa[i] * gaussian();
      db[i] = xb[i] + sb[i] * gaussian();
    }
    for (std::size_t i = 0; i < xa.size(); ++i) {
      const std::size_t j = rng.below(xa.size());
      ra[i] = da[j];
      rb[i] = db[j];
    }
    const double t = kendallTauB(ra, rb);
    if (!std::isnan(t)) taus.push_back(t);
  }
  if (taus.empty()) return g;
  g.tau.present = true;
  const Interval iv = percentileInterval(taus, o.level);
  g.tau.low = iv.low;
  g.tau.high = iv.high;
  return g;
}

}  // namespace

double logStandardError(double low, double high, double level) {
  if (!(low > 0) || !(high >= low) || !std::isfinite(high)) return std::nan("");
  return (std::log(high) - std::log(low)) / (2 * normalQuantile((1 + level) / 2));
}

// Labels name the stack; two runs on one stack (two machines, two dates) get their directory's
// name beside it so that every column stays distinguishable.
std::vector<MatrixRenderer> renderersOf(const std::vector<RunData>& runs) {
  std::vector<MatrixRenderer> out;
  std::map<std::string, int> uses;
  for (const RunData& run : runs) {
    MatrixRenderer r;
    r.dir = run.dir;
    r.renderer = metaString(run, "renderer");
    r.backend = metaString(run, "backend");
    r.timing_source = metaString(run, "timing_source");
    r.size = metaString(run, "size");
    r.suite = metaString(run, "suite");
    const auto stack = run.meta.find("stack");
    GlApi api = GlApi::gl;
    if (stack != run.meta.end() && stack->is_object()) {
      const auto driver = stack->find("driver");
      if (driver != stack->end() && driver->is_string()) r.driver = driver->get<std::string>();
      const auto gl_api = stack->find("api");
      if (gl_api != stack->end() && gl_api->is_string() && gl_api->get<std::string>() == "gles") api = GlApi::gles;
    }
    r.label = stackLabel(r.renderer.empty() ? "unknown renderer" : r.renderer, r.backend.empty() ? "?" : r.backend, api);
    ++uses[r.label];
    out.push_back(std::move(r));
  }
  for (MatrixRenderer& r : out) {
    if (uses[r.label] > 1) r.label += " [" + distinctPath(r.dir, out) + "]";
  }
  return out;
}

Estimate ratioOfMedians(double a, double a_low, double a_high, double b, double b_low, double b_high,
                        double level) {
  if (!(a > 0) || !(b > 0)) return {};
  // A median without a usable interval has no known precision: no estimate, rather than an
  // exact one.
  const double se =
      std::hypot(logStandardError(a_low, a_high, level), logStandardError(b_low, b_high, level));
  if (std::isnan(se)) return {};
  const double z = normalQuantile((1 + level) / 2), r = a / b;
  return {true, r, r * std::exp(-z * se), r * std::exp(z * se)};
}

Matrix buildMatrix(const std::vector<RunData>& runs, const MatrixOptions& o) {
  if (runs.size() < 2)
    throw UsageError("matrix needs two or more run directories (runs of one suite on different stacks)");
  std::set<std::string> seen;
  for (const RunData& run : runs) {
    std::error_code ec;
    std::filesystem::path canonical = std::filesystem::weakly_canonical(run.dir, ec);
    if (!canonical.has_filename()) canonical = canonical.parent_path();  // "dir/" is "dir"
    if (!seen.insert(ec ? run.dir : canonical.string()).second)
      throw UsageError("run directory '" + run.dir + "' is given twice; give each stack's run once");
  }
  Matrix m;
  m.level = o.level;
  m.renderers = renderersOf(runs);
  const std::vector<std::string> names = commonNames(runs, m.notes);
  if (names.empty())
    throw UsageError(
        "the runs have no config in common; give runs of the same suite (`texbench run --suite ...`)");
  noteDifferences(m.renderers, m.notes);

  std::vector<std::map<std::string, const ConfigResult*>> index;
  for (const RunData& run : runs) index.push_back(resultsByName(run));
  // A group's first member in the first run's file order, whether or not every run has it:
  // its members' ratios are to that config.
  std::vector<std::map<int, std::string>> firsts(runs.size());
  for (std::size_t k = 0; k < runs.size(); ++k)
    for (const ConfigResult& r : runs[k].results)
      if (r.spec.group >= 0) firsts[k].try_emplace(r.spec.group, r.spec.name);
  std::map<int, std::string>& first_of_group = firsts[0];
  for (const std::string& name : names) {
    const ConfigResult& first = *lookup(index[0], name);
    MatrixRow row{name,
                  first.spec.technique,
                  first.form,
                  first.spec.mesh,
                  first.spec.texture,
                  first.spec.view,
                  first.tessellation,
                  "",
                  true,
                  {}};
    if (first.spec.group >= 0 && first_of_group[first.spec.group] != name) {
      row.group_first = first_of_group[first.spec.group];
      row.ranked = false;
    }
    for (std::size_t k = 0; k < runs.size(); ++k) {
      const ConfigResult& r = *lookup(index[k], name);
      row.cells.push_back(cellOf(r));
      // A run whose group starts with another config (another suite file, a --filter) measured
      // its ratio against that one: not the same statement, so none here.
      const bool same_first = r.spec.group >= 0 && firsts[k][r.spec.group] == row.group_first;
      if (!row.group_first.empty() && same_first && r.status == Status::ok && r.ratio > 0)
        row.cells.back().ratio = {true, r.ratio, r.ratio_ci_low, r.ratio_ci_high};
    }
    m.rows.push_back(std::move(row));
  }
  m.reference = chooseReference(m.rows, o.reference);
  fillRelative(m, o.level);
  fillRanks(m);
  for (std::size_t a = 0; a < m.renderers.size(); ++a)
    for (std::size_t b = a + 1; b < m.renderers.size(); ++b) m.agreement.push_back(agreementOf(m, a, b, o));
  m.findings = matrixFindings(m);
  return m;
}

}  // namespace texbench
