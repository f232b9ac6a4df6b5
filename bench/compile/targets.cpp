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

// The GPUs Mesa 22.3.6's drivers answered for on this machine kind (docs/compile.md, "Targets").
// Intel's Gen4 to Gen6 are left out: texbench's techniques need GL 3.3 core, which they lack.
// NVIDIA's nv50 family: G80 and GT215, its first and last chips; G84 and GT200 compiled every
// program of the quick suite to the same figures as G80 (measured), so they add time and no answer.
// AMD: one family for each GFX level ACO compiles for (the other families of a level share its
// compiler and differ in unit counts, which RADV's statistics do not depend on).
constexpr CompileApi kGl = CompileApi::gl;
constexpr CompileApi kVk = CompileApi::vulkan;
constexpr std::string_view kIntelPlatform = "INTEL_STUB_GPU_PLATFORM";
constexpr std::string_view kChipset = "NOUVEAU_CHIPSET";
constexpr std::string_view kFamily = "RADV_FORCE_FAMILY";
constexpr CompileApi kEs = CompileApi::gles;
constexpr std::string_view kAdreno = "FD_GPU_ID";
constexpr std::string_view kMali = "PAN_GPU_ID";
// The mobile GPUs (measured with Mesa 22.3.6's shims, docs/compile.md "Mobile targets"): one per
// generation of each compiler. Adreno 3xx to 5xx through freedreno's GL ES (a3xx's context is GL
// ES 3.0, so its programs are GLSL ES 3.00), 6xx through turnip (freedreno's GL ES gives 6xx too;
// turnip is the driver Android ships on them). Mali: the first of each compiler's ISA that panfrost
// models (Midgard T860, Bifrost v6 G72 and v7 G52, Valhall v9 G57; 22.3 models no G78). V3D 4.2,
// the shim's one model. Vivante: etnaviv's shim models a GC400, which offers GL ES 2.0 only.
constexpr std::array<CompileTarget, 39> kTargets{{
    {"ivb", "intel", kGl, "crocus", "Gen7 Ivy Bridge (GL 4.2)", "intel", kIntelPlatform, "ivb", "(IVB"},
    {"hsw", "intel", kGl, "crocus", "Gen7.5 Haswell", "intel", kIntelPlatform, "hsw", "(HSW"},
    {"bdw", "intel", kGl, "iris", "Gen8 Broadwell", "intel", kIntelPlatform, "bdw", "(BDW"},
    {"skl", "intel", kGl, "iris", "Gen9 Skylake", "intel", kIntelPlatform, "skl", "(SKL"},
    {"icl", "intel", kGl, "iris", "Gen11 Ice Lake", "intel", kIntelPlatform, "icl", "(ICL"},
    {"tgl", "intel", kGl, "iris", "Gen12 Tiger Lake (Xe-LP)", "intel", kIntelPlatform, "tgl", "(TGL"},
    {"dg2", "intel", kGl, "iris", "Xe-HPG DG2 (Arc)", "intel", kIntelPlatform, "dg2", "(DG2"},
    {"g80", "nvidia", kGl, "nouveau", "Tesla G80 (GeForce 8800, nv50; GL 3.3)", "nouveau", kChipset, "50", "NV50"},
    {"gt215", "nvidia", kGl, "nouveau", "Tesla GT215 (GeForce GT 240, nv50; GL 3.3)", "nouveau", kChipset, "a3", "NVA3"},
    {"gf100", "nvidia", kGl, "nouveau", "Fermi GF100 (GeForce GTX 480)", "nouveau", kChipset, "c0", "NVC0"},
    {"gk104", "nvidia", kGl, "nouveau", "Kepler GK104 (GeForce GTX 680)", "nouveau", kChipset, "e4", "NVE4"},
    {"gk110", "nvidia", kGl, "nouveau", "Kepler GK110 (GeForce GTX 780)", "nouveau", kChipset, "f0", "NVF0"},
    {"gm107", "nvidia", kGl, "nouveau", "Maxwell GM107 (GeForce GTX 750)", "nouveau", kChipset, "117", "NV117"},
    {"gm204", "nvidia", kGl, "nouveau", "Maxwell GM204 (GeForce GTX 980)", "nouveau", kChipset, "124", "NV124"},
    {"gp104", "nvidia", kGl, "nouveau", "Pascal GP104 (GeForce GTX 1080)", "nouveau", kChipset, "134", "NV134"},
    {"gv100", "nvidia", kGl, "nouveau", "Volta GV100 (Titan V)", "nouveau", kChipset, "140", "NV140"},
    {"tu102", "nvidia", kGl, "nouveau", "Turing TU102 (GeForce RTX 2080 Ti)", "nouveau", kChipset, "162", "NV162"},
    {"tahiti", "amd", kVk, "radv", "GCN 1, GFX6 Tahiti (Radeon HD 7970)", "", kFamily, "tahiti", "RADV TAHITI"},
    {"bonaire", "amd", kVk, "radv", "GCN 2, GFX7 Bonaire (Radeon R7 260X)", "", kFamily, "bonaire", "RADV BONAIRE"},
    {"polaris10", "amd", kVk, "radv", "GCN 4, GFX8 Polaris 10 (Radeon RX 480)", "", kFamily, "polaris10", "RADV POLARIS10"},
    {"vega10", "amd", kVk, "radv", "GCN 5, GFX9 Vega 10 (Radeon RX Vega 64)", "", kFamily, "vega10", "RADV VEGA10"},
    {"navi10", "amd", kVk, "radv", "RDNA 1, GFX10 Navi 10 (Radeon RX 5700 XT)", "", kFamily, "navi10", "RADV NAVI10"},
    {"navi21", "amd", kVk, "radv", "RDNA 2, GFX10.3 Navi 21 (Radeon RX 6800)", "", kFamily, "navi21", "RADV NAVI21"},
    {"gfx1100", "amd", kVk, "radv", "RDNA 3, GFX11 Navi 31 (Radeon RX 7900)", "", kFamily, "gfx1100", "RADV GFX1100"},
    {"anv-hsw", "intel", kVk, "hasvk", "Gen7.5 Haswell, through Vulkan (hasvk)", "intel", kIntelPlatform, "hsw", "(HSW"},
    {"anv-skl", "intel", kVk, "anv", "Gen9 Skylake, through Vulkan (ANV)", "intel", kIntelPlatform, "skl", "(SKL"},
    {"anv-tgl", "intel", kVk, "anv", "Gen12 Tiger Lake, through Vulkan (ANV)", "intel", kIntelPlatform, "tgl", "(TGL"},
    {"anv-dg2", "intel", kVk, "anv", "Xe-HPG DG2, through Vulkan (ANV)", "intel", kIntelPlatform, "dg2", "(DG2"},
    {"a307", "qualcomm", kEs, "freedreno", "Adreno 307 (a3xx; GL ES 3.0)", "freedreno", kAdreno, "307", "FD307", 8},
    {"a420", "qualcomm", kEs, "freedreno", "Adreno 420 (a4xx; GL ES 3.1)", "freedreno", kAdreno, "420", "FD420", 32},
    {"a530", "qualcomm", kEs, "freedreno", "Adreno 530 (a5xx; GL ES 3.1)", "freedreno", kAdreno, "530", "FD530", 32},
    {"a618", "qualcomm", kVk, "turnip", "Adreno 618 (a6xx), through Vulkan (turnip)", "freedreno", kAdreno, "618", "Adreno (TM) 618"},
    {"a630", "qualcomm", kVk, "turnip", "Adreno 630 (a6xx), through Vulkan (turnip)", "freedreno", kAdreno, "630", "Adreno (TM) 630"},
    {"a660", "qualcomm", kVk, "turnip", "Adreno 660 (a6xx gen 4), through Vulkan (turnip)", "freedreno", kAdreno, "660", "Adreno (TM) 660"},
    {"t860", "arm", kEs, "panfrost", "Mali-T860 (Midgard; GL ES 3.1)", "panfrost", kMali, "0x860", "Mali-T860", 1},
    {"g72", "arm", kEs, "panfrost", "Mali-G72 (Bifrost v6; GL ES 3.1)", "panfrost", kMali, "0x6221", "Mali-G72", 4},
    {"g52", "arm", kEs, "panfrost", "Mali-G52 (Bifrost v7; GL ES 3.1)", "panfrost", kMali, "0x7212", "Mali-G52", 8},
    {"g57", "arm", kEs, "panfrost", "Mali-G57 (Valhall v9; GL ES 3.1)", "panfrost", kMali, "0x9093", "Mali-G57", 16},
    {"v3d42", "broadcom", kEs, "v3d", "VideoCore VI, V3D 4.2 (Raspberry Pi 4; GL ES 3.0)", "v3d", "", "", "V3D 4.2", 16},
}};
// The machine's own GPU through its installed Vulkan driver (NVIDIA's, AMD's, Intel's).
constexpr CompileTarget kDevice{"device", "", kVk, "vulkan", "this machine's GPU, through its own Vulkan driver", "", "", "", ""};

constexpr std::array<std::string_view, 13> kGroups{"all",      "intel",   "nvidia",  "amd",    "qualcomm",
                                                   "arm",      "broadcom", "vivante", "desktop", "mobile",
                                                   "gl",       "gles",     "vulkan"};
// Why a maker's group has no target, where it has none.
constexpr std::string_view kNoVivante =
    "has no target: etnaviv's shim models one Vivante GPU, a GC400, and its driver offers OpenGL ES 2.0 only "
    "(asked for 3.0: EGL_BAD_MATCH); texbench's programs are GLSL ES 3.00 at least";

constexpr const char* kMarker = "TEXBENCH_COMPILE_TARGET";  // set in a target's process
constexpr const char* kHowToBuild = "build it with scripts/drm-shim (scripts/setup does)";
constexpr const char* kHowToBuildMobile = "build them with scripts/drm-shim --mobile (about eight minutes, once)";

bool mobileVendor(std::string_view v) { return v == "qualcomm" || v == "arm" || v == "broadcom" || v == "vivante"; }

bool inGroup(const CompileTarget& t, std::string_view group) {
  if (group == "all") return true;
  if (group == "gl") return t.api == CompileApi::gl;
  if (group == "gles") return t.api == CompileApi::gles;
  if (group == "vulkan") return t.api == CompileApi::vulkan;
  if (group == "mobile") return mobileVendor(t.vendor);
  if (group == "desktop") return !mobileVendor(t.vendor);
  return t.vendor == group;
}

bool mobileShim(std::string_view kind) { return kind == "freedreno" || kind == "panfrost" || kind == "v3d"; }

std::string knownTargets() {
  std::string s;
  for (const CompileTarget& t : kTargets) s.append(s.empty() ? "" : " ").append(t.name);
  s += " device; or a group:";
  for (std::string_view g : kGroups) s.append(" ").append(g);
  return s;
}

// A small file of the shim's cache ("" when there is none: the callers say what is missing).
std::string readText(const fs::path& p) {
  std::error_code ec;
  return fs::is_regular_file(p, ec) ? readInputFile(p.string(), kMaxJsonBytes) : std::string();
}

// The reason scripts/drm-shim wrote to a file, its line end cut ("" where there is none).
std::string reasonIn(const fs::path& p) {
  std::string why = readText(p);
  while (!why.empty() && (why.back() == '\n' || why.back() == ' ')) why.pop_back();
  return why;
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
  fs::path stamp = library.parent_path() / "shim.json";
  if (!fs::is_regular_file(stamp, ec)) stamp = library.parent_path() / "mobile.json";  // the mobile drivers'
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

const CompileTarget& deviceTarget() { return kDevice; }

const CompileTarget* knownTarget(std::string_view name) {
  for (const CompileTarget& t : kTargets)
    if (t.name == name) return &t;
  return name == kDevice.name ? &kDevice : nullptr;
}

const CompileTarget& findTarget(std::string_view name) {
  if (const CompileTarget* t = knownTarget(name)) return *t;
  throw UsageError("unknown compile target " + quoteValue(name) + "; use one of " + knownTargets());
}

std::vector<const CompileTarget*> parseTargets(std::string_view list) {
  std::vector<const CompileTarget*> out;
  std::set<std::string_view> seen, named;  // a target named twice is a mistake; a group may overlap
  const auto add = [&](const CompileTarget& t) {
    if (seen.insert(t.name).second) out.push_back(&t);
  };
  if (list.empty()) list = "all";
  std::size_t start = 0;
  while (start <= list.size()) {
    const std::size_t comma = std::min(list.find(',', start), list.size());
    const std::string_view name = list.substr(start, comma - start);
    if (std::find(kGroups.begin(), kGroups.end(), name) != kGroups.end()) {
      if (name == "vivante") throw UsageError("--targets vivante " + std::string(kNoVivante));
      for (const CompileTarget& t : kTargets)
        if (inGroup(t, name)) add(t);
    } else {
      const CompileTarget& t = findTarget(name);
      if (!named.insert(t.name).second) throw UsageError("--targets names " + std::string(t.name) + " twice");
      add(t);
    }
    start = comma + 1;
  }
  return out;
}

DrmShim findDrmShim(std::string_view kind) {
  if (mobileShim(kind)) {
    // Built with the mobile drivers into mobile/ beside the desktop shims (scripts/drm-shim --mobile).
    const fs::path base = fs::path(findDrmShim("intel").library).parent_path();
    const fs::path lib = base / "mobile" / ("lib" + std::string(kind) + "_noop_drm_shim.so");
    std::error_code ec;
    if (fs::is_regular_file(lib, ec)) return readShim(lib);
    const std::string why = reasonIn(base / "mobile-unavailable.txt");
    throw EnvironmentError("no mobile drivers in " + (base / "mobile").string() +
                           (why.empty() ? " (not built)" : " (the last build: " + why + ")") + "; " + kHowToBuildMobile);
  }
  const std::string file = "lib" + std::string(kind) + "_noop_drm_shim.so";
  const std::string how = std::string(kind == "intel" ? "Intel" : "nouveau") + " drivers";
  std::error_code ec;
  if (const char* given = std::getenv("TEXBENCH_DRM_SHIM"); given && *given) {
    if (!fs::is_regular_file(given, ec))
      throw EnvironmentError("TEXBENCH_DRM_SHIM names " + quoteValue(given, 200) + ", which is not a file; " + kHowToBuild);
    const fs::path lib = kind == "intel" ? fs::absolute(given) : fs::absolute(given).parent_path() / file;
    if (!fs::is_regular_file(lib, ec))
      throw EnvironmentError("no " + file + " beside TEXBENCH_DRM_SHIM's " + quoteValue(given, 200) + "; " + kHowToBuild);
    return readShim(lib);
  }
  const fs::path root = cacheRoot();
  const std::string version = installedDriverVersion();
  const fs::path wanted = root / version / file;
  if (!root.empty() && !version.empty() && fs::is_regular_file(wanted, ec)) return readShim(wanted);
  // This version's build left the shim out and said why: that, not another version's library.
  if (const std::string why = reasonIn(root / version / (std::string(kind) + "-unavailable.txt"));
      !version.empty() && !why.empty())
    throw EnvironmentError("no drm-shim for Mesa's " + how + " (the last build: " + why + "); " + kHowToBuild);
  // Another version's build is still worth naming: the check against the driver says what differs.
  if (!root.empty() && fs::is_directory(root, ec)) {
    for (const fs::directory_entry& e : fs::directory_iterator(root, ec)) {
      const fs::path lib = e.path() / file;
      if (fs::is_regular_file(lib, ec)) return readShim(lib);
    }
  }
  const std::string why = reasonIn(root / "unavailable.txt");
  throw EnvironmentError("no drm-shim for Mesa's " + how + " in " + (root.empty() ? "$HOME/.cache" : root.string()) +
                         (why.empty() ? "" : " (the last build: " + why + ")") + "; " + kHowToBuild);
}

std::string mesaIcdFile(std::string_view driver) {
  // The loader's system folders, as Debian's libvulkan1 searches them.
  for (const char* dir : {"/usr/share/vulkan/icd.d", "/etc/vulkan/icd.d", "/usr/local/share/vulkan/icd.d"}) {
    std::error_code ec;
    if (!fs::is_directory(dir, ec)) continue;
    const std::string prefix = std::string(driver) + "_icd.";
    for (const fs::directory_entry& e : fs::directory_iterator(dir, ec)) {
      const std::string name = e.path().filename().string();
      if (name.rfind(prefix, 0) == 0 && name.size() > 5 && name.substr(name.size() - 5) == ".json") return e.path().string();
    }
  }
  return "";
}

bool isMobileTarget(const CompileTarget& target) { return mobileVendor(target.vendor); }

namespace {

// Where the system's DRI drivers are (Debian's multiarch folder), kept after the mobile ones so
// that EGL still finds its software device.
std::string systemDriDirs() {
  std::string out;
  for (const char* d : {"/usr/lib/x86_64-linux-gnu/dri", "/usr/lib/aarch64-linux-gnu/dri", "/usr/lib/dri"}) {
    std::error_code ec;
    if (fs::is_directory(d, ec)) out.append(":").append(d);
  }
  return out;
}

}  // namespace

std::vector<std::pair<std::string, std::string>> targetEnvironment(const CompileTarget& target) {
  std::vector<std::pair<std::string, std::string>> env;
#ifdef __SANITIZE_ADDRESS__
  // Measured: under AddressSanitizer nouveau on its shim never returns from context creation (a
  // probe spun for ten minutes), and the Intel shim does not read its platform (every target
  // answers as Skylake, which openTargetContext would refuse by name after a context's cost).
  // Refused at once; RADV's null device has no shim and runs.
  if (!target.shim.empty())
    throw EnvironmentError("the " + std::string(target.shim) + " drm-shim does not work under AddressSanitizer (" +
                           (target.shim == "nouveau" ? "its driver never returns"
                            : target.shim == "intel" ? "every platform answers as Skylake"
                                                     : "the desktop shims fail there; the mobile ones are not run under it") +
                           "); use a build without sanitizers (scripts/build release)");
#endif
  if (!target.shim.empty()) {
    const DrmShim shim = findDrmShim(target.shim);
    std::string preload = shim.library;
    if (const char* old = std::getenv("LD_PRELOAD"); old && *old && !preloads(old, shim.library))
      preload += std::string(":") + old;
#ifdef __SANITIZE_ADDRESS__
    // The sanitizer build: ASan's runtime must come before the shim, whose constructor allocates
    // (a shim loaded first hands ASan memory it never saw, and it reports a use after free).
    if (const std::string asan = sanitizerRuntime(); !asan.empty()) preload = asan + ":" + preload;
#endif
    env.emplace_back("LD_PRELOAD", preload);
  }
  if (!target.env_key.empty()) env.emplace_back(std::string(target.env_key), std::string(target.env_value));
  if (target.driver == "nouveau") env.emplace_back("MESA_LOADER_DRIVER_OVERRIDE", "nouveau");
  const fs::path mobile = isMobileTarget(target) ? fs::path(findDrmShim(target.shim).library).parent_path() : fs::path();
  // freedreno prints its statistics only when asked (ir3_gallium.c); panfrost and v3d always do.
  if (target.driver == "freedreno") env.emplace_back("FD_MESA_DEBUG", "shaderdb");
  if (target.api == CompileApi::gles) env.emplace_back("LIBGL_DRIVERS_PATH", (mobile / "dri").string() + systemDriDirs());
  env.emplace_back("MESA_SHADER_CACHE_DISABLE", "true");
  env.emplace_back("GALLIUM_THREAD", "0");
  env.emplace_back(kMarker, std::string(target.name));
  if (target.api != CompileApi::vulkan) {
    // Only Mesa's EGL: on a machine with another vendor's GPU (NVIDIA's EGL through glvnd) its
    // device would be listed too, and the shim's device must be the one chosen.
    constexpr const char* kMesaVendor = "/usr/share/glvnd/egl_vendor.d/50_mesa.json";
    std::error_code ec;
    if (fs::is_regular_file(kMesaVendor, ec)) env.emplace_back("__EGL_VENDOR_LIBRARY_FILENAMES", kMesaVendor);
  } else if (target.name != kDevice.name) {
    // Only the target's driver (the loader then lists its device alone), and no device-select
    // layer: Mesa's crashed vulkaninfo on RADV's null device (platform notes).
    const std::string icd = target.driver == "turnip" ? (mobile / "vulkan" / "freedreno_icd.json").string()
                            : mesaIcdFile(target.driver == "radv" ? "radeon" : target.driver == "hasvk" ? "intel_hasvk" : "intel");
    if (icd.empty())
      throw EnvironmentError("no Vulkan ICD for Mesa's " + std::string(target.driver) +
                             " (mesa-vulkan-drivers is not installed): scripts/setup installs it");
    env.emplace_back("VK_ICD_FILENAMES", icd);
    env.emplace_back("NODEVICE_SELECT", "1");
  }
  return env;
}

void enterTarget(const CompileTarget& target, const std::vector<std::string>& argv) {
  const auto env = targetEnvironment(target);
  const char* marker = std::getenv(kMarker);
  const bool preloaded = target.shim.empty() || preloads(std::getenv("LD_PRELOAD"), findDrmShim(target.shim).library);
  if (marker && target.name == marker && preloaded) return;
  std::fflush(nullptr);
  std::vector<std::string> vars;
  for (char** e = environ; e && *e; ++e) {
    const std::string_view var(*e);
    const std::string_view key = var.substr(0, var.find('='));
    bool replaced = key == "MESA_LOADER_DRIVER_OVERRIDE" || key == "LIBGL_ALWAYS_SOFTWARE" || key == "GALLIUM_DRIVER" ||
                    (target.api == CompileApi::vulkan && target.name != kDevice.name && key == "VK_DRIVER_FILES");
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
