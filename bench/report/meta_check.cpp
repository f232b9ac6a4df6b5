#include "report/meta_check.hpp"

#include <cmath>
#include <string_view>

#include "core/errors.hpp"
#include "report/json_report.hpp"
#include "suite/suites.hpp"

namespace texbench {
namespace {

enum class Kind { text, whole, number, flag, list, object };

struct Field {
  const char* key;
  Kind kind;
  double lo = 0, hi = 0;  // whole and number: the range texbench writes
};

constexpr double kCount = 9007199254740992.0;  // 2^53: a count a double holds exactly
constexpr double kSeed = 18446744073709551615.0;

// Every key of meta.json a reader takes, as runMeta, machineInfo and RunWriter write it.
constexpr Field kFields[] = {
    {"date", Kind::text},          {"host", Kind::text},
    {"os", Kind::text},            {"cpu_model", Kind::text},
    {"git_commit", Kind::text},    {"build_type", Kind::text},
    {"texbench_version", Kind::text}, {"renderer", Kind::text},
    {"vendor", Kind::text},        {"version", Kind::text},
    {"glsl_version", Kind::text},  {"backend", Kind::text},
    {"device", Kind::text},        {"timing_source", Kind::text},
    {"timer_trust", Kind::text},   {"suite", Kind::text},
    {"filter", Kind::text},        {"shard", Kind::text},
    {"size", Kind::text},          {"executable", Kind::text},
    {"status", Kind::text},        {"run_id", Kind::text},
    {"git_commit_time", Kind::text},
    {"cores", Kind::whole, 0, 1 << 20},
    {"configs", Kind::whole, 0, kCount},
    {"configs_done", Kind::whole, 0, kCount},
    {"seed", Kind::whole, 0, kSeed},
    {"width", Kind::whole, 1, 1 << 16},
    {"height", Kind::whole, 1, 1 << 16},
    {"repetitions", Kind::whole, 1, 1 << 20},
    {"cpu_mhz", Kind::number, 0, 1e7},
    {"wall_s", Kind::number, 0, 1e9},
    {"config_timeout_s", Kind::number, 0, 1e9},
    {"gpu_queries", Kind::flag},   {"isolate", Kind::flag},
    {"fidelity", Kind::flag},      {"count_steps", Kind::flag},
    {"timer_trusted", Kind::flag}, {"git_dirty", Kind::flag},
    {"load_avg", Kind::list},      {"caches", Kind::list},
    {"command_line", Kind::list},  {"context_notes", Kind::list},
    {"merged_from", Kind::list},
    {"totals", Kind::object},      {"settings", Kind::object},
    {"stack", Kind::object},       {"ab", Kind::object},
};

// meta.json's "stack" (report/stack.cpp, stackMeta): the matrix and `compile --steps-from`
// take its label and driver.
constexpr Field kStackFields[] = {
    {"label", Kind::text},  {"backend", Kind::text},  {"device", Kind::text},
    {"driver", Kind::text}, {"renderer", Kind::text}, {"flags", Kind::text},
    {"device_index", Kind::whole, 0, 1 << 20},
};

std::string describe(const Field& f) {
  switch (f.kind) {
    case Kind::text: return "a string";
    case Kind::whole:
      return "a whole number in " + std::to_string(static_cast<long long>(f.lo)) + ".." +
             (f.hi >= kSeed ? std::string("2^64-1") : std::to_string(static_cast<long long>(f.hi)));
    case Kind::number: return "a number in 0.." + std::to_string(static_cast<long long>(f.hi));
    case Kind::flag: return "true or false";
    case Kind::list: return "a list";
    case Kind::object: return "an object";
  }
  return "";
}

bool fits(const Field& f, const nlohmann::ordered_json& v) {
  switch (f.kind) {
    case Kind::text: return v.is_string();
    case Kind::whole: {
      if (!v.is_number_integer() && !v.is_number_unsigned()) return false;
      const double x = v.is_number_unsigned() ? static_cast<double>(v.get<std::uint64_t>())
                                              : static_cast<double>(v.get<std::int64_t>());
      return x >= f.lo && x <= f.hi;
    }
    case Kind::number: {
      if (!v.is_number()) return false;
      const double x = v.get<double>();
      return std::isfinite(x) && x >= f.lo && x <= f.hi;
    }
    case Kind::flag: return v.is_boolean();
    case Kind::list: return v.is_array();
    case Kind::object: return v.is_object();
  }
  return false;
}

[[noreturn]] void refuse(const std::string& path, std::string_view key, const nlohmann::ordered_json& v,
                         const std::string& what) {
  throw UsageError(path + ": \"" + std::string(key) + "\" holds " + quoteValue(v.dump()) + ", not " + what +
                   "; is it a meta.json texbench wrote?");
}

}  // namespace

template <std::size_t N>
void checkFields(const nlohmann::ordered_json& object, const Field (&fields)[N], const std::string& path,
                 const std::string& prefix) {
  for (const Field& f : fields) {
    const auto it = object.find(f.key);
    if (it == object.end()) continue;  // absent from an older run: the readers have defaults
    if (!fits(f, *it)) refuse(path, prefix + f.key, *it, describe(f));
  }
}

void checkRunMeta(const nlohmann::ordered_json& meta, const std::string& path) {
  checkFields(meta, kFields, path, "");
  if (const auto it = meta.find("stack"); it != meta.end()) checkFields(*it, kStackFields, path, "stack.");
  // The values that name one of a few things, as their readers compare them.
  const auto oneOf = [&](const char* key, std::initializer_list<std::string_view> allowed) {
    const auto it = meta.find(key);
    if (it == meta.end()) return;
    for (std::string_view a : allowed)
      if (it->get<std::string>() == a) return;
    std::string list;
    for (std::string_view a : allowed) list.append(list.empty() ? "" : ", ").append(a);
    refuse(path, key, *it, "one of " + list);
  };
  oneOf("timing_source", {"cpu-wall", "gpu-query"});
  oneOf("status", {"running", "complete", "interrupted"});
  if (const auto it = meta.find("shard"); it != meta.end() && !it->get<std::string>().empty()) {
    try {
      parseShard(it->get<std::string>());
    } catch (const UsageError&) {
      refuse(path, "shard", *it, "a shard I/N");
    }
  }
  if (const auto it = meta.find("totals"); it != meta.end()) {
    try {
      totalsFromJson(*it);
    } catch (const UsageError& e) {
      throw UsageError(path + ": " + e.what());
    }
  }
}

}  // namespace texbench
