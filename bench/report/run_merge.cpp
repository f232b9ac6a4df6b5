#include "report/run_merge.hpp"

#include <algorithm>
#include <map>
#include <set>

#include "core/errors.hpp"
#include "report/json_report.hpp"
#include "report/machine.hpp"
#include "suite/suites.hpp"

namespace texbench {
namespace {

// What must agree for shards to be parts of one run.
constexpr const char* kSameKeys[] = {"renderer", "version", "backend", "device", "width", "height",
                                     "timing_source", "suite", "filter", "seed", "repetitions"};

void checkShards(const std::vector<RunData>& runs, bool allow_partial) {
  std::map<int, std::string> seen;  // shard index -> directory
  int count = -1;
  for (const RunData& run : runs) {
    const std::string shard = metaText(run.meta, "shard");
    if (shard.empty()) {
      if (runs.size() > 1)
        throw UsageError(run.dir + " is not a shard (run without --shard); merge joins the shards of one suite");
      continue;
    }
    const Shard s = parseShard(shard);
    if (count >= 0 && s.count != count) {
      throw UsageError(run.dir + " is shard " + shard + " but another is one of " + std::to_string(count) +
                       "; merge shards of one split");
    }
    count = s.count;
    if (const auto [it, fresh] = seen.emplace(s.index, run.dir); !fresh)
      throw UsageError("shard " + shard + " given twice: " + it->second + " and " + run.dir);
  }
  if (count < 0 || allow_partial) return;
  for (int i = 0; i < count; ++i) {
    if (!seen.count(i)) {
      throw UsageError("shard " + std::to_string(i + 1) + "/" + std::to_string(count) +
                       " is missing; give every shard's directory, or --allow-partial");
    }
  }
}

}  // namespace

RunData mergeRuns(const std::vector<RunData>& runs, bool allow_partial) {
  if (runs.empty()) throw UsageError("merge needs at least one run directory");
  const RunData& first = runs.front();
  for (const RunData& run : runs) {
    for (const char* key : kSameKeys) {
      if (metaText(run.meta, key) != metaText(first.meta, key)) {
        throw UsageError(run.dir + " and " + first.dir + " differ in " + key + " ('" + metaText(run.meta, key) +
                         "' against '" + metaText(first.meta, key) + "'): they are not shards of one run");
      }
    }
  }
  checkShards(runs, allow_partial);

  RunData out;
  out.meta = first.meta;
  out.meta["shard"] = "";
  out.meta["merged_from"] = nlohmann::ordered_json::array();
  // The merged run is a run of its own to a history (its shards' ids are not its id).
  out.meta["run_id"] = newRunId();
  // Shards were measured apart: their rounds share no moment (each numbers its own from 0), so
  // the merged run's relative costs come from the configs' levels (RunWriter::finish), and the
  // first shard's speed is not the merged run's.
  if (out.meta.contains("interleave") && out.meta["interleave"].is_object()) {
    out.meta["interleave"]["rounds_shared"] = false;
    out.meta["interleave"]["chunks"] = nlohmann::ordered_json::array();
  }
  out.meta.erase("speed");
  std::set<std::string> names;
  bool complete = true;
  double wall = 0;
  RunTotals totals;
  for (const RunData& run : runs) {
    out.meta["merged_from"].push_back(run.dir);
    complete = complete && metaText(run.meta, "status") == "complete";
    if (run.meta.contains("wall_s") && run.meta["wall_s"].is_number()) wall += run.meta["wall_s"].get<double>();
    totals += totalsFromJson(run.meta.value("totals", nlohmann::ordered_json()));
    for (const ConfigResult& r : run.results) {
      if (!names.insert(r.spec.name).second)
        throw UsageError("config '" + r.spec.name + "' is in more than one of the runs (" + run.dir + ")");
      out.results.push_back(r);
    }
  }
  // Suite order, as one unsharded run would have written them.
  std::stable_sort(out.results.begin(), out.results.end(),
                   [](const ConfigResult& a, const ConfigResult& b) { return a.spec.index < b.spec.index; });
  out.meta["configs"] = out.results.size();
  out.meta["status"] = complete ? "complete" : "interrupted";
  out.meta["wall_s"] = wall;
  out.meta["totals"] = totalsJson(totals);
  return out;
}

}  // namespace texbench
