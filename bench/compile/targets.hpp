#pragma once
// The GPU compilers texbench can reach without their GPU: Intel's production drivers in Debian's
// libgl1-mesa-dri (crocus for Gen7, iris for Gen8 and later), started on Mesa's drm-shim, a
// user-space stand-in for the i915 kernel driver (scripts/drm-shim builds it). A target is one
// GPU generation the shim impersonates; its process compiles with that generation's back end and
// draws nothing (command submission is a no-op), so a target is a compile-only stack.
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace texbench {

struct CompileTarget {
  std::string_view name;        // texbench's short name, as --targets and compile.csv write it
  std::string_view platform;    // INTEL_STUB_GPU_PLATFORM: Mesa's own codename for it
  std::string_view driver;      // the Gallium driver that serves it
  std::string_view generation;  // for people
  std::string_view renderer_tag;  // what the driver's renderer string says of it: "(TGL"
};

// ivb hsw bdw skl icl tgl dg2, oldest first.
std::span<const CompileTarget> compileTargets();
// Throws UsageError naming the known targets.
const CompileTarget& findTarget(std::string_view name);
// "all" (or "") for every target, else a comma list; duplicates refused. Throws UsageError.
std::vector<const CompileTarget*> parseTargets(std::string_view list);

// The shim library and what it was built from (shim.json beside it).
struct DrmShim {
  std::string library;
  std::string mesa_version;    // upstream, "22.3.6": must equal the driver's GL_VERSION Mesa
  std::string debian_version;  // the libgl1-mesa-dri revision it was built for
  std::string installed_version;  // the libgl1-mesa-dri installed now ("" where dpkg is not)
};

// TEXBENCH_DRM_SHIM (a library path) when set, else scripts/drm-shim's cache
// (${TEXBENCH_CACHE_DIR:-${XDG_CACHE_HOME:-~/.cache}/texbench}/drm-shim/<version>/), the entry
// for the installed libgl1-mesa-dri first. Throws EnvironmentError (exit 2) saying how to build
// it, with the reason the last build failed when scripts/drm-shim recorded one.
DrmShim findDrmShim();

// The environment a target's process starts with: the shim preloaded, the platform named, the
// disk cache off (every program compiled, none read back), Gallium's threaded context off (it
// drops synchronous debug callbacks, and the statistics arrive through one).
std::vector<std::pair<std::string, std::string>> targetEnvironment(const CompileTarget& target, const DrmShim& shim);

// Makes this process a target's: when it is not one yet, execs this executable again with the
// same arguments and targetEnvironment (LD_PRELOAD only acts at start); returns when it is.
// Throws EnvironmentError when the exec fails.
void enterTarget(const CompileTarget& target, const std::vector<std::string>& argv);

// "Mesa 22.3.6" in a GL_VERSION string -> "22.3.6"; "" when there is none.
std::string mesaVersionOf(std::string_view gl_version);

// Inside a target's process, once its context exists: the PCI device id the shim reports
// ("0x9a49"), read from the sysfs file the shim stands in for; "" when it cannot be read.
std::string shimPciId();

}  // namespace texbench
