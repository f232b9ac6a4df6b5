#include "analysis/frontier.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <numeric>
#include <set>
#include <tuple>

#include "suite/config_spec.hpp"

namespace texbench {

std::string_view overViewsName(OverViews o) { return o == OverViews::worst ? "worst" : "mean"; }

std::vector<ParetoMark> paretoMarks(const std::vector<double>& cost, const std::vector<double>& quality) {
  const std::size_t n = cost.size();
  std::vector<ParetoMark> marks(n);
  std::vector<int> order(n);
  std::iota(order.begin(), order.end(), 0);
  // Cheapest first, the best of equal costs first, then the order given: a sweep sees every
  // cheaper point before a point, and a group of equal costs together.
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
    return cost[a] != cost[b] ? cost[a] < cost[b] : quality[a] > quality[b];
  });
  std::vector<int> frontier;  // by cost; qualities rise strictly from one cost to the next
  double best_cheaper = -std::numeric_limits<double>::infinity();
  for (std::size_t start = 0; start < n;) {
    std::size_t end = start;
    while (end < n && cost[order[end]] == cost[order[start]]) ++end;
    // The group's best (its first) is on the frontier unless a cheaper point is as good; the
    // rest of the group are either its equals (tied) or dominated by it.
    const double top = quality[order[start]];
    std::vector<int> tied;
    if (top > best_cheaper)
      for (std::size_t k = start; k < end && quality[order[k]] == top; ++k) tied.push_back(order[k]);
    for (const int i : tied) {
      marks[i].on_frontier = true;
      // The first kMaxTiedNames others (by index): a group of k ties would otherwise hold k^2.
      for (const int j : tied)
        if (j != i && marks[i].tied_with.size() < kMaxTiedNames) marks[i].tied_with.push_back(j);
      std::sort(marks[i].tied_with.begin(), marks[i].tied_with.end());
    }
    if (!tied.empty()) frontier.push_back(*std::min_element(tied.begin(), tied.end()));
    best_cheaper = std::max(best_cheaper, top);
    start = end;
  }
  for (std::size_t i = 0; i < n; ++i) {
    if (marks[i].on_frontier) continue;
    // The first frontier point as good: its cost is no more than this one's (some frontier
    // point dominates it, and every one before that is worse).
    const auto it = std::lower_bound(frontier.begin(), frontier.end(), quality[i],
                                     [&](int f, double q) { return quality[f] < q; });
    marks[i].dominated_by = it == frontier.end() ? -1 : *it;
  }
  return marks;
}

namespace {

using GroupKey = std::tuple<std::string, std::string, std::string>;  // source, scene, view

// Rows of one (source, scene, view), marked and ordered by cost.
void markGroup(std::vector<FrontierPoint> points, std::vector<FrontierRow>& out) {
  std::stable_sort(points.begin(), points.end(), [](const FrontierPoint& a, const FrontierPoint& b) {
    if (a.cost != b.cost) return a.cost < b.cost;
    if (a.psnr_db != b.psnr_db) return a.psnr_db > b.psnr_db;
    return a.name < b.name;
  });
  std::vector<double> cost, quality;
  for (const FrontierPoint& p : points) cost.push_back(p.cost), quality.push_back(p.psnr_db);
  const std::vector<ParetoMark> marks = paretoMarks(cost, quality);
  for (std::size_t i = 0; i < points.size(); ++i) {
    FrontierRow row{points[i], marks[i].on_frontier};
    if (marks[i].dominated_by >= 0) row.dominated_by = points[marks[i].dominated_by].name;
    // At most kMaxTiedNames of them: a group of k equal points would otherwise write k^2 names.
    for (std::size_t n = 0; n < marks[i].tied_with.size() && n < kMaxTiedNames; ++n)
      row.tied_with += (row.tied_with.empty() ? "" : "|") + points[marks[i].tied_with[n]].name;  // no name holds a |
    out.push_back(std::move(row));
  }
}

// A config over every view its (source, scene) was measured at: cost the mean, PSNR and SSIM
// summarised both ways, the frontier's by `over`.
FrontierPoint summary(const std::vector<const FrontierPoint*>& at_views, OverViews over) {
  FrontierPoint s = *at_views.front();
  s.view = "all";
  s.name = nameWithoutField(s.name, "view");
  s.cost_low = s.cost_high = -1;
  double cost = 0, psnr_sum = 0, ssim_sum = 0;
  s.psnr_worst_db = std::numeric_limits<double>::infinity();
  double ssim_worst = std::numeric_limits<double>::infinity();
  for (const FrontierPoint* p : at_views) {
    cost += p->cost;
    psnr_sum += p->psnr_db;
    ssim_sum += p->ssim;
    s.psnr_worst_db = std::min(s.psnr_worst_db, p->psnr_db);
    ssim_worst = std::min(ssim_worst, p->ssim);
  }
  const double n = static_cast<double>(at_views.size());
  s.views = static_cast<int>(at_views.size());
  s.cost = cost / n;
  s.psnr_mean_db = psnr_sum / n;
  s.psnr_db = over == OverViews::worst ? s.psnr_worst_db : s.psnr_mean_db;
  s.ssim = over == OverViews::worst ? ssim_worst : ssim_sum / n;
  return s;
}

double viewNumber(const std::string& v) { return v == "all" ? 1e9 : std::strtod(v.c_str(), nullptr); }

}  // namespace

FrontierReport buildFrontier(std::vector<FrontierPoint> points, std::vector<FrontierLeftOut> left_out,
                             OverViews over_views) {
  FrontierReport report;
  report.over_views = over_views;
  report.left_out = std::move(left_out);
  std::map<GroupKey, std::vector<FrontierPoint>> groups;
  std::vector<GroupKey> order;
  std::set<std::string> views;
  for (const FrontierPoint& p : points) {
    if (std::find(report.sources.begin(), report.sources.end(), p.source) == report.sources.end())
      report.sources.push_back(p.source);
    GroupKey key{p.source, p.scene, p.view};
    if (groups.try_emplace(key).second) order.push_back(key);
    views.insert(p.view);
  }
  // The summary over views, per (source, scene): the configs that every view of it has.
  std::map<std::pair<std::string, std::string>, std::set<std::string>> scene_views;
  std::map<GroupKey, std::vector<const FrontierPoint*>> by_config;  // (source, scene, name without view)
  std::vector<GroupKey> config_order;
  for (const FrontierPoint& p : points) {
    scene_views[{p.source, p.scene}].insert(p.view);
    GroupKey key{p.source, p.scene, nameWithoutField(p.name, "view")};
    auto [it, inserted] = by_config.try_emplace(key);
    if (inserted) config_order.push_back(key);
    it->second.push_back(&p);
  }
  std::map<GroupKey, std::vector<FrontierPoint>> summaries;
  for (const GroupKey& key : config_order) {
    const std::set<std::string>& want = scene_views[{std::get<0>(key), std::get<1>(key)}];
    if (want.size() < 2) continue;  // one view: its frontier is the summary
    std::vector<const FrontierPoint*>& at = by_config[key];
    std::set<std::string> have;
    for (const FrontierPoint* p : at) have.insert(p->view);
    if (have.size() != at.size()) continue;  // a name twice at one view cannot happen: readers refuse it
    if (have != want) {
      std::string missing;
      for (const std::string& v : want)
        if (!have.count(v)) missing += (missing.empty() ? "" : ", ") + v;
      report.left_out.push_back({std::get<0>(key), std::get<2>(key),
                                 "not over all views: none at view " + missing + " (no summary over the views)"});
      continue;
    }
    std::sort(at.begin(), at.end(), [](auto* a, auto* b) { return viewNumber(a->view) < viewNumber(b->view); });
    summaries[{std::get<0>(key), std::get<1>(key), "all"}].push_back(summary(at, over_views));
  }
  // The points into their groups, moved: each is held once (a run of 10^5 configs, issue 47).
  by_config.clear();
  for (FrontierPoint& p : points) {
    const GroupKey key{p.source, p.scene, p.view};
    groups[key].push_back(std::move(p));
  }
  std::vector<FrontierPoint>().swap(points);
  // Sources in the order given; within one, scenes as they came; views in number order, then all.
  for (const std::string& source : report.sources) {
    std::vector<std::string> scenes;
    for (const GroupKey& k : order)
      if (std::get<0>(k) == source && std::find(scenes.begin(), scenes.end(), std::get<1>(k)) == scenes.end())
        scenes.push_back(std::get<1>(k));
    for (const std::string& scene : scenes) {
      std::vector<std::string> keyed;
      for (const GroupKey& k : order)
        if (std::get<0>(k) == source && std::get<1>(k) == scene) keyed.push_back(std::get<2>(k));
      std::sort(keyed.begin(), keyed.end(), [](auto& a, auto& b) { return viewNumber(a) < viewNumber(b); });
      for (const std::string& view : keyed) markGroup(std::move(groups[{source, scene, view}]), report.rows);
      if (auto it = summaries.find({source, scene, "all"}); it != summaries.end()) {
        markGroup(std::move(it->second), report.rows);
        views.insert("all");
      }
    }
  }
  report.views.assign(views.begin(), views.end());
  std::sort(report.views.begin(), report.views.end(),
            [](auto& a, auto& b) { return viewNumber(a) < viewNumber(b); });
  return report;
}

std::optional<CheapestReaching> cheapestReaching(const FrontierReport& report, const std::string& source,
                                                 const std::string& scene, const std::string& view, double min_psnr) {
  CheapestReaching c;
  const auto better = [](const FrontierRow* a, const FrontierRow& b) {
    if (a == nullptr) return true;
    if (b.point.cost != a->point.cost) return b.point.cost < a->point.cost;
    if (b.point.psnr_db != a->point.psnr_db) return b.point.psnr_db > a->point.psnr_db;
    return b.point.name < a->point.name;
  };
  for (const FrontierRow& r : report.rows)
    if (r.point.source == source && r.point.scene == scene && r.point.view == view && r.point.psnr_db >= min_psnr &&
        better(c.best, r))
      c.best = &r;
  if (c.best == nullptr) return std::nullopt;
  for (const FrontierRow& r : report.rows)
    if (r.point.source == source && r.point.scene == scene && r.point.view == view && r.point.psnr_db >= min_psnr &&
        r.point.technique != c.best->point.technique && better(c.next_technique, r))
      c.next_technique = &r;
  return c;
}

std::vector<FrontierKey> frontierKeys(const FrontierReport& report) {
  std::vector<FrontierKey> keys;
  for (const FrontierRow& r : report.rows)
    if (keys.empty() || keys.back().source != r.point.source || keys.back().scene != r.point.scene ||
        keys.back().view != r.point.view)
      keys.push_back({r.point.source, r.point.scene, r.point.view});
  return keys;
}

}  // namespace texbench
