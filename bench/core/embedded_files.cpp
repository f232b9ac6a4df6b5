#include "core/embedded_files.hpp"

#include <string>

#include "core/errors.hpp"

namespace texbench {

std::string_view embeddedShader(std::string_view path) {
  for (const EmbeddedFile& f : embeddedShaderFiles()) {
    if (f.path == path) return f.text;
  }
  throw UsageError("no shader 'shaders/" + std::string(path) + "' is built into texbench");
}

}  // namespace texbench
