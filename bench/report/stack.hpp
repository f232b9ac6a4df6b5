#pragma once
// A stack is what made the frames: backend, device, Gallium driver, renderer. Runs name it in
// meta.json, `info --all` lists one entry per stack, and `matrix` labels its columns by it.
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

#include "gl/capabilities.hpp"
#include "gl/context.hpp"

namespace texbench {

// The renderer string without its detail: "llvmpipe (LLVM 15.0.6, 256 bits)" -> "llvmpipe",
// "NVIDIA H100 PCIe/PCIe/SSE2" -> "NVIDIA H100 PCIe"; the whole string if nothing is cut.
std::string rendererShortName(std::string_view renderer);

// "llvmpipe (egl)", "softpipe (osmesa)": short enough for a column header, and different for
// the same driver reached through two backends (their threads and buffers differ).
std::string stackLabel(std::string_view renderer, std::string_view backend);
// The same with the API: a GL ES stack is another stack (its programs are GLSL ES), labelled
// "llvmpipe (egl, gles)"; desktop GL's label is the one above.
std::string stackLabel(std::string_view renderer, std::string_view backend, GlApi api);

// meta.json's "stack": {label, backend, device_index, device, driver, renderer, flags}; driver is
// the Gallium driver asked for, or "" when Mesa chose.
nlohmann::ordered_json stackMeta(const ContextInfo& context, const GlCapabilities& caps);

}  // namespace texbench
