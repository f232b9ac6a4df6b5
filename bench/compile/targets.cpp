#include "compile/targets.hpp"

#include <unistd.h>

#include <array>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include <nlohmann/json.hpp>

#include "core/child_process.hpp"
#include "core/errors.hpp"
#include "core/input_file.hpp"

extern char** environ;  // NOLINT: POSIX's process environment, copied for the exec

namespace texbench {
namespace {

namespace fs = std::filesystem;

// The platforms Mesa 22.3's drm-shim and drivers answered on this machine kind (platform notes);
// Gen4 to Gen6 (crocus too) are left out: texbench's techniques need GL 3.3 core, which they lack.
constexpr std::array<CompileTarget, 7> kTargets{{
    {"ivb", "ivb", "crocus", "Gen7 Ivy Bridge (GL 4.2)", "(IVB"},
    {"hsw", "hsw", "crocus", "Gen7.5 Haswell", "(HSW"},
    {"bdw", "bdw", "iris", "Gen8 Broadwell", "(BDW"},
    {"skl", "skl", "iris", "Gen9 Skylake", "(SKL"},
    {"icl", "icl", "iris", "Gen11 Ice Lake", "(ICL"},
    {"tgl", "tgl", "iris", "Gen12 Tiger Lake (Xe-LP)", "(TGL"},
    {"dg2", "dg2", "iris", "Xe-HPG DG2 (Arc)", "(DG2"},
}};

constexpr const char* kMarker = "TEXBENCH_COMPILE_TARGET";  // set in a target's process
constexpr const char* kHowToBuild = "build it with scripts/drm-shim (scripts/setup does)";

std::string knownTargets() {
  std::string s;
  for (const CompileTarget& t : kTargets) s.append(s.empty() ? "" : " ").append(t.name);
  return s;
}

// A small file of the shim's cache ("" when there is none: the callers say what is missing).
std::string readText(const fs::path& p) {
  std::error_code ec;
  return fs::is_regular_file(p, ec) ? readInputFile(p.string(), kMaxJsonBytes) : std::string();
}

fs::path cacheRoot() {
  if (const char* d = std::getenv("TEXBENCH_CACHE_DIR"); d && *d) return fs::path(d) / "drm-shim";
  if (const char* d = std::getenv("XDG_CACHE_HOME"); d && *d) return fs::path(d) / "texbench" / "drm-shim";
  if (const char* d = std::getenv("HOME"); d && *d) return fs::path(d) / ".cache" / "texbench" / "drm-shim";
  return {};
}

// The installed libgl1-mesa-dri's Debian version, from dpkg's own status file; "" elsewhere.
std::string installedDriverVersion() {
  std::ifstream in("/var/lib/dpkg/status");
  std::string line;
  bool ours = false;
  while (std::getline(in, line)) {
    if (line.rfind("Package: ", 0) == 0) ours = line == "Package: libgl1-mesa-dri";
    if (ours && line.rfind("Version: ", 0) == 0) return line.substr(9);
  }
  return "";
}

DrmShim readShim(const fs::path& library) {
  DrmShim shim{library.string(), "", "", installedDriverVersion()};
  std::error_code ec;
  const fs::path stamp = library.parent_path() / "shim.json";
  if (!fs::is_regular_file(stamp, ec)) return shim;
  try {
    const auto j = nlohmann::json::parse(readText(stamp));
    shim.mesa_version = j.value("mesa_version", "");
    shim.debian_version = j.value("debian_version", "");
  } catch (const nlohmann::json::exception&) {
    throw EnvironmentError("the drm-shim's " + stamp.string() + " is not JSON; " + kHowToBuild);
  }
  return shim;
}

#ifdef __SANITIZE_ADDRESS__
// The AddressSanitizer runtime this process runs with, from its own mappings ("" if none found).
std::string sanitizerRuntime() {
  std::ifstream maps("/proc/self/maps");
  std::string line;
  while (std::getline(maps, line)) {
    const std::size_t at = line.find('/');
    if (at != std::string::npos && line.find("/libasan.so", at) != std::string::npos) return line.substr(at);
  }
  return "";
}
#endif

bool preloads(const char* ld_preload, const std::string& library) {
  if (!ld_preload) return false;
  std::stringstream ss(ld_preload);
  std::string item;
  while (std::getline(ss, item, ':'))
    if (item == library) return true;
  return false;
}

}  // namespace

std::span<const CompileTarget> compileTargets() { return kTargets; }

const CompileTarget& findTarget(std::string_view name) {
  for (const CompileTarget& t : kTargets)
    if (t.name == name) return t;
  throw UsageError("unknown compile target " + quoteValue(name) + "; use one of " + knownTargets() + " or all");
}

std::vector<const CompileTarget*> parseTargets(std::string_view list) {
  std::vector<const CompileTarget*> out;
  if (list.empty() || list == "all") {
    for (const CompileTarget& t : kTargets) out.push_back(&t);
    return out;
  }
  std::set<std::string_view> seen;
  std::size_t start = 0;
  while (start <= list.size()) {
    const std::size_t comma = std::min(list.find(',', start), list.size());
    const std::string_view name = list.substr(start, comma - start);
    const CompileTarget& t = findTarget(name);
    if (!seen.insert(t.name).second) throw UsageError("--targets names " + std::string(t.name) + " twice");
    out.push_back(&t);
    start = comma + 1;
  }
  return out;
}

DrmShim findDrmShim() {
  std::error_code ec;
  if (const char* given = std::getenv("TEXBENCH_DRM_SHIM"); given && *given) {
    if (!fs::is_regular_file(given, ec))
      throw EnvironmentError("TEXBENCH_DRM_SHIM names " + quoteValue(given, 200) + ", which is not a file; " + kHowToBuild);
    return readShim(fs::absolute(given));
  }
  const fs::path root = cacheRoot();
  const std::string version = installedDriverVersion();
  const fs::path wanted = root / version / "libintel_noop_drm_shim.so";
  if (!root.empty() && !version.empty() && fs::is_regular_file(wanted, ec)) return readShim(wanted);
  // Another version's build is still worth naming: the check against the driver says what differs.
  if (!root.empty() && fs::is_directory(root, ec)) {
    for (const fs::directory_entry& e : fs::directory_iterator(root, ec)) {
      const fs::path lib = e.path() / "libintel_noop_drm_shim.so";
      if (fs::is_regular_file(lib, ec)) return readShim(lib);
    }
  }
  std::string why = readText(root / "unavailable.txt");
  while (!why.empty() && (why.back() == '\n' || why.back() == ' ')) why.pop_back();
  throw EnvironmentError("no drm-shim for Mesa's Intel drivers in " + (root.empty() ? "$HOME/.cache" : root.string()) +
                         (why.empty() ? "" : " (the last build: " + why + ")") + "; " + kHowToBuild);
}

std::vector<std::pair<std::string, std::string>> targetEnvironment(const CompileTarget& target, const DrmShim& shim) {
  std::string preload = shim.library;
  if (const char* old = std::getenv("LD_PRELOAD"); old && *old && !preloads(old, shim.library))
    preload += std::string(":") + old;
#ifdef __SANITIZE_ADDRESS__
  // The sanitizer build: ASan's runtime must come before the shim, whose constructor allocates
  // (a shim loaded first hands ASan memory it never saw, and it reports a use after free).
  if (const std::string asan = sanitizerRuntime(); !asan.empty()) preload = asan + ":" + preload;
#endif
  std::vector<std::pair<std::string, std::string>> env{
      {"LD_PRELOAD", preload},
      {"INTEL_STUB_GPU_PLATFORM", std::string(target.platform)},
      {"MESA_SHADER_CACHE_DISABLE", "true"},
      {"GALLIUM_THREAD", "0"},
      {kMarker, std::string(target.name)},
  };
  // Only Mesa's EGL: on a machine with another vendor's GPU (NVIDIA's EGL through glvnd) its
  // device would be listed too, and the shim's device must be the one chosen.
  constexpr const char* kMesaVendor = "/usr/share/glvnd/egl_vendor.d/50_mesa.json";
  std::error_code ec;
  if (fs::is_regular_file(kMesaVendor, ec)) env.emplace_back("__EGL_VENDOR_LIBRARY_FILENAMES", kMesaVendor);
  return env;
}

void enterTarget(const CompileTarget& target, const std::vector<std::string>& argv) {
  const DrmShim shim = findDrmShim();
  const char* marker = std::getenv(kMarker);
  if (marker && target.name == marker && preloads(std::getenv("LD_PRELOAD"), shim.library)) return;
  std::fflush(nullptr);
  const auto env = targetEnvironment(target, shim);
  std::vector<std::string> vars;
  for (char** e = environ; e && *e; ++e) {
    const std::string_view var(*e);
    const std::string_view key = var.substr(0, var.find('='));
    bool replaced = key == "MESA_LOADER_DRIVER_OVERRIDE" || key == "LIBGL_ALWAYS_SOFTWARE" || key == "GALLIUM_DRIVER";
    for (const auto& [k, v] : env) replaced = replaced || key == k;
    if (!replaced) vars.emplace_back(var);
  }
  for (const auto& [k, v] : env) vars.push_back(k + "=" + v);
  std::vector<char*> envp, args;
  for (std::string& v : vars) envp.push_back(v.data());
  envp.push_back(nullptr);
  std::vector<std::string> copy = argv;
  for (std::string& a : copy) args.push_back(a.data());
  args.push_back(nullptr);
  const std::string exe = selfExecutable();
  std::fflush(nullptr);
  ::execve(exe.c_str(), args.data(), envp.data());
  throw EnvironmentError("could not start " + exe + " under the drm-shim for " + std::string(target.name) + ": " +
                         std::strerror(errno));
}

std::string mesaVersionOf(std::string_view gl_version) {
  const std::size_t at = gl_version.find("Mesa ");
  if (at == std::string_view::npos) return "";
  std::string_view rest = gl_version.substr(at + 5);
  std::size_t end = 0;
  while (end < rest.size() && (std::isdigit(static_cast<unsigned char>(rest[end])) || rest[end] == '.')) ++end;
  return std::string(rest.substr(0, end));
}

std::string shimPciId() {
  // fopen, not an ifstream: the shim stands in for sysfs files through fopen and open.
  std::FILE* f = std::fopen("/sys/devices/pci0000:00/0000:00:02.0/device", "r");
  if (!f) return "";
  char buf[32] = {};
  const bool got = std::fgets(buf, sizeof buf, f) != nullptr;
  std::fclose(f);
  std::string id = got ? buf : "";
  while (!id.empty() && (id.back() == '\n' || id.back() == ' ')) id.pop_back();
  return id;
}

}  // namespace texbench
