#include "compile/step_costs.hpp"

#include "compile/vendor_cost.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <set>
#include <stdexcept>
#include <tuple>

#include "report/csv.hpp"

namespace texbench {
namespace {

// Solves the 3x3 (or 2x2) normal equations by Gaussian elimination with partial pivoting.
template <std::size_t N>
std::array<double, N> solve(std::array<std::array<double, N + 1>, N> m) {
  for (std::size_t c = 0; c < N; ++c) {
    std::size_t pivot = c;
    for (std::size_t r = c + 1; r < N; ++r)
      if (std::abs(m[r][c]) > std::abs(m[pivot][c])) pivot = r;
    std::swap(m[c], m[pivot]);
    if (std::abs(m[c][c]) < 1e-12) throw std::invalid_argument("the step budgets do not determine a fit");
    for (std::size_t r = 0; r < N; ++r) {
      if (r == c) continue;
      const double f = m[r][c] / m[c][c];
      for (std::size_t k = c; k <= N; ++k) m[r][k] -= f * m[c][k];
    }
  }
  std::array<double, N> x{};
  for (std::size_t i = 0; i < N; ++i) x[i] = m[i][N] / m[i][i];
  return x;
}

std::string budget(int l, int b) { return std::to_string(l) + "," + std::to_string(b); }

// A series: everything of a row but its budget.
using SeriesKey = std::tuple<std::string, std::string, std::string, int, std::string, std::string>;

}  // namespace

StepFit fitSteps(const std::vector<int>& linear, const std::vector<int>& binary, const std::vector<double>& y) {
  const std::set<int> ls(linear.begin(), linear.end()), bs(binary.begin(), binary.end());
  const bool two = bs.size() > 1;
  if (ls.size() + bs.size() < 3) throw std::invalid_argument("fewer than two step budgets");
  StepFit f;
  const std::size_t n = y.size();
  if (two) {
    std::array<std::array<double, 4>, 3> m{};
    for (std::size_t i = 0; i < n; ++i) {
      const std::array<double, 3> x{1.0, double(linear[i]), double(binary[i])};
      for (std::size_t r = 0; r < 3; ++r) {
        for (std::size_t c = 0; c < 3; ++c) m[r][c] += x[r] * x[c];
        m[r][3] += x[r] * y[i];
      }
    }
    const auto s = solve<3>(m);
    f = {s[0], s[1], s[2], 0};
  } else {
    std::array<std::array<double, 3>, 2> m{};
    for (std::size_t i = 0; i < n; ++i) {
      const std::array<double, 2> x{1.0, double(linear[i])};
      for (std::size_t r = 0; r < 2; ++r) {
        for (std::size_t c = 0; c < 2; ++c) m[r][c] += x[r] * x[c];
        m[r][2] += x[r] * y[i];
      }
    }
    const auto s = solve<2>(m);
    f = {s[0], s[1], 0, 0};
  }
  double ss = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const double e = y[i] - (f.base + f.per_linear * linear[i] + f.per_binary * binary[i]);
    ss += e * e;
  }
  f.residual = std::sqrt(ss / static_cast<double>(n));
  return f;
}

StepCostReport stepCosts(const std::vector<CompileRow>& rows) {
  std::map<SeriesKey, std::vector<const CompileRow*>> series;
  std::vector<SeriesKey> order;
  // A config's identity without its budget: its name with the steps field taken out.
  for (const CompileRow& r : rows) {
    // The unrolled form only: straight-line code, whose cycles are comparable (a loop form's are
    // Mesa's 10-iteration weighting, and a const loop is unrolled only up to the compiler's limit).
    if (r.status != CompileStatus::ok || !r.has_stats || r.linear_steps <= 0 || r.form != "unrolled") continue;
    const SeriesKey key{r.target, r.technique, r.form, r.pass, r.stage, r.simd};
    auto [it, fresh] = series.try_emplace(key);
    if (fresh) order.push_back(key);
    it->second.push_back(&r);
  }
  // Dropped widths by target, technique and form, for the SIMD8 series' "dropped from".
  std::map<std::tuple<std::string, std::string, std::string, std::string>, std::vector<std::pair<int, int>>> dropped;
  for (const CompileRow& r : rows)
    if (r.status == CompileStatus::dropped && r.stage == "fragment")
      dropped[{r.target, r.technique, r.form, r.simd}].push_back({r.linear_steps, r.binary_steps});
  StepCostReport report;
  for (const SeriesKey& key : order) {
    std::vector<const CompileRow*> s = series[key];
    std::sort(s.begin(), s.end(), [](const CompileRow* a, const CompileRow* b) {
      return std::tie(a->linear_steps, a->binary_steps) < std::tie(b->linear_steps, b->binary_steps);
    });
    // One point a budget (a ladder line may repeat a budget on another mesh or view: the first).
    s.erase(std::unique(s.begin(), s.end(), [](const CompileRow* a, const CompileRow* b) {
              return a->linear_steps == b->linear_steps && a->binary_steps == b->binary_steps;
            }), s.end());
    // One point more than the fit has unknowns, at least: three budgets always fit base, linear
    // and binary exactly, and would say nothing of how straight the line is (the residual).
    std::set<int> binaries;
    for (const CompileRow* r : s) binaries.insert(r->binary_steps);
    if (s.size() < (binaries.size() > 1 ? 5u : 4u)) continue;
    std::vector<int> l, b;
    std::vector<double> inst, cyc, cost;
    const std::string& vendor = s.front()->vendor;
    const CostFigure figure = costFigure(vendor);
    StepCostRow out{std::get<0>(key), vendor, std::get<1>(key), std::get<2>(key), std::get<4>(key), std::get<5>(key)};
    out.cost_unit = std::string(figure.unit);
    out.has_cycles = true;
    bool has_cost = true;
    for (const CompileRow* r : s) {
      l.push_back(r->linear_steps);
      b.push_back(r->binary_steps);
      inst.push_back(static_cast<double>(r->stats.instructions));
      cyc.push_back(static_cast<double>(r->stats.cycles));
      cost.push_back(static_cast<double>(r->stats.get(figure.stat)));
      out.has_cycles = out.has_cycles && r->stats.has(Stat::cycles);
      has_cost = has_cost && r->stats.has(figure.stat);
      if (r->stats.spills > 0 && out.spills_from.empty()) out.spills_from = budget(r->linear_steps, r->binary_steps);
    }
    if (!has_cost) continue;  // a series whose compiler did not give its figure at every budget
    try {
      out.instructions = fitSteps(l, b, inst);
      if (out.has_cycles) out.cycles = fitSteps(l, b, cyc);
      out.cost = fitSteps(l, b, cost);
    } catch (const std::invalid_argument&) {
      continue;  // every point one budget in disguise: nothing to fit
    }
    out.points = static_cast<int>(s.size());
    out.min_linear = l.front();
    out.max_linear = l.back();
    if (out.stage == "fragment" && out.simd == "8") {
      for (auto [width, field] : {std::pair{"16", &out.simd16_dropped_from}, std::pair{"32", &out.simd32_dropped_from}}) {
        auto d = dropped[{out.target, out.technique, out.form, width}];
        if (d.empty()) continue;
        const auto least = *std::min_element(d.begin(), d.end());
        *field = budget(least.first, least.second);
      }
    }
    report.rows.push_back(std::move(out));
  }
  return report;
}

std::string stepCostsCsv(const StepCostReport& report) {
  std::string text = csvRow({"target", "technique", "form", "stage", "simd", "points", "min_linear", "max_linear",
                             "instructions_base", "instructions_per_linear", "instructions_per_binary",
                             "instructions_residual", "cycles_base", "cycles_per_linear", "cycles_per_binary",
                             "cycles_residual", "spills_from", "simd16_dropped_from", "simd32_dropped_from", "vendor",
                             "cost_unit", "cost_base", "cost_per_linear", "cost_per_binary", "cost_residual"});
  const auto n = [](double v) { return formatNumber(std::abs(v) < 1e-9 ? 0.0 : v, "%.4g"); };
  for (const StepCostRow& r : report.rows) {
    const auto c = [&](double v) { return r.has_cycles ? n(v) : std::string(); };  // Intel's alone
    text += csvRow({r.target, r.technique, r.form, r.stage, r.simd, std::to_string(r.points), std::to_string(r.min_linear),
                    std::to_string(r.max_linear), n(r.instructions.base), n(r.instructions.per_linear),
                    n(r.instructions.per_binary), n(r.instructions.residual), c(r.cycles.base), c(r.cycles.per_linear),
                    c(r.cycles.per_binary), c(r.cycles.residual), r.spills_from, r.simd16_dropped_from,
                    r.simd32_dropped_from, r.vendor, r.cost_unit, n(r.cost.base), n(r.cost.per_linear),
                    n(r.cost.per_binary), n(r.cost.residual)});
  }
  return text;
}

}  // namespace texbench
