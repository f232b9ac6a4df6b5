#include "cli/compile_command.hpp"
#include "cli/technique_options.hpp"

#include <unistd.h>

#include <cstdio>
#include <ctime>
#include <filesystem>
#include <iostream>
#include <map>
#include <memory>

#include <nlohmann/json.hpp>

#include "cli/run_options.hpp"
#include "compile/compile_files.hpp"
#include "compile/compile_launch.hpp"
#include "compile/compile_worker.hpp"
#include "compile/pixel_estimate.hpp"
#include "compile/step_costs.hpp"
#include "compile/target_context.hpp"
#include "compile/targets.hpp"
#include "compile/vulkan/vk_device.hpp"
#include "compile/vulkan/vulkan_target.hpp"
#include "compile/vulkan/vulkan_worker.hpp"
#include "core/atomic_file.hpp"
#include "core/child_process.hpp"
#include "core/clock.hpp"
#include "core/errors.hpp"
#include "core/frame_size.hpp"
#include "core/parse.hpp"
#include "core/stop_signal.hpp"
#include "gl/offscreen_target.hpp"
#include "report/machine.hpp"
#include "report/run_reader.hpp"
#include "suite/suites.hpp"
#include "report/json_text.hpp"

namespace texbench {
namespace {

namespace fs = std::filesystem;

struct CompileOptions {
  std::string suite = "quick";
  std::string targets = "all";
  std::string out;
  std::string filter;
  std::string size = "512x512";
  int jobs = 0;  // 0: one a core
  std::string steps_from;  // a timing run with --count-steps: estimate.csv
  std::string targets_from;  // a compile run whose targets to compile (the gate's other side)
  bool list = false;
  bool quiet = false;
  std::string worker_target;  // hidden: this process is one target's child
  std::vector<std::string> folders;  // --techniques
  std::string shaders;               // --shaders: the built-ins' GLSL from this shaders/ tree
  std::vector<std::string> argv;
};

std::vector<ConfigSpec> selection(const CompileOptions& o, const TechniqueCatalog& catalog) {
  std::vector<ConfigSpec> configs = loadSuite(catalog, o.suite);
  if (!o.filter.empty()) configs = filterConfigs(std::move(configs), Pattern("--filter", o.filter));
  if (configs.empty()) throw UsageError("no configs left to compile after --filter");
  return configs;
}

CompileSettings settingsOf(const CompileOptions& o, const std::string& inputs) {
  const auto [w, h] = parseFrameSize(o.size);
  return {w, h, inputs};
}

// One target's child: under the shim, every config compiled, its own compile directory written.
int compileWorker(const CompileOptions& o) {
  const CompileTarget& target = findTarget(o.worker_target);
  enterTarget(target, o.argv);
  const auto start = Clock::now();
  const TechniqueCatalog catalog = loadCatalog(o.folders, o.shaders);
  const std::vector<ConfigSpec> configs = selection(o, catalog);
  const CompileSettings s = settingsOf(o, fs::path(o.out).parent_path() / "inputs");
  const StopOnSignal stop;
  std::vector<CompileRow> rows;
  nlohmann::ordered_json meta;
  if (target.api != CompileApi::vulkan) {
    TargetContext tc = openTargetContext(target);
    // A size this target's driver cannot draw is the target's one failure, said once (the
    // child's last line), not a failed row per config.
    { const OffscreenTarget probe({s.width, s.height, 0}, tc.caps); }
    rows = compileConfigs(*tc.context, tc.caps, catalog, configs, std::string(target.name), std::string(target.vendor), s,
                          {}, stop.flag());
    meta = targetInfoJson(tc);
  } else {
    const VulkanTarget vt = openVulkanTarget(target);
    rows = compileConfigsVulkan(vt, catalog, configs, s, stop.flag());
    meta = vulkanTargetInfoJson(vt);
  }
  // Stopped part-way: its rows are not the target's, and its parent reads none of them.
  if (stop.stopped()) return kStoppedExitCode;
  makeRunDir(o.out, false, false);
  writeFileAtomically(o.out + "/" + kCompileCsv, compileCsv(rows));
  writeFileAtomically(o.out + "/" + kCompileJson, jsonText(compileJson(rows, meta), -1) + "\n");
  meta["configs"] = configs.size();
  meta["seconds"] = secondsSince(start);
  writeFileAtomically(o.out + "/meta.json", jsonText(meta) + "\n");
  return 0;
}

// What every target's child is given: the same selection and frame size.
std::vector<std::string> childSelectionArgs(const CompileOptions& o, const TechniqueCatalog& catalog) {
  std::vector<std::string> args{"compile", "--suite", o.suite, "--size", o.size, "--quiet"};
  if (!o.filter.empty()) args.insert(args.end(), {"--filter", o.filter});
  for (const std::string& f : catalog.folders()) args.insert(args.end(), {"--techniques", f});
  if (!o.shaders.empty()) args.insert(args.end(), {"--shaders", o.shaders});
  return args;
}

void printSummary(const std::vector<TargetOutcome>& outcomes, const std::vector<CompileRow>& rows, std::ostream& out) {
  for (const TargetOutcome& t : outcomes) {
    if (t.stopped) {
      out << t.target << "  " << t.reason << '\n';
      continue;
    }
    if (!t.ok) {
      out << t.target << "  failed: " << t.reason << '\n';
      continue;
    }
    std::map<std::string, int> configs_by_status;  // a config's worst row
    std::map<std::string, std::string> worst;
    for (const CompileRow& r : rows) {
      if (r.target != t.target) continue;
      std::string& w = worst[r.name];
      if (r.status == CompileStatus::failed || r.status == CompileStatus::skipped) w = std::string(compileStatusName(r.status));
      else if (w.empty()) w = "compiled";
    }
    for (const auto& [name, w] : worst) ++configs_by_status[w];
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.1f s", t.seconds);
    const bool vulkan = t.meta.value("api", "") == "vulkan";
    const std::string pci = t.meta.value("pci_id", "");
    out << t.target << "  " << t.meta.value("renderer", "") << (pci.empty() ? "" : ", PCI " + pci)
        << (vulkan ? ", Vulkan " : t.meta.value("api", "") == "gles" ? ", GL ES " : ", GL ") << t.meta.value("context_version", "") << ": " << configs_by_status["compiled"] << " compiled, "
        << configs_by_status["failed"] << " failed, " << configs_by_status["skipped"] << " skipped (" << buf << ")\n";
  }
}

nlohmann::ordered_json targetsMeta(const std::vector<TargetOutcome>& outcomes) {
  nlohmann::ordered_json list = nlohmann::ordered_json::array();
  for (const TargetOutcome& t : outcomes) {
    nlohmann::ordered_json e = {{"target", t.target}, {"ok", t.ok}, {"reason", t.reason}, {"seconds", t.seconds}};
    for (const auto& [k, v] : t.meta.items())
      if (!e.contains(k)) e[k] = v;
    list.push_back(std::move(e));
  }
  return list;
}

// The steps per pixel a timing run counted (--count-steps), for the per-pixel estimate.
std::vector<StepsTaken> stepsTaken(const std::string& dir) {
  const RunData run = readRun(dir, Samples::skipped);
  requireFinished(run);
  std::vector<StepsTaken> out;
  // Read checked (checkRunMeta): a "stack" is an object, its label a string.
  const auto stack = run.meta.find("stack");
  const std::string renderer =
      stack != run.meta.end() && stack->contains("label") ? (*stack)["label"].get<std::string>() : std::string();
  for (const ConfigResult& r : run.results)
    if (r.has_steps && r.status == Status::ok)
      out.push_back({r.spec.name, r.spec.technique, r.form, r.steps_linear_mean, r.steps_binary_mean, r.nsPerFragment(), renderer});
  if (out.empty())
    throw UsageError("--steps-from " + dir + " has no steps counted: measure it with texbench run --count-steps");
  return out;
}

// Whether `name` is in the comma list itself, not only through a group.
bool namedInList(std::string_view list, std::string_view name) {
  std::size_t start = 0;
  while (start <= list.size()) {
    const std::size_t comma = std::min(list.find(',', start), list.size());
    if (list.substr(start, comma - start) == name) return true;
    start = comma + 1;
  }
  return false;
}

// The targets that can start here. One named by itself that cannot is refused (exit 2); one a group
// brought is left out with its reason, which the summary and meta.json say.
std::vector<const CompileTarget*> availableTargets(const std::vector<const CompileTarget*>& asked, std::string_view list,
                                                   std::vector<TargetOutcome>& unavailable) {
  std::vector<const CompileTarget*> out;
  for (const CompileTarget* t : asked) {
    try {
      targetEnvironment(*t);  // its shim and ICD are found, or it says which is missing
      // This machine's GPU: whether Vulkan lists one is known only by asking it (what the
      // child would be refused with, said before anything is written).
      if (t->name == deviceTarget().name) VulkanDevice probe(DeviceChoice{"", true});
      out.push_back(t);
    } catch (const EnvironmentError& e) {
      if (namedInList(list, t->name)) throw;
      TargetOutcome u;
      u.target = std::string(t->name);
      u.reason = std::string("unavailable: ") + e.what();
      unavailable.push_back(std::move(u));
    }
  }
  if (out.empty() && !unavailable.empty())
    throw EnvironmentError("none of the targets asked for can start here (" + unavailable.front().target + ": " +
                           unavailable.front().reason + ")");
  return out;
}

int compileCommand(const CompileOptions& o) {
  const TechniqueCatalog catalog = loadCatalog(o.folders, o.shaders);
  const std::vector<ConfigSpec> configs = selection(o, catalog);
  const std::vector<StepsTaken> taken = o.steps_from.empty() ? std::vector<StepsTaken>{} : stepsTaken(o.steps_from);
  std::string target_list = o.targets;
  if (!o.targets_from.empty()) {
    if (!isCompileRun(o.targets_from))
      throw UsageError("--targets-from " + o.targets_from + " is not a compile run (it has no compile.csv)");
    // readCompileRun refuses a meta.json that names no targets, or names one badly.
    std::string names = compileTargetList(readCompileRun(o.targets_from).meta);
    for (char& c : names) c = c == ' ' ? ',' : c;
    target_list = names;  // every one named: one this build does not know is refused by name
  }
  const std::vector<const CompileTarget*> asked = parseTargets(target_list);
  settingsOf(o, "");  // a bad --size is refused before anything starts
  if (o.jobs < 0 || o.jobs > 64) throw UsageError("--jobs " + std::to_string(o.jobs) + " is not in 0..64 (0: one a core)");
  if (o.list) {
    for (const ConfigSpec& c : configs) std::cout << c.name << '\n';
    return 0;
  }
  std::vector<TargetOutcome> unavailable;
  const std::vector<const CompileTarget*> targets = availableTargets(asked, target_list, unavailable);
  DrmShim shim;  // the Intel shim's Mesa names the drivers' Mesa (every driver here is one Mesa)
  try {
    shim = findDrmShim("intel");
  } catch (const EnvironmentError&) {
  }
  const std::string dir = o.out.empty() ? defaultOutDir("reports/compile") : o.out;
  makeRunDir(dir, false, true);
  const auto start = Clock::now();
  const StopOnSignal stop;
  CompileLaunch launch;
  launch.exe = selfExecutable();
  launch.child_args = childSelectionArgs(o, catalog);
  launch.targets = targets;
  launch.scratch = dir + "/.work";
  fs::create_directories(launch.scratch + "/inputs");
  launch.jobs = o.jobs > 0 ? o.jobs : static_cast<int>(std::max(1L, sysconf(_SC_NPROCESSORS_ONLN)));
  launch.timeout_s = 120 + 5.0 * static_cast<double>(configs.size());
  launch.stop = stop.flag();
  if (!o.quiet)
    std::cerr << "compile: " << configs.size() << " configs for " << targets.size() << " targets, " << launch.jobs
              << " at a time\n";
  std::vector<TargetOutcome> outcomes = launchTargets(launch);
  // The drivers' Mesa: the shim's where there is one, else the first target's own (a run of AMD's
  // targets alone has no shim; a GPU's own driver is not Mesa's and does not count).
  std::string mesa_version = shim.mesa_version;
  for (const TargetOutcome& t : outcomes)
    if (mesa_version.empty() && t.ok && t.target != deviceTarget().name) mesa_version = t.meta.value("mesa_version", "");
  std::vector<std::string> order;
  for (const ConfigSpec& c : configs) order.push_back(c.name);
  const std::vector<CompileRow> rows = joinTargets(outcomes, order);

  // A signal (every target not finished then is said "stopped by a signal" or "not started: ...")
  // leaves the directory "interrupted", as a run directory's meta.json says: the readers take a
  // compile directory whole only when it says "complete".
  const bool interrupted = stop.stopped();
  nlohmann::ordered_json meta = {{"schema_version", kCompileSchemaVersion},
                                 {"kind", "compile"},
                                 {"status", interrupted ? "interrupted" : "complete"},
                                 {"texbench_version", TEXBENCH_VERSION},
                                 {"command", o.argv},
                                 {"suite", o.suite},
                                 {"filter", o.filter},
                                 {"size", o.size},
                                 {"configs", configs.size()},
                                 {"techniques", techniquesMeta(catalog, configs)},
                                 {"shaders", o.shaders.empty() ? "built-in" : o.shaders},
                                 {"mesa_version", mesa_version},
                                 {"drm_shim",
                                  {{"library", shim.library},
                                   {"mesa_version", shim.mesa_version},
                                   {"debian_version", shim.debian_version}}},
                                 {"targets", targetsMeta(outcomes)},
                                 {"unavailable", targetsMeta(unavailable)},
                                 {"machine", machineInfo()},
                                 {"wall_s", secondsSince(start)}};
  writeFileAtomically(dir + "/" + kCompileCsv, compileCsv(rows));
  writeFileAtomically(dir + "/" + kCompileJson, jsonText(compileJson(rows, meta), -1) + "\n");
  const StepCostReport steps = stepCosts(rows);
  if (!steps.rows.empty()) writeFileAtomically(dir + "/" + kStepCostsCsv, stepCostsCsv(steps));
  if (!taken.empty()) {
    const std::vector<PixelEstimate> estimates = estimatePixels(steps, taken);
    if (estimates.empty())
      std::cerr << "compile: no estimate per pixel: the suite has no ladder of unrolled step budgets to fit "
                   "(compile the claims or steps suite)\n";
    writeFileAtomically(dir + "/" + kEstimateCsv, estimateCsv(estimates));
  }
  writeFileAtomically(dir + "/meta.json", jsonText(meta) + "\n");
  std::error_code ec;
  fs::remove_all(launch.scratch, ec);
  fs::remove(dir + "/.texbench-run", ec);
  printSummary(outcomes, rows, std::cout);
  for (const TargetOutcome& t : unavailable) std::cout << t.target << "  " << t.reason << '\n';
  if (!o.quiet) std::cerr << "compile: " << dir << " (" << rows.size() << " rows, " << static_cast<int>(secondsSince(start)) << " s)\n";
  if (interrupted) return kStoppedExitCode;
  for (const TargetOutcome& t : outcomes)
    if (!t.ok) return static_cast<int>(ExitCode::failure);
  return 0;
}

}  // namespace

std::function<int()> addCompileCommand(CLI::App& app, std::vector<std::string> argv) {
  CLI::App* cmd = app.add_subcommand(
      "compile",
      "Compile every config of a suite with GPU compilers reached without their GPU (Intel's and "
      "NVIDIA's on Mesa's drm-shims, AMD's on RADV's null device, through GL or Vulkan) and report each "
      "program's instructions, registers, spills, code size, occupancy, cost estimates and widths");
  auto o = std::make_shared<CompileOptions>();
  o->argv = std::move(argv);
  cmd->add_option("--suite", o->suite, "A built-in suite (quick, default, steps, ...) or a suite file (default quick)");
  addTechniquesOption(*cmd, o->folders);
  cmd->add_option("--shaders", o->shaders,
                  "Read the built-in techniques' GLSL and common/ from this shaders/ tree, not the built-in copy");
  cmd->add_option("--targets", o->targets,
                  "Comma list of targets (Intel ivb..dg2 and anv-hsw..anv-dg2, NVIDIA g80..tu102, AMD tahiti..gfx1100, Qualcomm "
                  "a307..a660, Arm t860..g57, Broadcom v3d42, "
                  "device: this machine's GPU) and groups (intel, nvidia, amd, qualcomm, arm, broadcom, vivante, desktop, mobile, "
                  "gl, gles, vulkan, all; default all)");
  cmd->add_option("--targets-from", o->targets_from,
                  "Compile the targets another compile run compiled (its meta.json): the same set on both sides "
                  "of a compile gate, whatever each build's 'all' is")
      ->excludes(cmd->get_option("--targets"));
  cmd->add_option("--out", o->out, "The compile directory (default reports/compile/<UTC timestamp>; new or empty)");
  cmd->add_option("--filter", o->filter, "Only the configs whose name matches this regex (groups kept whole)");
  cmd->add_option("--size", o->size, "The frame drawn to compile the variant the driver uses (default 512x512)");
  cmd->add_option("--jobs", o->jobs, "Targets compiled at once (default: one a core)");
  cmd->add_option("--steps-from", o->steps_from,
                  "A timing run measured with --count-steps: estimate.csv, each target's estimated cycles per "
                  "pixel at the steps its marches took (a model), beside the run's ns per fragment");
  cmd->add_flag("--list", o->list, "Print the selected config names and exit");
  cmd->add_flag("--quiet", o->quiet, "No progress on stderr");
  cmd->add_option("--worker-target", o->worker_target)->group("");  // a target's child (compile_launch.cpp)
  return [cmd, o]() -> int {
    if (!cmd->parsed()) return -1;
    if (!o->worker_target.empty()) return compileWorker(*o);
    return compileCommand(*o);
  };
}

}  // namespace texbench
