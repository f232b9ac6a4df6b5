#include "render/patch_draws.hpp"

namespace texbench {

std::vector<IndexRange> joinPatchDraws(std::span<const long> vertices, std::size_t index_count,
                                       std::size_t patch_vertices, std::size_t probe_patches, long aim) {
  std::vector<IndexRange> out;
  long held = 0;  // vertices of the draw being grown
  std::size_t probe = 0;
  forEachPatchDraw(index_count, patch_vertices, probe_patches, [&](std::size_t first, std::size_t count) {
    const long v = probe < vertices.size() ? vertices[probe] : aim + 1;  // not counted: alone
    ++probe;
    if (!out.empty() && held + v <= aim) {
      out.back().count += count;
      held += v;
    } else {
      out.push_back({first, count});
      held = v;
    }
  });
  return out;
}

}  // namespace texbench
