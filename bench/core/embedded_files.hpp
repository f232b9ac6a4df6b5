#pragma once
// The shaders/ tree (and the history page's script) compiled into the binary (see cmake/EmbedFiles.cmake), so texbench runs the
// same GLSL wherever it is started from.
#include <span>
#include <string_view>

namespace texbench {

struct EmbeddedFile {
  std::string_view path;  // relative to its folder (shaders/, history/page/), forward slashes
  std::string_view text;
};

// Defined in the generated embedded_texbench_shaders.cpp.
std::span<const EmbeddedFile> embeddedShaderFiles();
// bench/history/page/ (history.css, history.js), in embedded_texbench_history_page.cpp.
std::span<const EmbeddedFile> embeddedHistoryPageFiles();

// The text of shaders/<path>; throws UsageError naming the path when there is no such file.
std::string_view embeddedShader(std::string_view path);

}  // namespace texbench
