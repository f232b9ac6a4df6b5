#include "cli/info_command.hpp"

#include <nlohmann/json.hpp>

#include <cstdio>
#include <iostream>
#include <memory>

#include "cli/context_options.hpp"
#include "gl/capabilities.hpp"
#include "gl/context.hpp"
#include "timing/timer_calibration.hpp"
#include "timing/timer_trust.hpp"

namespace texbench {
namespace {

// Bumped whenever a key changes meaning or disappears; new keys do not bump it.
constexpr int kInfoSchemaVersion = 1;

struct InfoReport {
  ContextInfo context;
  GlCapabilities caps;
  std::vector<Limitation> limits;
  TimerSamples timer_samples;
  TimerTrust timer;
};

InfoReport gatherInfo(const ContextRequest& request) {
  std::unique_ptr<Context> context = createContext(request);
  InfoReport report;
  report.caps = queryCapabilities(*context);
  report.limits = limitations(report.caps);
  report.timer_samples = runTimerCalibration(*context, report.caps);
  report.timer = judgeTimerTrust(report.timer_samples, report.caps.timer_query_bits);
  report.context = context->info();
  return report;
}

nlohmann::ordered_json deviceJson(const DeviceInfo& d) {
  return {{"index", d.index},
          {"name", d.name},
          {"hardware", d.hardware},
          {"kind", d.hardware ? "hardware" : "software"}};
}

nlohmann::ordered_json toJson(const InfoReport& r) {
  nlohmann::ordered_json devices = nlohmann::ordered_json::array();
  for (const DeviceInfo& d : r.context.devices) devices.push_back(deviceJson(d));
  nlohmann::ordered_json limits = nlohmann::ordered_json::array();
  for (const Limitation& l : r.limits) {
    limits.push_back({{"feature", l.feature}, {"needs", l.needs}, {"affects", l.affects}});
  }
  return {
      {"schema_version", kInfoSchemaVersion},
      {"texbench_version", TEXBENCH_VERSION},
      {"backend", backendName(r.context.backend)},
      {"device", deviceJson(r.context.device)},
      {"devices", devices},
      {"vendor", r.caps.vendor},
      {"renderer", r.caps.renderer},
      {"version", r.caps.version},
      {"glsl_version", r.caps.glsl_version},
      {"context_version", toString(r.caps.context_version)},
      {"profile", "core"},
      {"max_texture_size", r.caps.max_texture_size},
      {"max_samples", r.caps.max_samples},
      {"tessellation_shaders", r.caps.tessellation_shaders},
      {"timer_query_bits", r.caps.timer_query_bits},
      {"timer_query",
       {{"trusted", r.timer.trusted},
        {"gpu_median_ms", r.timer.gpu_median_ms},
        {"wall_median_ms", r.timer.wall_median_ms},
        {"ratio", r.timer.ratio},
        {"frames", r.timer_samples.wall_ms.size()},
        {"workload",
         {{"width", r.timer_samples.width},
          {"height", r.timer_samples.height},
          {"iterations", r.timer_samples.iterations}}},
        {"reason", r.timer.reason}}},
      {"timing_source", timingSourceName(r.timer.source)},
      {"limitations", limits},
      {"notes", r.context.notes},
  };
}

void printText(const InfoReport& r, std::ostream& out) {
  auto line = [&out](const char* key, const std::string& value) {
    char buf[24];
    std::snprintf(buf, sizeof buf, "%-18s", key);
    out << buf << value << '\n';
  };
  const DeviceInfo& d = r.context.device;
  line("backend", std::string(backendName(r.context.backend)));
  line("device", std::to_string(d.index) + ": " + d.name + (d.hardware ? " (hardware)" : " (software)"));
  for (const DeviceInfo& other : r.context.devices) {
    if (other.index == d.index) continue;
    line("other device",
         std::to_string(other.index) + ": " + other.name + (other.hardware ? " (hardware)" : " (software)"));
  }
  line("vendor", r.caps.vendor);
  line("renderer", r.caps.renderer);
  line("version", r.caps.version + " (context " + toString(r.caps.context_version) + " core)");
  line("glsl version", r.caps.glsl_version);
  line("max texture size", std::to_string(r.caps.max_texture_size));
  line("max samples", std::to_string(r.caps.max_samples));
  line("tessellation", r.caps.tessellation_shaders ? "yes" : "no");
  line("timer query bits", std::to_string(r.caps.timer_query_bits));
  line("timer queries", std::string(r.timer.trusted ? "trusted: " : "not trusted: ") + r.timer.reason);
  line("timing source", std::string(timingSourceName(r.timer.source)));
  for (const Limitation& l : r.limits) {
    line("limitation", l.feature + " missing (needs " + l.needs + "): " + l.affects);
  }
  for (const std::string& note : r.context.notes) line("note", note);
}

}  // namespace

std::function<int()> addInfoCommand(CLI::App& app) {
  CLI::App* cmd = app.add_subcommand("info",
                                     "Describe the GL backend, device and driver, and "
                                     "whether GPU timer queries can be trusted here");
  auto options = std::make_shared<ContextOptions>();
  auto json = std::make_shared<bool>(false);
  addContextOptions(*cmd, *options);
  cmd->add_flag("--json", *json, "Print one JSON object instead of text");
  return [cmd, options, json]() -> int {
    if (!cmd->parsed()) return -1;
    const InfoReport report = gatherInfo(toContextRequest(*options));
    if (*json)
      std::cout << toJson(report).dump(2) << '\n';
    else
      printText(report, std::cout);
    return 0;
  };
}

}  // namespace texbench
