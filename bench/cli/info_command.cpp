#include "cli/info_command.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <atomic>
#include <cstdio>
#include <thread>
#include <iostream>
#include <memory>

#include "cli/context_options.hpp"
#include "cli/stacks.hpp"
#include "compile/target_context.hpp"
#include "compile/vulkan/vulkan_target.hpp"
#include "core/child_process.hpp"
#include "core/errors.hpp"
#include "gl/capabilities.hpp"
#include "gl/context.hpp"
#include "timing/timer_calibration.hpp"
#include "timing/timer_trust.hpp"
#include "report/json_text.hpp"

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
      {"api", apiName(r.context.api)},
      {"device", deviceJson(r.context.device)},
      {"devices", devices},
      {"vendor", r.caps.vendor},
      {"renderer", r.caps.renderer},
      {"version", r.caps.version},
      {"glsl_version", r.caps.glsl_version},
      {"context_version", toString(r.caps.context_version)},
      {"profile", r.caps.gles ? "es" : "core"},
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
      {"driver", r.context.driver ? std::string(driverName(*r.context.driver)) : std::string()},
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
  line("version", r.caps.version + " (context " + toString(r.caps.context_version) + (r.caps.gles ? " es)" : " core)"));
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

// One entry of `info --all`: which flags pick the stack, whether it works, and what the child
// `info` said about it (renderer, GL version, the timer's trust and figures, limitations).
nlohmann::ordered_json stackJson(const StackProbe& p) {
  nlohmann::ordered_json e = {{"flags", p.flags},
                              {"backend", backendName(p.stack.backend)},
                              {"device_index", p.stack.device.value_or(0)},
                              {"driver", p.stack.driver ? std::string(driverName(*p.stack.driver)) : std::string()},
                              {"compile_only", !p.stack.target.empty()},
                              {"available", p.available},
                              {"reason", p.reason}};
  if (!p.stack.target.empty()) e["target"] = p.stack.target;
  if (!p.available) return e;
  e["label"] = p.label;
  if (!p.stack.target.empty()) e["driver"] = p.info.value("driver", "");
  for (const auto& [key, value] : p.info.items())
    if (!e.contains(key)) e[key] = value;
  return e;
}

std::string timerLine(const nlohmann::ordered_json& info) {
  const auto& t = info["timer_query"];
  char buf[160];
  std::snprintf(buf, sizeof buf, "%s (query %.3g ms against %.3g ms of wall time, ratio %.3f) -> %s",
                t.value("trusted", false) ? "trusted" : "not trusted", t.value("gpu_median_ms", 0.0),
                t.value("wall_median_ms", 0.0), t.value("ratio", 0.0), info.value("timing_source", "").c_str());
  return buf;
}

void printStacks(const std::vector<StackProbe>& stacks, const std::vector<std::string>& notes, std::ostream& out) {
  for (std::size_t i = 0; i < stacks.size(); ++i) {
    const StackProbe& p = stacks[i];
    out << "stack " << i + 1 << "  " << p.flags
        << (p.available ? "  = " + p.label : "") << '\n';
    if (!p.available) {
      out << "  unavailable     " << p.reason << '\n';
      continue;
    }
    const auto& j = p.info;
    if (j.contains("target")) {
      const std::string pci = j.value("pci_id", "");
      out << "  compile only    " << j.value("gpu_vendor", "") << ": " << j.value("renderer", "")
          << (pci.empty() ? "" : ", PCI id " + pci) << ", " << j.value("driver", "") << " (" << j.value("generation", "") << ")\n";
      if (j.value("api", "") == "vulkan")
        out << "  Vulkan          " << j.value("version", "");
      else
        out << "  OpenGL          " << j.value("version", "") << " (context " << j.value("context_version", "")
            << (j.value("api", "") == "gles" ? " es)" : " core)");
      out << "; nothing executes: `texbench compile --targets " << j.value("target", "") << "`\n";
      continue;
    }
    out << "  renderer        " << j.value("renderer", "") << " (" << j["device"].value("name", "") << ")\n";
    out << "  OpenGL          " << j.value("version", "") << " (context " << j.value("context_version", "")
        << (j.value("api", "") == "gles" ? " es)\n" : " core)\n");
    out << "  timer queries   " << timerLine(j) << '\n';
    for (const auto& l : j["limitations"]) {
      out << "  limitation      " << l.value("feature", "") << " missing (needs " << l.value("needs", "")
          << "): " << l.value("affects", "") << '\n';
    }
  }
  for (const std::string& n : notes) out << "note: " << n << '\n';
}

int infoAll(bool json) {
  std::vector<std::string> notes;
  std::vector<StackProbe> stacks;
  const std::string exe = selfExecutable();
  const std::vector<StackRequest> candidates = candidateStacks(notes);
  // Each probe is a process that waits on its context: two at a time a core (29 compile targets
  // alone took 24 s one after the other here).
  stacks.resize(candidates.size());
  std::atomic<std::size_t> next{0};
  const unsigned workers = std::max(1u, 2 * std::thread::hardware_concurrency());
  std::vector<std::thread> pool;
  for (unsigned w = 0; w < workers && w < candidates.size(); ++w)
    pool.emplace_back([&] {
      for (std::size_t i = next++; i < candidates.size(); i = next++) {
        // An exception must not leave a thread (std::terminate): the stack says why instead.
        try {
          stacks[i] = probeStack(exe, candidates[i], 90, i);
        } catch (const std::exception& e) {
          stacks[i] = StackProbe{candidates[i], stackFlags(candidates[i]), "", false, oneLine(e.what()), {}};
        }
      }
    });
  for (std::thread& t : pool) t.join();
  if (json) {
    nlohmann::ordered_json list = nlohmann::ordered_json::array();
    for (const StackProbe& p : stacks) list.push_back(stackJson(p));
    const nlohmann::ordered_json doc = {{"schema_version", kInfoSchemaVersion},
                                        {"texbench_version", TEXBENCH_VERSION},
                                        {"stacks", list},
                                        {"notes", notes}};
    std::cout << jsonText(doc) << '\n';
  } else {
    printStacks(stacks, notes, std::cout);
  }
  return 0;
}

// `info --target NAME`: the compile-only stack, described by a process under the drm-shim.
int infoTarget(const std::string& name, const std::vector<std::string>& argv, bool json) {
  const CompileTarget& target = findTarget(name);
  enterTarget(target, argv);
  nlohmann::ordered_json doc;
  if (target.api != CompileApi::vulkan) {
    doc = targetInfoJson(openTargetContext(target));
  } else {
    doc = vulkanTargetInfoJson(openVulkanTarget(target));
  }
  doc["schema_version"] = kInfoSchemaVersion;
  doc["texbench_version"] = TEXBENCH_VERSION;
  if (json) {
    std::cout << jsonText(doc) << '\n';
    return 0;
  }
  for (const auto& [key, value] : doc.items())
    if (!value.is_object()) std::printf("%-22s%s\n", key.c_str(), value.is_string() ? value.get<std::string>().c_str() : value.dump().c_str());
  return 0;
}

}  // namespace

std::function<int()> addInfoCommand(CLI::App& app, std::vector<std::string> argv) {
  CLI::App* cmd = app.add_subcommand("info",
                                     "Describe the GL backend, device and driver, and "
                                     "whether GPU timer queries can be trusted here");
  auto options = std::make_shared<ContextOptions>();
  auto json = std::make_shared<bool>(false);
  addContextOptions(*cmd, *options);
  auto all = std::make_shared<bool>(false);
  cmd->add_flag("--json", *json, "Print one JSON object instead of text");
  cmd->add_flag("--all", *all,
                "List every stack texbench can make here (each EGL device, OSMesa with each Gallium "
                "driver), each probed in its own process, with the reason where one fails");
  return [cmd, options, json, all, argv = std::move(argv)]() -> int {
    if (!cmd->parsed()) return -1;
    if (!options->target.empty()) {
      for (const char* flag : {"--backend", "--device", "--driver", "--all"})
        if (cmd->count(flag) > 0) throw UsageError(std::string("--target picks the stack; drop ") + flag);
      return infoTarget(options->target, argv, *json);
    }
    if (*all) {
      for (const char* flag : {"--backend", "--device", "--driver"})
        if (cmd->count(flag) > 0)
          throw UsageError(std::string("info --all lists every stack; drop ") + flag + ", or drop --all to describe one");
      return infoAll(*json);
    }
    const InfoReport report = gatherInfo(toContextRequest(*options));
    if (*json)
      std::cout << jsonText(toJson(report)) << '\n';
    else
      printText(report, std::cout);
    return 0;
  };
}

}  // namespace texbench
