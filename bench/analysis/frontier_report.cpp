#include "analysis/frontier_report.hpp"

#include <algorithm>
#include <cmath>
#include <tuple>
#include <limits>
#include <map>
#include <set>
#include <sstream>

#include "core/errors.hpp"
#include "core/fnv_hash.hpp"
#include "core/input_file.hpp"
#include "render/camera.hpp"
#include "report/csv.hpp"
#include "report/csv_reader.hpp"
#include "report/json_input.hpp"
#include "report/json_text.hpp"

namespace texbench {
namespace {

// frontier.csv's columns: the contract first, then what a reader needs to regroup them.
const std::vector<std::string> kColumns = {
    "source", "view",     "name",        "technique", "form",          "linear_steps", "binary_steps",
    "cost",   "cost_unit", "psnr_db",    "ssim",      "on_frontier",   "dominated_by", "scene",
    "budget", "budget_rank", "cost_low", "cost_high", "psnr_mean_db",  "psnr_worst_db", "views",
    "tied_with"};

std::string psnrText(double db) { return std::isinf(db) ? (db > 0 ? "inf" : "-inf") : formatNumber(db, "%.4f"); }
// In what a person reads: two decimals, "exact" for an image equal to its reference.
std::string dbText(double db) { return std::isinf(db) ? "exact" : formatNumber(db, "%.2f") + " dB"; }
std::string interval(double v) { return v < 0 ? "" : formatNumber(v, "%.6g"); }

// "relief 8+4 unrolled" and the like: what a person reads in a list of configs.
std::string shortName(const FrontierPoint& p) {
  std::string s = p.technique;
  if (!p.budget.empty()) s += " " + p.budget;
  if (!p.form.empty() && p.form != "none") s += " " + p.form;
  return s;
}

std::string costText(const FrontierPoint& p) { return formatNumber(p.cost, "%.4g") + " " + p.cost_unit; }

std::string viewWords(const FrontierReport& r, const std::string& view) {
  if (view != "all") return "view " + view;
  std::string views;
  for (const std::string& v : r.views)
    if (v != "all") views += (views.empty() ? "" : ", ") + v;
  return "over views " + views + " (" + std::string(overViewsName(r.over_views)) + " PSNR)";
}

nlohmann::ordered_json pointJson(const FrontierRow& r) {
  const FrontierPoint& p = r.point;
  nlohmann::ordered_json j = {{"source", p.source},       {"scene", p.scene},
                              {"view", p.view},           {"name", p.name},
                              {"technique", p.technique}, {"form", p.form},
                              {"linear_steps", p.linear_steps}, {"binary_steps", p.binary_steps},
                              {"budget", p.budget},       {"cost", p.cost},
                              {"cost_unit", p.cost_unit}};
  if (p.cost_low >= 0) j["cost_low"] = p.cost_low, j["cost_high"] = p.cost_high;
  // JSON has no infinity: an exact image is null with psnr_exact.
  const auto db = [&](const char* key, double v) { j[key] = std::isfinite(v) ? nlohmann::ordered_json(v) : nullptr; };
  db("psnr_db", p.psnr_db);
  if (std::isinf(p.psnr_db)) j["psnr_exact"] = true;
  db("psnr_mean_db", p.psnr_mean_db);
  db("psnr_worst_db", p.psnr_worst_db);
  j["ssim"] = p.ssim;
  j["views"] = p.views;
  j["on_frontier"] = r.on_frontier;
  if (!r.dominated_by.empty()) j["dominated_by"] = r.dominated_by;
  if (!r.tied_with.empty()) j["tied_with"] = r.tied_with;
  return j;
}

}  // namespace

std::string frontierCsv(const FrontierReport& report) {
  std::string text = csvRow(kColumns);
  for (const FrontierRow& r : report.rows) {
    const FrontierPoint& p = r.point;
    text += csvRow({p.source, p.view, p.name, p.technique, p.form, std::to_string(p.linear_steps),
                    std::to_string(p.binary_steps), formatNumber(p.cost, "%.6g"), p.cost_unit, psnrText(p.psnr_db),
                    formatNumber(p.ssim, "%.5f"), r.on_frontier ? "1" : "0", r.dominated_by, p.scene, p.budget,
                    formatNumber(p.budget_rank, "%.6g"), interval(p.cost_low), interval(p.cost_high),
                    psnrText(p.psnr_mean_db), psnrText(p.psnr_worst_db), std::to_string(p.views), r.tied_with});
  }
  return text;
}

namespace {

// One top-level list of frontier.json, an entry a line: written as text entry by entry, so that
// a frontier of 10^5 rows never stands as one JSON tree in memory (issue 47: 3 GB for 1.3 x 10^6
// rows, about 8 KB a row).
template <typename Range, typename ToJson>
void appendList(std::string& out, const char* key, const Range& items, const ToJson& to_json) {
  out += std::string("  \"") + key + "\": [";
  bool first = true;
  for (const auto& item : items) {
    out += first ? "\n    " : ",\n    ";
    out += jsonText(to_json(item), -1);
    first = false;
  }
  out += first ? "],\n" : "\n  ],\n";
}

}  // namespace

std::string frontierJsonText(const FrontierReport& report, const nlohmann::ordered_json& meta,
                             std::optional<double> min_psnr, const std::string& csv_hash) {
  nlohmann::ordered_json head = {{"schema_version", kFrontierSchemaVersion}, {"kind", "frontier"}, {"meta", meta}};
  head["over_views"] = std::string(overViewsName(report.over_views));
  nlohmann::ordered_json sources = nlohmann::ordered_json::array();
  for (const std::string& s : report.sources) {
    std::string unit;
    std::size_t on = 0, all = 0;
    for (const FrontierRow& r : report.rows)
      if (r.point.source == s) unit = r.point.cost_unit, ++all, on += r.on_frontier;
    sources.push_back({{"source", s}, {"cost_unit", unit}, {"rows", all}, {"on_frontier", on}});
  }
  head["sources"] = sources;
  head["views"] = report.views;
  std::string out = "{\n";
  for (const auto& [key, value] : head.items()) out += "  " + jsonText(nlohmann::ordered_json(key), -1) + ": " + jsonText(value, -1) + ",\n";
  appendList(out, "rows", report.rows, [](const FrontierRow& r) { return pointJson(r); });
  appendList(out, "left_out", report.left_out, [](const FrontierLeftOut& l) {
    return nlohmann::ordered_json{{"source", l.source}, {"name", l.name}, {"reason", l.reason}};
  });
  std::vector<double> bars(std::begin(kFrontierBars), std::end(kFrontierBars));
  if (min_psnr && std::find(bars.begin(), bars.end(), *min_psnr) == bars.end()) bars.push_back(*min_psnr);
  std::vector<std::pair<FrontierKey, double>> asked;
  for (const FrontierKey& k : frontierKeys(report))
    for (const double bar : bars) asked.emplace_back(k, bar);
  appendList(out, "cheapest", asked, [&](const std::pair<FrontierKey, double>& a) {
    const auto& [k, bar] = a;
    nlohmann::ordered_json c = {{"source", k.source}, {"scene", k.scene}, {"view", k.view}, {"min_psnr", bar}};
    const auto found = cheapestReaching(report, k.source, k.scene, k.view, bar);
    c["best"] = found ? pointJson(*found->best) : nlohmann::ordered_json(nullptr);
    c["next_technique"] = found && found->next_technique ? pointJson(*found->next_technique) : nlohmann::ordered_json(nullptr);
    if (found && found->next_technique) c["lead"] = found->next_technique->point.cost / found->best->point.cost;
    return c;
  });
  // No fingerprint where none is given (a test's unsealed frontier, as one from before it).
  if (csv_hash.empty()) {
    out.erase(out.size() - 2);  // the last list's ",\n"
    out += "\n}\n";
  } else {
    out += "  \"frontier_csv_fnv1a\": " + jsonText(nlohmann::ordered_json(csv_hash), -1) + "\n}\n";
  }
  return out;
}

std::string frontierText(const FrontierReport& report, std::optional<double> min_psnr) {
  std::ostringstream out;
  out << "frontier: " << report.sources.size() << " sources, " << report.rows.size() << " rows; cost against PSNR"
      << " to real geometry, over the views by the " << overViewsName(report.over_views) << " view\n";
  const std::vector<FrontierKey> keys = frontierKeys(report);
  for (const std::string& source : report.sources) {
    out << "\n" << source << "\n";
    std::set<std::string> scenes_with_summary;
    for (const FrontierKey& k : keys)
      if (k.source == source && k.view == "all") scenes_with_summary.insert(k.scene);
    for (const FrontierKey& k : keys) {
      if (k.source != source || (scenes_with_summary.count(k.scene) && k.view != "all")) continue;
      std::vector<const FrontierRow*> on;
      std::size_t in_group = 0;
      for (const FrontierRow& r : report.rows)
        if (r.point.source == k.source && r.point.scene == k.scene && r.point.view == k.view) {
          ++in_group;
          if (r.on_frontier) on.push_back(&r);
        }
      out << "  " << k.scene << ", " << viewWords(report, k.view) << ": " << on.size() << " of " << in_group
          << " on the frontier\n";
      // Tied configs on one line ("relief 16+4 uniform = unrolled"): a compile source prices a
      // march's loop forms alike, and a line each would double its frontier.
      std::set<std::string> printed;
      for (const FrontierRow* r : on) {
        if (printed.count(r->point.name)) continue;
        out << "    " << costText(r->point) << "  " << dbText(r->point.psnr_db) << "  " << shortName(r->point);
        for (const FrontierRow* t : on) {
          if (t == r || ("|" + r->tied_with + "|").find("|" + t->point.name + "|") == std::string::npos) continue;
          printed.insert(t->point.name);
          const bool same = t->point.technique == r->point.technique && t->point.budget == r->point.budget;
          out << (same ? " = " + t->point.form : " = " + shortName(t->point));
        }
        out << "\n";
      }
      if (!min_psnr) continue;
      const auto found = cheapestReaching(report, k.source, k.scene, k.view, *min_psnr);
      out << "    cheapest reaching " << formatNumber(*min_psnr, "%g") << " dB: ";
      if (!found) {
        out << "none\n";
        continue;
      }
      const FrontierPoint& b = found->best->point;
      out << b.name << " (" << dbText(b.psnr_db) << ", " << costText(b) << ")";
      if (found->next_technique) {
        const FrontierPoint& n = found->next_technique->point;
        out << "; the next technique, " << shortName(n) << ", costs x" << formatNumber(n.cost / b.cost, "%.3g")
            << " (" << dbText(n.psnr_db) << ", " << costText(n) << ")";
      } else {
        out << "; no other technique reaches it";
      }
      out << "\n";
    }
  }
  if (!report.left_out.empty()) {
    std::map<std::pair<std::string, std::string>, int> reasons;  // (source, reason) -> configs
    for (const FrontierLeftOut& l : report.left_out) ++reasons[{l.source, l.reason}];
    out << "\nleft out (" << report.left_out.size() << ", each in frontier.json's left_out):\n";
    for (const auto& [key, n] : reasons) out << "  " << key.first << ": " << n << " x " << key.second << "\n";
  }
  return out.str();
}

std::string frontierCsvHash(std::string_view csv) {
  Fnv1a h;
  h.add(csv);
  return h.hex();
}

namespace {

// frontier.json's parts as frontierJson writes them, each a reader (scripts/plot's page,
// through `texbench check`) takes as it is: the lists lists, their entries objects of text.
template <typename Bad>
void checkFrontierJsonShape(const nlohmann::ordered_json& doc, const Bad& bad) {
  if (!doc.contains("meta") || !doc["meta"].is_object()) bad("has no meta object");
  for (const char* list : {"sources", "views", "rows", "left_out", "cheapest"})
    if (!doc.contains(list) || !doc[list].is_array()) bad(std::string(list) + " is not a list");
  for (const auto& s : doc["sources"])
    if (!s.is_object() || !s.contains("source") || !s["source"].is_string() || !s.contains("cost_unit") ||
        !s["cost_unit"].is_string())
      bad("a sources entry " + jsonValueText(s) + " is not a source (source, cost_unit)");
  for (const auto& l : doc["left_out"])
    if (!l.is_object() || !l.value("source", nlohmann::ordered_json()).is_string() ||
        !l.value("name", nlohmann::ordered_json()).is_string() || !l.value("reason", nlohmann::ordered_json()).is_string())
      bad("a left_out entry " + jsonValueText(l) + " is not a config left out (source, name, reason)");
  for (const auto& c : doc["cheapest"]) {
    if (!c.is_object() || !c.value("source", nlohmann::ordered_json()).is_string() ||
        !c.value("scene", nlohmann::ordered_json()).is_string() || !c.value("view", nlohmann::ordered_json()).is_string() ||
        !c.value("min_psnr", nlohmann::ordered_json()).is_number())
      bad("a cheapest entry " + jsonValueText(c) + " is not an answer (source, scene, view, min_psnr)");
    // What the page prints of an answer: its config's name, cost and PSNR, and the lead.
    for (const char* k : {"best", "next_technique"}) {
      if (!c.contains(k) || c[k].is_null()) continue;
      const auto& p = c[k];
      const auto number = [&](const char* key) { return p.contains(key) && p[key].is_number() ? p[key].get<double>() : -1.0; };
      const bool exact = p.contains("psnr_exact") && p["psnr_exact"] == true;
      if (!p.is_object() || !p.value("name", nlohmann::ordered_json()).is_string() ||
          !(number("cost") > 0 && number("cost") <= 1e15) ||
          !(exact ? p.value("psnr_db", nlohmann::ordered_json(0)).is_null() : number("psnr_db") > 0 && number("psnr_db") <= 200))
        bad("a cheapest entry's " + std::string(k) + " " + jsonValueText(p) + " is not a config (name, a cost, a PSNR)");
    }
    if (c.contains("lead") && !(c["lead"].is_number() && c["lead"].get<double>() >= 1 && c["lead"].get<double>() <= 1e30))
      bad("a cheapest entry's lead " + jsonValueText(c["lead"]) + " is not a ratio of costs (1 or more)");
  }
}

}  // namespace

FrontierReport readFrontierDir(const std::string& dir) {
  const std::string json_path = dir + "/" + kFrontierJson;
  // As large as any input file (256 MiB): a frontier of 10^5 rows writes 50 to 70 MB of it.
  const nlohmann::ordered_json doc = readJsonObject(json_path, "is it a frontier dir texbench frontier wrote?", kMaxInputBytes);
  const auto bad = [&](const std::string& what) -> void { throw UsageError(json_path + ": " + what); };
  if (!doc.contains("kind") || doc["kind"] != "frontier") bad("is not a frontier (its kind is not \"frontier\")");
  if (!doc.contains("schema_version") || !doc["schema_version"].is_number_integer() ||
      doc["schema_version"].get<long long>() < 1 || doc["schema_version"].get<long long>() > kFrontierSchemaVersion)
    bad("has a schema_version this texbench does not read (it reads 1.." + std::to_string(kFrontierSchemaVersion) + ")");
  FrontierReport report;
  if (!doc.contains("over_views") || !doc["over_views"].is_string() ||
      (doc["over_views"] != "worst" && doc["over_views"] != "mean"))
    bad("over_views is not \"worst\" or \"mean\"");
  report.over_views = doc["over_views"] == "worst" ? OverViews::worst : OverViews::mean;

  // frontier.csv is the rows frontier.json was written with (frontierCsvHash): a rewrite that
  // stopped between the two renames leaves files of two frontiers, which no reader takes.
  const std::string csv_path = dir + "/" + kFrontierCsv;
  const std::string csv_text = readInputFile(csv_path);
  if (const auto hash = doc.find("frontier_csv_fnv1a"); hash != doc.end()) {
    if (!hash->is_string()) bad("frontier_csv_fnv1a is not a hash");
    if (*hash != frontierCsvHash(csv_text))
      throw UsageError(csv_path + " is not the frontier.csv " + json_path +
                       " was written with (a rewrite stopped between them?): write the frontier again");
  }
  checkFrontierJsonShape(doc, bad);
  const CsvTable t = parseCsv(csv_text, csv_path);
  for (const std::string& c : kColumns) t.column(c);
  // No rows is no frontier: texbench frontier refuses to write one (nothing priced).
  if (t.rows.empty()) throw UsageError(csv_path + " holds no rows: not a frontier texbench wrote");
  if (doc["rows"].size() != t.rows.size())
    throw UsageError(json_path + " holds " + std::to_string(doc["rows"].size()) + " rows where " + csv_path + " holds " +
                     std::to_string(t.rows.size()) + ": not one frontier's files");
  std::map<std::tuple<std::string, std::string, std::string>, std::map<std::string, std::size_t>> groups;
  std::set<std::string> views;
  for (std::size_t i = 0; i < t.rows.size(); ++i) {
    const CsvRow row(t, i);
    FrontierRow r;
    FrontierPoint& p = r.point;
    p.source = row.text("source");
    p.view = row.text("view");
    p.name = row.text("name");
    p.technique = row.text("technique");
    p.scene = row.text("scene");
    p.cost_unit = row.text("cost_unit");
    for (const char* col : {"source", "view", "name", "technique", "scene", "cost_unit"})
      if (row.text(col).empty()) row.refuse(col, "empty");
    row.requireTechniqueOfName();
    if (p.view != "all") {
      const double v = row.number("view");
      if (!(v >= 0 && v <= kMaxViewDegrees) || formatNumber(v, "%g") != p.view)
        row.refuse("view", "not a view (0 to 89 degrees as texbench writes it, or all)");
    }
    p.form = row.text("form");
    p.budget = row.text("budget");
    p.linear_steps = static_cast<int>(row.integer("linear_steps"));
    p.binary_steps = static_cast<int>(row.integer("binary_steps"));
    p.budget_rank = row.within("budget_rank", 0, 1e15, "not a budget rank (0 to 1e15)");
    p.cost = row.number("cost", -1);
    if (!(p.cost > 0) || p.cost > 1e15) row.refuse("cost", "not a cost (above 0, at most 1e15)");
    p.cost_low = row.text("cost_low").empty() ? -1 : row.within("cost_low", 0, 1e15, "not a cost (0 to 1e15) or empty");
    p.cost_high = row.text("cost_high").empty() ? -1 : row.within("cost_high", 0, 1e15, "not a cost (0 to 1e15) or empty");
    const auto psnr = [&](const char* col) {
      const std::string& v = row.text(col);
      if (v == "inf") return std::numeric_limits<double>::infinity();
      if (v.empty()) row.refuse(col, "empty");
      // The run reader's range (run_reader.cpp): above 0 dB, to 200 dB.
      const double db = row.number(col);
      if (!(db > 0 && db <= 200)) row.refuse(col, "not a PSNR (above 0, to 200 dB, or inf)");
      return db;
    };
    p.psnr_db = psnr("psnr_db");
    p.psnr_mean_db = psnr("psnr_mean_db");
    p.psnr_worst_db = psnr("psnr_worst_db");
    p.ssim = row.number("ssim");
    if (!(p.ssim >= -1 && p.ssim <= 1)) row.refuse("ssim", "not an SSIM (-1 to 1)");
    p.views = static_cast<int>(row.integer("views", 0, 1, 90));  // distinct views in 0..89
    const std::string& on = row.text("on_frontier");
    if (on != "0" && on != "1") row.refuse("on_frontier", "not 0 or 1");
    r.on_frontier = on == "1";
    r.dominated_by = row.text("dominated_by");
    r.tied_with = row.text("tied_with");
    if (r.on_frontier == !r.dominated_by.empty())
      row.refuse("dominated_by", r.on_frontier ? "set on a frontier config" : "empty off the frontier");
    auto& group = groups[{p.source, p.scene, p.view}];
    if (!group.emplace(p.name, report.rows.size()).second) row.refuse("name", "twice in one source, scene and view");
    if (std::find(report.sources.begin(), report.sources.end(), p.source) == report.sources.end())
      report.sources.push_back(p.source);
    views.insert(p.view);
    report.rows.push_back(std::move(r));
  }
  // What the marks name must be there, and must be what they say: a reader draws and claims
  // from them.
  for (std::size_t i = 0; i < report.rows.size(); ++i) {
    const FrontierRow& r = report.rows[i];
    const auto& group = groups[{r.point.source, r.point.scene, r.point.view}];
    const auto where = [&](const std::string& what) {
      throw UsageError(t.path + ":" + std::to_string(t.lines[i]) + ": " + what);
    };
    if (!r.dominated_by.empty()) {
      const auto it = group.find(r.dominated_by);
      if (it == group.end()) where("dominated_by names '" + r.dominated_by + "', no config of its source, scene and view");
      const FrontierPoint& d = report.rows[it->second].point;
      if (!report.rows[it->second].on_frontier || d.cost > r.point.cost || d.psnr_db < r.point.psnr_db ||
          (d.cost == r.point.cost && d.psnr_db == r.point.psnr_db))
        where("dominated_by names '" + r.dominated_by + "', which does not dominate it from the frontier");
    }
    for (std::size_t start = 0; !r.tied_with.empty() && start <= r.tied_with.size();) {
      const std::size_t end = std::min(r.tied_with.find('|', start), r.tied_with.size());
      const std::string name = r.tied_with.substr(start, end - start);
      start = end + 1;
      if (!group.count(name)) where("tied_with names '" + name + "', no config of its source, scene and view");
    }
  }
  std::set<std::string> named;
  for (const auto& src : doc["sources"]) named.insert(src["source"].get<std::string>());
  for (const std::string& src : report.sources)
    if (!named.count(src)) bad("sources does not name " + quoteValue(src) + ", a source of " + csv_path);
  report.views.assign(views.begin(), views.end());
  std::sort(report.views.begin(), report.views.end(), [](const std::string& a, const std::string& b) {
    return (a == "all" ? 1e9 : std::strtod(a.c_str(), nullptr)) < (b == "all" ? 1e9 : std::strtod(b.c_str(), nullptr));
  });
  return report;
}

}  // namespace texbench
