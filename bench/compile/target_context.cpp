#include "compile/target_context.hpp"

#include "core/errors.hpp"

namespace texbench {
namespace {

// The driver a context must come from: a shim that did not take (or the wrong driver loaded)
// would otherwise file llvmpipe's programs under a GPU's name.
bool fromDriver(const CompileTarget& target, const GlCapabilities& caps) {
  if (target.shim == "nouveau") return caps.vendor == "nouveau";
  if (target.shim == "freedreno") return caps.vendor == "freedreno";
  if (target.shim == "panfrost") return caps.vendor == "Panfrost";
  if (target.shim == "v3d") return caps.vendor == "Broadcom";
  return caps.renderer.find("Intel") != std::string::npos;
}

}  // namespace

TargetContext openTargetContext(const CompileTarget& target) {
  if (target.api == CompileApi::vulkan)
    throw UsageError(std::string(target.name) + " compiles through Vulkan, not a GL context");
  TargetContext t;
  t.target = &target;
  t.shim = findDrmShim(target.shim);
  if (!t.shim.debian_version.empty() && !t.shim.installed_version.empty() &&
      t.shim.debian_version != t.shim.installed_version)
    throw EnvironmentError("the drm-shim at " + t.shim.library + " was built for libgl1-mesa-dri " + t.shim.debian_version +
                           ", but " + t.shim.installed_version + " is installed; rebuild it with scripts/drm-shim");
  ContextRequest request;
  request.backend = Backend::egl;
  request.debug = true;  // the compiler's statistics come as KHR_debug notifications
  request.api = target.api == CompileApi::gles ? GlApi::gles : GlApi::gl;
  t.context = createContext(request);
  t.caps = queryCapabilities(*t.context);
  if (!fromDriver(target, t.caps))
    throw EnvironmentError("the drm-shim did not start " + std::string(target.driver) + " for " + std::string(target.name) +
                           " (the context is " + t.caps.renderer + "); check " + t.shim.library + " with scripts/drm-shim");
  // The Intel shim falls back to Skylake when it does not see INTEL_STUB_GPU_PLATFORM (as under
  // AddressSanitizer, measured: every platform then answers "SKL GT2"): a mislabelled target
  // would be worse than none.
  if (t.caps.renderer.find(target.renderer_tag) == std::string::npos)
    throw EnvironmentError("the drm-shim impersonated " + t.caps.renderer + " instead of " + std::string(target.name) +
                           ": it did not read " + (target.env_key.empty() ? std::string("its model") : std::string(target.env_key)) +
                           " (the Intel shim does not under AddressSanitizer); run a build without sanitizers");
  t.mesa_version = mesaVersionOf(t.caps.version);
  if (!t.shim.mesa_version.empty() && t.shim.mesa_version != t.mesa_version)
    throw EnvironmentError("the drm-shim at " + t.shim.library + " was built from Mesa " + t.shim.mesa_version +
                           ", but the driver is Mesa " + t.mesa_version + "; rebuild it with scripts/drm-shim");
  t.pci_id = target.shim == "intel" ? shimPciId() : "";
  return t;
}

nlohmann::ordered_json targetInfoJson(const TargetContext& t) {
  const CompileTarget& target = *t.target;
  return {{"target", target.name},
          {"compile_only", true},
          {"api", target.api == CompileApi::gles ? "gles" : "gl"},
          {"backend", "egl"},
          {"gpu_vendor", target.vendor},
          {"driver", target.driver},
          {"generation", target.generation},
          {"vendor", t.caps.vendor},
          {"renderer", t.caps.renderer},
          {"pci_id", t.pci_id},
          {"chip", target.env_key.empty() ? std::string() : std::string(target.env_key) + "=" + std::string(target.env_value)},
          {"version", t.caps.version},
          {"glsl_version", t.caps.glsl_version},
          {"context_version", toString(t.caps.context_version)},
          {"tessellation_shaders", t.caps.tessellation_shaders},
          {"mesa_version", t.mesa_version},
          {"drm_shim", t.shim.library},
          {"timer_query", {{"trusted", false}, {"reason", "compile-only: the drm-shim's device executes nothing, so no frame is timed"}}},
          {"timing_source", "none"},
          {"limitations", nlohmann::ordered_json::array()},
          {"reason", "compile-only: the drm-shim's device executes nothing, so no frame is timed"}};
}

}  // namespace texbench
