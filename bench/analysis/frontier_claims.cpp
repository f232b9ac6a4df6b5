#include "analysis/frontier_claims.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

#include "report/csv.hpp"

namespace texbench {
namespace {

// The keys each source's page shows: the summary over views where it has one, else each view.
std::vector<FrontierKey> shownKeys(const FrontierReport& report) {
  const std::vector<FrontierKey> keys = frontierKeys(report);
  std::set<std::pair<std::string, std::string>> summarised;
  for (const FrontierKey& k : keys)
    if (k.view == "all") summarised.insert({k.source, k.scene});
  std::vector<FrontierKey> out;
  for (const FrontierKey& k : keys)
    if (k.view == "all" || !summarised.count({k.source, k.scene})) out.push_back(k);
  return out;
}

std::vector<const FrontierRow*> rowsOf(const FrontierReport& report, const FrontierKey& k) {
  std::vector<const FrontierRow*> out;
  for (const FrontierRow& r : report.rows)
    if (r.point.source == k.source && r.point.scene == k.scene && r.point.view == k.view) out.push_back(&r);
  return out;
}

std::string db(double v) { return std::isinf(v) ? "exact" : formatNumber(v, "%.2f") + " dB"; }
std::string cost(const FrontierPoint& p) { return formatNumber(p.cost, "%.4g") + " " + p.cost_unit; }
std::string where(const FrontierKey& k) {
  return k.scene + (k.view == "all" ? ", over views" : ", view " + k.view);
}

void neverOnFrontier(const FrontierReport& report, const std::vector<FrontierKey>& keys,
                     std::vector<FrontierFinding>& out) {
  std::vector<std::string> techniques;
  std::set<std::string> on;
  for (const FrontierKey& k : keys)
    for (const FrontierRow* r : rowsOf(report, k)) {
      if (std::find(techniques.begin(), techniques.end(), r->point.technique) == techniques.end())
        techniques.push_back(r->point.technique);
      if (r->on_frontier) on.insert(r->point.technique);
    }
  for (const std::string& t : techniques) {
    if (on.count(t)) continue;
    // Its best-PSNR config where it was first seen, and what beats it there.
    for (const FrontierKey& k : keys) {
      const FrontierRow* best = nullptr;
      for (const FrontierRow* r : rowsOf(report, k))
        if (r->point.technique == t && (best == nullptr || r->point.psnr_db > best->point.psnr_db)) best = r;
      if (best == nullptr) continue;
      const FrontierRow* by = nullptr;
      for (const FrontierRow* r : rowsOf(report, k))
        if (r->point.name == best->dominated_by) by = r;
      std::string figures = "on " + k.source + ", " + where(k) + ": its best, " + best->point.name + " (" +
                            db(best->point.psnr_db) + ", " + cost(best->point) + ")";
      if (by != nullptr)
        figures += ", is beaten by " + by->point.name + " (" + db(by->point.psnr_db) + ", " + cost(by->point) + ")";
      // A view's own frontier may still hold it where the summary over views does not.
      std::string at_views;
      std::set<std::string> seen;
      for (const FrontierRow& r : report.rows)
        if (r.on_frontier && r.point.technique == t && r.point.view != "all" &&
            seen.insert(r.point.source + " " + r.point.view).second && seen.size() <= 4)
          at_views += (at_views.empty() ? "" : ", ") + r.point.source + " at view " + r.point.view;
      if (!at_views.empty()) figures += "; on a single view's frontier: " + at_views + (seen.size() > 4 ? ", ..." : "");
      const bool summaries = std::any_of(keys.begin(), keys.end(), [](const FrontierKey& x) { return x.view == "all"; });
      out.push_back({"never-on-frontier", "", "",
                     t + " is on no source's frontier in any scene" +
                         (summaries ? std::string(" over the views (") + std::string(overViewsName(report.over_views)) +
                                          " view's PSNR)"
                                    : std::string()) +
                         ": another technique is as good for no more",
                     figures});
      break;
    }
  }
}

// One ladder: a technique's configs of one form in one scene, by budget.
struct Ladder {
  std::vector<const FrontierRow*> rows;  // by budget_rank
};

void knees(const FrontierReport& report, const std::vector<FrontierKey>& keys, std::vector<FrontierFinding>& out) {
  // (scene, technique) -> per source its ladder (of its first form seen: forms share the image).
  std::map<std::pair<std::string, std::string>, std::vector<std::pair<std::string, Ladder>>> ladders;
  std::vector<std::pair<std::string, std::string>> order;
  for (const FrontierKey& k : keys) {
    std::map<std::string, Ladder> by_technique;
    std::map<std::string, std::string> form_of;
    for (const FrontierRow* r : rowsOf(report, k)) {
      if (r->point.budget.empty()) continue;
      const auto [f, first] = form_of.try_emplace(r->point.technique, r->point.form);
      if (r->point.form == "unrolled" && f->second != "unrolled") {  // the compiler's best case, where it is there
        f->second = "unrolled";
        by_technique[r->point.technique].rows.clear();
      }
      if (r->point.form == f->second) by_technique[r->point.technique].rows.push_back(r);
    }
    for (auto& [t, ladder] : by_technique) {
      std::sort(ladder.rows.begin(), ladder.rows.end(),
                [](auto* a, auto* b) { return a->point.budget_rank < b->point.budget_rank; });
      if (ladder.rows.size() < 3) continue;
      const std::pair<std::string, std::string> key{k.scene, t};
      if (!ladders.count(key)) order.push_back(key);
      ladders[key].emplace_back(k.source, ladder);
    }
  }
  for (const auto& key : order) {
    const auto& per_source = ladders[key];
    const Ladder& first = per_source.front().second;
    std::size_t knee = first.rows.size() - 1;
    for (std::size_t i = 0; i < first.rows.size(); ++i) {
      double rest = -std::numeric_limits<double>::infinity();
      for (std::size_t j = i + 1; j < first.rows.size(); ++j) rest = std::max(rest, first.rows[j]->point.psnr_db);
      if (i + 1 == first.rows.size() || rest - first.rows[i]->point.psnr_db < kKneeDb) {
        knee = i;
        break;
      }
    }
    const FrontierPoint& at = first.rows[knee]->point;
    const FrontierPoint& top = first.rows.back()->point;
    const std::string t = key.second;
    if (knee + 1 == first.rows.size()) {
      out.push_back({"knee", key.first, "",
                     t + "'s PSNR still rises at its largest budget, " + top.budget + " (" + key.first + ")",
                     "PSNR " + db(first.rows[first.rows.size() - 2]->point.psnr_db) + " at " +
                         first.rows[first.rows.size() - 2]->point.budget + ", " + db(top.psnr_db) + " at " + top.budget});
      continue;
    }
    std::string figures = "PSNR " + db(first.rows.front()->point.psnr_db) + " at " + first.rows.front()->point.budget +
                          ", " + db(at.psnr_db) + " at " + at.budget + ", " + db(top.psnr_db) + " at " + top.budget +
                          "; the budgets past the knee cost";
    bool any = false;
    for (const auto& [source, ladder] : per_source) {
      const FrontierRow* k = nullptr;
      for (const FrontierRow* r : ladder.rows)
        if (r->point.budget == at.budget) k = r;
      if (k == nullptr) continue;
      figures += std::string(any ? "," : "") + " x" + formatNumber(ladder.rows.back()->point.cost / k->point.cost, "%.3g") +
                 " on " + source;
      any = true;
    }
    // A larger budget that renders worse is no plateau: said as what it is (llvmpipe's
    // tessellator at level 16, measured here), for the user to look at.
    const double gain = top.psnr_db - at.psnr_db;
    out.push_back({"knee", key.first, "",
                   t + "'s PSNR stops rising past " + at.budget + " (" + key.first + "): " + top.budget +
                       (gain >= 0 ? " adds " + formatNumber(gain, "%.2f") + " dB"
                                  : " is " + formatNumber(-gain, "%.2f") + " dB worse (a larger budget rendering worse: look at its image)"),
                   figures});
  }
}

void formsPicked(const FrontierReport& report, const std::vector<FrontierKey>& keys, std::vector<FrontierFinding>& out) {
  for (const FrontierKey& k : keys) {
    // Per technique and budget with two forms or more: the cheapest form, or a tie.
    std::map<std::pair<std::string, std::string>, std::vector<const FrontierRow*>> by_budget;
    for (const FrontierRow* r : rowsOf(report, k))
      if (r->point.linear_steps > 0) by_budget[{r->point.technique, r->point.budget}].push_back(r);
    std::map<std::string, int> cheapest;
    int pairs = 0, ties = 0;
    for (auto& [tb, rows] : by_budget) {
      if (rows.size() < 2) continue;
      ++pairs;
      std::sort(rows.begin(), rows.end(), [](auto* a, auto* b) { return a->point.cost < b->point.cost; });
      if (rows[0]->point.cost == rows[1]->point.cost)
        ++ties;
      else
        ++cheapest[rows[0]->point.form];
    }
    if (pairs == 0) continue;
    std::map<std::string, int> on_frontier;
    for (const FrontierRow* r : rowsOf(report, k))
      if (r->on_frontier && r->point.linear_steps > 0) ++on_frontier[r->point.form];
    std::string statement, figures;
    if (ties == pairs) {
      statement = "on " + k.source + " every loop form costs the same (" + where(k) + ")";
      figures = std::to_string(pairs) + " technique and budget pairs, every form priced alike";
    } else if (ties > 0) {
      const auto best = std::max_element(cheapest.begin(), cheapest.end(),
                                         [](auto& a, auto& b) { return a.second < b.second; });
      statement = "on " + k.source + " the loop forms cost the same for " + std::to_string(ties) + " of " +
                  std::to_string(pairs) + " technique and budget pairs; of the rest " + best->first +
                  " is the cheapest for " + std::to_string(best->second) + " (" + where(k) + ")";
      for (const auto& [form, n] : cheapest) figures += (figures.empty() ? "cheapest: " : ", ") + form + " " + std::to_string(n);
      figures += ", tied " + std::to_string(ties);
    } else {
      const auto best = std::max_element(cheapest.begin(), cheapest.end(),
                                         [](auto& a, auto& b) { return a.second < b.second; });
      statement = "on " + k.source + " the cheapest loop form is " + best->first + " for " +
                  std::to_string(best->second) + " of " + std::to_string(pairs) + " technique and budget pairs (" +
                  where(k) + ")";
      for (const auto& [form, n] : cheapest) figures += (figures.empty() ? "cheapest: " : ", ") + form + " " + std::to_string(n);
      if (ties) figures += ", tied " + std::to_string(ties);
    }
    std::string picked;
    for (const auto& [form, n] : on_frontier) picked += (picked.empty() ? "" : ", ") + form + " " + std::to_string(n);
    figures += "; on the frontier: " + (picked.empty() ? std::string("no march") : picked);
    out.push_back({"form-picked", k.scene, k.source, statement, figures});
  }
}

}  // namespace

std::vector<FrontierFinding> frontierFindings(const FrontierReport& report) {
  const std::vector<FrontierKey> keys = shownKeys(report);
  std::vector<FrontierFinding> out;
  neverOnFrontier(report, keys, out);
  knees(report, keys, out);
  formsPicked(report, keys, out);
  return out;
}

std::string frontierFindingsText(const std::vector<FrontierFinding>& findings, bool markdown) {
  std::string s = markdown ? "| finding | figures |\n|---|---|\n" : "";
  for (const FrontierFinding& f : findings) {
    if (markdown)
      s += "| " + f.statement + " | " + f.figures + " |\n";
    else
      s += f.statement + "\n    " + f.figures + "\n";
  }
  if (findings.empty()) s += "no finding: the frontier holds no ladder, form pair or technique left off\n";
  return s;
}

nlohmann::ordered_json frontierFindingsJson(const std::vector<FrontierFinding>& findings) {
  nlohmann::ordered_json list = nlohmann::ordered_json::array();
  for (const FrontierFinding& f : findings)
    list.push_back({{"id", f.id}, {"scene", f.scene}, {"source", f.source}, {"statement", f.statement},
                    {"figures", f.figures}});
  return {{"kind", "frontier-claims"}, {"findings", list}};
}

}  // namespace texbench
