#include "cli/stacks.hpp"

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "compile/targets.hpp"
#include "core/child_process.hpp"
#include "core/errors.hpp"
#include "core/input_file.hpp"
#include "gl/context.hpp"
#include "report/stack.hpp"

namespace texbench {
namespace {

namespace fs = std::filesystem;

// The child's last stderr line, without the "texbench: " every error of ours starts with.
std::string childReason(const std::string& err_path, const ChildOutcome& o) {
  std::string line = lastLine(err_path);
  constexpr std::string_view prefix = "texbench: ";
  if (line.rfind(prefix, 0) == 0) line.erase(0, prefix.size());
  return line.empty() ? "`texbench info` " + o.describe() : line;
}

}  // namespace

std::vector<StackRequest> candidateStacks(std::vector<std::string>& notes) {
  std::vector<StackRequest> out;
  try {
    // Each EGL device twice: desktop GL, and GL ES, the API of the phones and boards whose
    // programs texbench also writes (a device with one and not the other is said so).
    for (const DeviceInfo& d : listDevices(Backend::egl)) {
      out.push_back({Backend::egl, d.index, std::nullopt, GlApi::gl, ""});
      out.push_back({Backend::egl, d.index, std::nullopt, GlApi::gles, ""});
    }
  } catch (const std::exception& e) {
    notes.push_back(std::string("EGL devices could not be listed: ") + e.what());
  }
  for (GalliumDriver driver : galliumDrivers()) out.push_back({Backend::osmesa, std::nullopt, driver, GlApi::gl, ""});
  // The GPU compilers reached without their GPU, and this machine's own GPU through its Vulkan
  // driver, as compile-only stacks: each probed in its process, so one whose shim or driver is
  // missing is listed with the reason.
  for (const CompileTarget& t : compileTargets()) out.push_back({Backend::egl, std::nullopt, std::nullopt, GlApi::gl, std::string(t.name)});
  out.push_back({Backend::egl, std::nullopt, std::nullopt, GlApi::gl, std::string(deviceTarget().name)});
  return out;
}

StackProbe probeStack(const std::string& exe, const StackRequest& stack, double timeout_s, std::size_t tag) {
  StackProbe p{stack, stackFlags(stack), "", false, "", {}};
  // Probes run side by side (infoAll): each its own files, told apart by the caller's tag.
  const std::string base = (fs::temp_directory_path() / ("texbench-stack-" + std::to_string(getpid()) + "-" +
                                                         std::to_string(tag) + "-")).string();
  const std::string out_path = base + "out.json", err_path = base + "err.log";
  std::vector<std::string> argv{exe, "info"};
  for (std::string& f : stackArgs(stack)) argv.push_back(std::move(f));
  argv.push_back("--json");
  ChildOutcome o;
  try {
    o = runChild(argv, out_path, timeout_s, nullptr, 10, err_path);
  } catch (const std::exception& e) {
    p.reason = e.what();
    return p;
  }
  if (o.ok()) {
    try {
      p.info = nlohmann::ordered_json::parse(readInputFile(out_path, kMaxJsonBytes));
      p.available = true;
      p.label = stack.target.empty() ? stackLabel(p.info.value("renderer", ""), backendName(stack.backend), stack.api)
                                     : stack.target + " (compile only)";
    } catch (const std::exception& e) {
      p.reason = std::string("`texbench info` printed no JSON (") + oneLine(e.what()) + ")";
    }
  } else {
    p.reason = childReason(err_path, o);
  }
  std::error_code ec;
  fs::remove(out_path, ec);
  fs::remove(err_path, ec);
  return p;
}

}  // namespace texbench
