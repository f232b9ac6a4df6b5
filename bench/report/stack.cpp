#include "report/stack.hpp"

namespace texbench {

std::string rendererShortName(std::string_view renderer) {
  std::size_t cut = renderer.size();
  for (std::string_view stop : {" (", "/"}) cut = std::min(cut, renderer.find(stop));
  std::string_view s = renderer.substr(0, cut);
  while (!s.empty() && s.back() == ' ') s.remove_suffix(1);
  return s.empty() ? std::string(renderer) : std::string(s);
}

std::string stackLabel(std::string_view renderer, std::string_view backend) {
  return rendererShortName(renderer) + " (" + std::string(backend) + ")";
}

std::string stackLabel(std::string_view renderer, std::string_view backend, GlApi api) {
  return stackLabel(renderer, std::string(backend) + (api == GlApi::gles ? ", gles" : ""));
}

nlohmann::ordered_json stackMeta(const ContextInfo& context, const GlCapabilities& caps) {
  StackRequest request{context.backend, context.device.index, context.driver, context.api, {}};
  if (context.backend == Backend::osmesa) request.device.reset();  // one device: no flag needed
  return {{"label", stackLabel(caps.renderer, backendName(context.backend), context.api)},
          {"backend", backendName(context.backend)},
          {"device_index", context.device.index},
          {"device", context.device.name},
          {"driver", context.driver ? std::string(driverName(*context.driver)) : std::string()},
          {"api", apiName(context.api)},
          {"renderer", caps.renderer},
          {"flags", stackFlags(request)}};
}

}  // namespace texbench
