#include "history/history_record.hpp"

#include <cctype>
#include <cmath>

#include "core/errors.hpp"
#include "core/fnv_hash.hpp"
#include "core/machine_load.hpp"

namespace texbench {
namespace {

using Json = nlohmann::ordered_json;

// A member of an object as JSON, null when absent: the key holds what the run recorded.
Json field(const Json& object, const char* key) {
  if (!object.is_object()) return nullptr;
  const auto it = object.find(key);
  return it == object.end() ? Json() : *it;
}

// A run written before meta.json had run_id: its identity is its content, so the same directory
// added twice (or copied) is still recognised.
std::string contentId(const RunData& run) {
  Fnv1a h;
  h.add(run.meta.dump());
  for (const ConfigResult& r : run.results) {
    h.add(r.spec.name);
    h.add(std::to_string(r.median_ms));
  }
  return "content-" + h.hex();
}

std::string techniqueHash(const Json& meta, const std::string& technique) {
  const Json entry = field(field(meta, "techniques"), technique.c_str());
  const Json hash = field(entry, "hash");
  return hash.is_string() ? hash.get<std::string>() : "";
}

}  // namespace

bool validCommitName(const std::string& text) {
  if (text.empty() || text.size() > 64 || text.front() == '-') return false;
  for (const char c : text)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '_' || c == '/' || c == '-')) return false;
  return true;
}

HistoryStack historyStackOf(const Json& meta) {
  const Json stack = field(meta, "stack"), settings = field(meta, "settings");
  // A run from before meta.json's stack and settings objects keeps the same facts at the top.
  auto either = [&](const Json& object, const char* key, const char* top) {
    const Json v = field(object, key);
    return v.is_null() ? field(meta, top) : v;
  };
  const Json cpus = field(settings, "cpus");
  // Sorted keys (nlohmann::json, not ordered_json): one key text for one series however written.
  const nlohmann::json key = {
      {"renderer", either(stack, "renderer", "renderer")},
      {"gl_version", field(meta, "version")},
      {"backend", either(stack, "backend", "backend")},
      {"device", either(stack, "device", "device")},
      {"driver", field(stack, "driver")},
      {"cpu_model", field(meta, "cpu_model")},
      {"cores", field(meta, "cores")},
      {"width", either(settings, "width", "width")},
      {"height", either(settings, "height", "height")},
      {"timing_source", either(settings, "timing_source", "timing_source")},
      {"seed", either(settings, "seed", "seed")},
      {"count_steps", either(settings, "count_steps", "count_steps")},
      {"lp_threads", field(settings, "lp_threads")},
      {"cpus", cpus.is_array() ? Json(cpus.size()) : Json()},  // how many, not which
  };
  auto text = [](const nlohmann::json& v) { return v.is_string() ? v.get<std::string>() : v.is_null() ? "" : v.dump(); };
  std::string label = text(key["renderer"]) + " | " + text(key["gl_version"]) + " | " + text(key["backend"]) + " | " +
                      text(key["width"]) + "x" + text(key["height"]) + " | " + text(key["timing_source"]) + " | " +
                      text(key["cpu_model"]) + " x" + text(key["cores"]);
  if (!key["cpus"].is_null() && key["cpus"] != 0) label += " | " + text(key["cpus"]) + " CPUs pinned";
  return {key.dump(), label};
}

HistoryRun historyRunOf(const RunData& run, const std::string& commit) {
  const std::string status = metaText(run.meta, "status");
  if (status != "complete")
    throw UsageError(run.dir + " is a run whose meta.json says '" + status +
                     "', not complete: part of a suite is no point of its series; run it again, whole");
  if (run.meta.contains("test_extra_alu") && commit.empty())
    throw UsageError(run.dir + " was measured by a test-only build (meta.json test_extra_alu): its numbers are no "
                     "commit's; give --commit NAME to file it under a name of your own");
  HistoryRun out;
  const std::string own = metaText(run.meta, "git_commit");
  if (!commit.empty()) {
    out.commit = commit;
    out.commit_given = true;
  } else if (own.empty() || own == "unknown") {
    throw UsageError(run.dir + " does not say which commit built it (meta.json git_commit '" + own +
                     "'); give --commit COMMIT");
  } else if (run.meta.value("git_dirty", false)) {
    throw UsageError(run.dir + " was built from a modified tree (" + own +
                     " with changes): its numbers are no commit's; commit and measure again, or give --commit NAME");
  } else {
    out.commit = own;
    out.commit_time = metaText(run.meta, "git_commit_time");
  }
  if (!validCommitName(out.commit))
    throw UsageError(run.dir + ": commit " + quoteValue(out.commit) + " is not a commit name (letters, digits, . _ / -)");
  const std::string id = metaText(run.meta, "run_id");
  out.run_id = id.empty() ? contentId(run) : id;
  out.date = metaText(run.meta, "date");
  out.host = metaText(run.meta, "host");
  out.source = run.dir;
  out.texbench_version = metaText(run.meta, "texbench_version");
  out.stack = historyStackOf(run.meta);
  out.configs = static_cast<int>(run.results.size());
  for (const ConfigResult& r : run.results) {
    // A point is a measured median with its interval; failed and skipped configs have neither.
    if (r.status != Status::ok || !(r.median_ms > 0) || !std::isfinite(r.median_ms)) continue;
    HistoryPoint p;
    p.config = r.spec.name;
    p.technique = r.spec.technique;
    p.median_ms = r.median_ms;
    const bool interval = r.ci_low_ms > 0 && r.ci_low_ms <= r.median_ms && r.ci_high_ms >= r.median_ms &&
                          std::isfinite(r.ci_high_ms);
    p.ci_low_ms = interval ? r.ci_low_ms : r.median_ms;
    p.ci_high_ms = interval ? r.ci_high_ms : r.median_ms;
    p.frames = r.frames_read >= 0 ? r.frames_read : static_cast<long long>(r.cpu_ms.size());
    p.repetitions = r.repetitions;
    p.load_avg = r.load_avg;
    p.other_cpu = r.other_cpu;
    p.other_cpu_own = r.other_cpu_own;
    // Busy is load on the CPUs the run used: a run --cpus auto pinned away from a neighbour is a
    // normal point of its (pinned) series.
    p.busy = measuredBusy(r.other_cpu, r.other_cpu_own);
    p.compile_ms = r.compile_ms;
    p.program_bytes = r.program_bytes;
    p.technique_hash = techniqueHash(run.meta, r.spec.technique);
    p.fragments = r.fragments >= 0 ? static_cast<double>(r.fragments) : -1;
    p.steps_linear_mean = r.has_steps ? r.steps_linear_mean : -1;
    out.points.push_back(std::move(p));
  }
  if (out.points.empty())
    throw UsageError(run.dir + " measured no config (every one failed or was skipped): nothing to file");
  return out;
}

}  // namespace texbench
