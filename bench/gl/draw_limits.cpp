#include "gl/draw_limits.hpp"

#include <algorithm>

namespace texbench {

long tessVerticesPerDraw(std::string_view renderer) {
  // "llvmpipe (LLVM 15.0.6, 256 bits)", "softpipe": both run tessellation in the draw module
  // (softpipe in Mesa 22.3 has no tessellation, so no technique meets the limit there).
  const bool draw_module = renderer.substr(0, 8) == "llvmpipe" || renderer.substr(0, 8) == "softpipe";
  return draw_module ? 65536 : 0;
}

long maxVerticesPerPatch(int max_level) {
  const long side = static_cast<long>(std::max(max_level, 1)) + 1;
  return side * side;
}

std::size_t patchesPerDraw(long vertex_limit, int max_level) {
  if (vertex_limit <= 0) return 0;
  return static_cast<std::size_t>(std::max(1L, vertex_limit / maxVerticesPerPatch(max_level)));
}

}  // namespace texbench
