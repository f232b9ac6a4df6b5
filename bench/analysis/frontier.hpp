#pragma once
// The quality and cost frontier (`texbench frontier`): for each cost source (the run's renderer,
// each compile target) the configs that no other config beats on both cost and fidelity, per
// view and over the views. Pure: points in, marks out. analysis/frontier_sources.cpp makes the
// points from a run and a compile dir; analysis/frontier_report.cpp writes and reads them.
#include <optional>
#include <string>
#include <vector>

namespace texbench {

// Which way a config's PSNR over several views is summarised: its worst view (default: a
// technique has to hold up at the grazing view too, where the techniques part) or the mean.
enum class OverViews { worst, mean };
std::string_view overViewsName(OverViews o);

// One config as one cost source sees it.
struct FrontierPoint {
  std::string source;     // the run's renderer ("llvmpipe (egl)") or a compile target ("tgl")
  std::string cost_unit;  // "ms/frame"; "cycles/pixel", "throughput/pixel", "instructions/pixel"
  std::string scene;      // what the config shades, the same for every point it is compared to
  std::string view;       // "45"; "all" for the summary over views
  std::string name;       // the config's name (over views: without its view field)
  std::string technique, form;
  int linear_steps = 0, binary_steps = 0;  // 0 where the technique has none
  std::string budget;     // what buys quality, in words: "16+5", "16", "tess 64", "level 8", ""
  double budget_rank = 0; // orders a technique's ladder (more work, higher)
  double cost = 0;        // > 0, finite
  double cost_low = -1, cost_high = -1;  // its 95% interval where the source has one; -1: none
  double psnr_db = 0;     // may be +inf (identical to the reference); per view, or the summary
  double ssim = 0;
  double psnr_mean_db = 0, psnr_worst_db = 0;  // over the views (per view: psnr_db both)
  int views = 1;
};

// A config a source could not place, and why (no fidelity, failed, no estimate, ...).
struct FrontierLeftOut {
  std::string source, name, reason;
};

// The most configs a frontier row names as tied with it (tied_with): a thousand equal points
// would otherwise name each other a million times.
inline constexpr std::size_t kMaxTiedNames = 16;

struct FrontierRow {
  FrontierPoint point;
  bool on_frontier = false;
  std::string dominated_by;  // off the frontier: the cheapest frontier config at least as good
  std::string tied_with;     // on it: configs of the same cost and PSNR, |-separated ("" when none)
};

// Lower cost and higher quality are better. A point is dominated when another costs no more and
// is no worse, and is better on one; two points equal on both are tied and neither dominates
// (both are on the frontier, each naming the other). Off the frontier, dominated_by is the
// cheapest frontier point whose quality is at least the point's (the first of equals given).
// Every value must be comparable: no NaN (the caller leaves those out); +inf quality is the best.
struct ParetoMark {
  bool on_frontier = false;
  int dominated_by = -1;
  std::vector<int> tied_with;
};
std::vector<ParetoMark> paretoMarks(const std::vector<double>& cost, const std::vector<double>& quality);

struct FrontierReport {
  OverViews over_views = OverViews::worst;
  std::vector<std::string> sources;  // in the order given
  std::vector<std::string> views;    // the per-view frontiers' views, then "all" where made
  std::vector<FrontierRow> rows;     // grouped by source, scene and view; by cost within
  std::vector<FrontierLeftOut> left_out;
};

// The frontier of every (source, scene, view) of `points` (per-view points), and of the summary
// over the views of each config that every view has (a config missing from a view is left out
// of the summary, said). `left_out` is carried into the report.
FrontierReport buildFrontier(std::vector<FrontierPoint> points, std::vector<FrontierLeftOut> left_out,
                             OverViews over_views);

// The cheapest config of (source, scene, view) whose PSNR reaches `min_psnr`, and the cheapest
// of every other technique that reaches it (the runner-up), when there is one.
struct CheapestReaching {
  const FrontierRow* best = nullptr;
  const FrontierRow* next_technique = nullptr;
};
std::optional<CheapestReaching> cheapestReaching(const FrontierReport& report, const std::string& source,
                                                 const std::string& scene, const std::string& view, double min_psnr);

// The (source, scene, view) keys in the report's order.
struct FrontierKey {
  std::string source, scene, view;
};
std::vector<FrontierKey> frontierKeys(const FrontierReport& report);

}  // namespace texbench
