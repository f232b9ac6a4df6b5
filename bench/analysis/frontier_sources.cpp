#include "analysis/frontier_sources.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <tuple>

#include "compile/vendor_cost.hpp"
#include "report/csv.hpp"
#include "suite/config_spec.hpp"

namespace texbench {
namespace {

// The fields a config name may hold that are not a technique's parameter (config_spec.cpp's
// order); the ones that change the height field or how it is seen make the scene.
constexpr std::string_view kSceneFields[] = {"mapping", "texture-size", "scale"};
constexpr std::string_view kConfigFields[] = {"mesh", "tess", "mapping", "texture", "texture-size",
                                              "steps", "form", "view", "shadow", "scale"};

// What one config is, whoever prices it: the run's fidelity, its scene and its budget.
FrontierPoint pointOf(const ConfigResult& r) {
  FrontierPoint p;
  p.scene = r.spec.mesh + ", " + r.spec.texture + (r.shadow ? ", shadow" : "");
  for (const std::string_view f : kSceneFields)
    if (const std::string v = nameField(r.spec.name, f); !v.empty()) p.scene += ", " + std::string(f) + "=" + v;
  p.view = formatNumber(r.spec.view, "%g");
  p.name = r.spec.name;
  p.technique = r.spec.technique;
  p.form = r.form;
  p.linear_steps = r.linear_steps;
  p.binary_steps = r.binary_steps;
  if (r.linear_steps > 0) {
    // A march's budget is its steps; "L+B" wherever it has a binary search (16,0 included).
    const bool binary = r.binary_steps > 0 || nameField(r.spec.name, "steps").find(',') != std::string::npos;
    p.budget = std::to_string(r.linear_steps) + (binary ? "+" + std::to_string(r.binary_steps) : "");
    p.budget_rank = r.linear_steps + r.binary_steps;
  } else {
    // Otherwise what the name sets beyond the scene: the tessellation and the technique's own
    // parameters (tess-displacement's level), which is what buys its quality.
    double rank = 1;
    for (const auto& [key, value] : nameFields(r.spec.name)) {
      const bool config_field = std::find(std::begin(kConfigFields), std::end(kConfigFields), key) != std::end(kConfigFields);
      if (key != "tess" && config_field) continue;
      p.budget += (p.budget.empty() ? "" : ", ") + key + " " + value;
      rank *= std::fabs(std::strtod(value.c_str(), nullptr));
    }
    p.budget_rank = p.budget.empty() ? 0 : rank;
  }
  p.psnr_db = p.psnr_mean_db = p.psnr_worst_db = r.psnr_db;
  p.ssim = r.ssim;
  return p;
}

// Why a config of the run has no place on any frontier ("" when it has one).
std::string unpriced(const ConfigResult& r) {
  if (r.status == Status::failed) return "failed: " + r.error;
  if (r.status == Status::skipped) return "skipped: " + r.error;
  if (!r.has_fidelity) return "no PSNR in the run (no height field, or a mesh --fidelity does not measure)";
  if (std::isnan(r.psnr_db) || r.psnr_db == -std::numeric_limits<double>::infinity()) return "PSNR is not a number";
  return "";
}

}  // namespace

FrontierInputs runSource(const RunData& run, const std::string& label, RunCost cost) {
  FrontierInputs in;
  in.points.reserve(run.results.size());
  const bool rel = cost == RunCost::rel_cost;
  for (const ConfigResult& r : run.results) {
    if (const std::string why = unpriced(r); !why.empty()) {
      in.left_out.push_back({label, r.spec.name, why});
      continue;
    }
    if (!(r.median_ms > 0)) {
      in.left_out.push_back({label, r.spec.name, "no frame time"});
      continue;
    }
    if (rel && !(r.rel_cost > 0)) {
      in.left_out.push_back({label, r.spec.name, "no rel_cost (a run written before relative costs)"});
      continue;
    }
    FrontierPoint p = pointOf(r);
    p.source = label;
    p.cost_unit = rel ? "x run mean" : "ms/frame";
    p.cost = rel ? r.rel_cost : r.median_ms;
    p.cost_low = rel ? r.rel_ci_low : r.ci_low_ms;
    p.cost_high = rel ? r.rel_ci_high : r.ci_high_ms;
    in.points.push_back(std::move(p));
  }
  return in;
}

FrontierInputs compileSources(const RunData& run, const std::vector<std::string>& targets,
                              const std::vector<CompileRow>& rows, const std::vector<PixelEstimate>& estimates) {
  const std::vector<bool> primary = primaryPrograms(rows);
  // (name, target), and (name without its view, target): a program does not depend on the view,
  // so a compile of one view (--filter view=45) prices the run's every view.
  std::map<std::pair<std::string, std::string>, std::vector<std::size_t>> by_config, by_program;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    by_config[{rows[i].name, rows[i].target}].push_back(i);
    auto& same = by_program[{nameWithoutField(rows[i].name, "view"), rows[i].target}];
    if (same.empty() || rows[same.front()].name == rows[i].name) same.push_back(i);
  }
  std::map<std::pair<std::string, std::string>, const PixelEstimate*> estimate;  // the narrowest width's
  for (const PixelEstimate& e : estimates) {
    const PixelEstimate*& at = estimate[{e.name, e.target}];
    if (at == nullptr || threadWidth(e.simd) < threadWidth(at->simd)) at = &e;
  }
  FrontierInputs in;
  for (const std::string& target : targets) {
    for (const ConfigResult& r : run.results) {
      if (!unpriced(r).empty()) continue;  // said once, under the run's own source
      const auto leave = [&](const std::string& why) { in.left_out.push_back({target, r.spec.name, why}); };
      const std::vector<std::size_t>* programs = nullptr;
      if (const auto exact = by_config.find({r.spec.name, target}); exact != by_config.end())
        programs = &exact->second;
      else if (const auto any_view = by_program.find({nameWithoutField(r.spec.name, "view"), target});
               any_view != by_program.end())
        programs = &any_view->second;
      if (programs == nullptr) {
        leave("not in the compile dir");
        continue;
      }
      const CompileRow& first = rows[programs->front()];
      if (first.status == CompileStatus::failed || first.status == CompileStatus::skipped) {
        leave(std::string(compileStatusName(first.status)) + " on " + target + ": " + first.note);
        continue;
      }
      const CostFigure figure = costFigure(first.vendor);
      const auto e = estimate.find({r.spec.name, target});
      double cost = 0;
      std::string why;
      if (r.linear_steps > 0) {
        // A march's loop is priced at the steps it takes, never from a loop's static figure
        // (Intel's counts every loop as 10 iterations).
        if (e == estimate.end())
          why = "no estimate per pixel on " + target + " (compile an unrolled step ladder with --steps-from RUN)";
        else
          cost += e->second->cost_per_pixel;
      }
      bool fragment = r.linear_steps > 0 && why.empty();
      for (const std::size_t i : *programs) {
        const CompileRow& c = rows[i];
        if (!why.empty()) break;
        if (!primary[i] || c.status != CompileStatus::ok || c.stage.empty()) continue;
        const bool is_fragment = c.stage == "fragment";
        if (is_fragment && r.linear_steps > 0) continue;  // the estimate's
        if (!c.has_stats || !hasCost(c.stats, c.vendor)) {
          why = target + "'s " + c.stage + " program has no " + std::string(figure.unit) + " figure";
          break;
        }
        const double per_thread = static_cast<double>(c.stats.get(figure.stat)) / threadWidth(c.simd);
        if (is_fragment) {
          cost += per_thread;
          fragment = true;
          continue;
        }
        // Another stage runs per vertex (or per tessellated vertex): amortised per fragment.
        const std::int64_t invocations = c.stage == "tess_evaluation" ? r.tess_evaluations : r.vertices_shaded;
        if (r.fragments <= 0 || invocations < 0) {
          why = "no work counts in the run (fragments, vertices) to amortise the " + c.stage + " stage over";
          break;
        }
        cost += per_thread * static_cast<double>(invocations) / static_cast<double>(r.fragments);
      }
      if (why.empty() && !fragment) why = "no fragment program compiled on " + target;
      if (why.empty() && !(cost > 0)) why = "a cost of " + formatNumber(cost, "%.4g") + " on " + target;
      if (!why.empty()) {
        leave(why);
        continue;
      }
      FrontierPoint p = pointOf(r);
      p.source = target;
      p.cost_unit = std::string(figure.unit) + "/pixel";
      p.cost = cost;
      in.points.push_back(std::move(p));
    }
  }
  return in;
}

}  // namespace texbench
