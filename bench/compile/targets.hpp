#pragma once
// The GPU compilers texbench reaches without their GPU, one target per GPU generation, each
// compiled in a process of its own whose environment makes the driver believe it runs on that GPU:
// - Intel (GL): Debian's crocus and iris on Mesa's i915 drm-shim (INTEL_STUB_GPU_PLATFORM);
// - NVIDIA (GL): Debian's nouveau on Mesa's nouveau drm-shim (NOUVEAU_CHIPSET), Tesla to Turing;
// - AMD (Vulkan): Debian's RADV on its own null device (RADV_FORCE_FAMILY), GCN 1 to RDNA 3;
// - Intel (Vulkan): ANV, and hasvk for Gen7/8, on the i915 drm-shim: the SPIR-V route to the same
//   back end as iris, a check on the Vulkan path;
// - Qualcomm (GL ES): freedreno's ir3 for Adreno 3xx to 5xx on the msm drm-shim (FD_GPU_ID);
//   (Vulkan): turnip for Adreno 6xx on the same shim, its binning pass a stage of its own;
// - Arm (GL ES): panfrost for Mali Midgard, Bifrost and Valhall on its shim (PAN_GPU_ID);
// - Broadcom (GL ES): v3d for VideoCore VI (V3D 4.2, Raspberry Pi 4) on its shim;
//   the mobile drivers are built by `scripts/drm-shim --mobile` (Debian ships none for amd64);
// - `device`: the Vulkan driver of this machine's own GPU, where it has one.
// The shims' devices execute nothing, so every target is a compile-only stack.
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace texbench {

enum class CompileApi { gl, gles, vulkan };  // gles: an OpenGL ES context, every program GLSL ES

struct CompileTarget {
  std::string_view name;        // texbench's short name, as --targets and compile.csv write it
  std::string_view vendor;      // intel nvidia amd qualcomm arm broadcom; "" for `device` (its GPU's own)
  CompileApi api = CompileApi::gl;
  std::string_view driver;      // the driver: crocus iris nouveau radv anv hasvk freedreno turnip panfrost v3d
  std::string_view generation;  // for people
  std::string_view shim;        // the drm-shim it needs: "intel", "nouveau", or "" (none)
  std::string_view env_key;     // what picks the GPU: INTEL_STUB_GPU_PLATFORM, NOUVEAU_CHIPSET, ...
  std::string_view env_value;   // Mesa's own name for it: "tgl", "162", "navi21"
  std::string_view renderer_tag;  // what the renderer or device name says of it: "(TGL", "NV162"
  // The width compile.csv's simd says for its programs where the compiler prints none (the GL ES
  // tilers): Adreno's wave (ir3's threadsize_base: 8 on a3xx, 32 on a4xx and a5xx), Mali's warp
  // (Bifrost G72 4, G52 8; Valhall 16; Midgard runs one thread a lane: 1), V3D's 16 lanes; 0
  // where the compiler names its own.
  int wave = 0;
};

// Every fixed target, Intel's GL ones first (ivb .. dg2), then NVIDIA's, AMD's and ANV's, each
// vendor oldest first; `device` is apart (deviceTarget), as it exists only on a machine with a GPU.
std::span<const CompileTarget> compileTargets();
const CompileTarget& deviceTarget();
// Throws UsageError naming the known targets and groups.
const CompileTarget& findTarget(std::string_view name);
// The same, or nullptr for a name no texbench target has (a reader names the file's line itself).
const CompileTarget* knownTarget(std::string_view name);
// A comma list of target names and groups: intel (iris, crocus and ANV), nvidia, amd, qualcomm,
// arm, broadcom, vivante, desktop (the first three makers'), mobile (the other four), gl, gles,
// vulkan, all (every fixed target; "" too); `device` only by name. Duplicates refused; a group
// with no target (vivante: etnaviv's one model is a GL ES 2.0 part) refused with the reason.
// Throws UsageError.
std::vector<const CompileTarget*> parseTargets(std::string_view list);

// A drm-shim library and what it was built from (shim.json beside it).
struct DrmShim {
  std::string library;
  std::string mesa_version;    // upstream, "22.3.6": must equal the driver's GL_VERSION Mesa
  std::string debian_version;  // the libgl1-mesa-dri revision it was built for
  std::string installed_version;  // the libgl1-mesa-dri installed now ("" where dpkg is not)
};

// The shim `kind` names ("intel", "nouveau"; the mobile ones "freedreno", "panfrost", "v3d" in
// the mobile/ folder beside them): TEXBENCH_DRM_SHIM (the Intel library's path; the others
// beside it) when set, else scripts/drm-shim's cache
// (${TEXBENCH_CACHE_DIR:-${XDG_CACHE_HOME:-~/.cache}/texbench}/drm-shim/<version>/), the entry
// for the installed libgl1-mesa-dri first. Throws EnvironmentError (exit 2) saying how to build
// it, with the reason the last build failed when scripts/drm-shim recorded one.
DrmShim findDrmShim(std::string_view kind = "intel");

// The environment a target's process starts with: its shim preloaded (if any), its GPU named,
// the disk cache off (every program compiled, none read back), Gallium's threaded context off (it
// drops synchronous debug callbacks, and the statistics arrive through one), and for Vulkan the
// one driver's ICD. Throws EnvironmentError when a piece is missing (the shim, the ICD).
std::vector<std::pair<std::string, std::string>> targetEnvironment(const CompileTarget& target);

// Makes this process a target's: when it is not one yet, execs this executable again with the
// same arguments and targetEnvironment (LD_PRELOAD only acts at start); returns when it is.
// Throws EnvironmentError when the exec fails.
void enterTarget(const CompileTarget& target, const std::vector<std::string>& argv);

// "Mesa 22.3.6" in a GL_VERSION or driver string -> "22.3.6"; "" when there is none.
std::string mesaVersionOf(std::string_view gl_version);

// Inside an Intel shim target's process, once its context exists: the PCI device id the shim
// reports ("0x9a49"), read from the sysfs file the shim stands in for; "" when it cannot be read.
std::string shimPciId();

// The Vulkan ICD file of a Mesa driver ("radeon", "intel", "intel_hasvk") in the loader's
// folders; "" when it is not installed.
std::string mesaIcdFile(std::string_view driver);

// Whether a target is one of the phones' and boards' (its drivers are scripts/drm-shim --mobile's).
bool isMobileTarget(const CompileTarget& target);

}  // namespace texbench
