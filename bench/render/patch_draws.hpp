#pragma once
// A mesh's patches drawn a few at a time where the driver cannot take all their tessellated
// vertices in one draw (gl/draw_limits.hpp says why and how many). Pure: no GL
// (technique_program.cpp counts the vertices and draws).
#include <algorithm>
#include <cstddef>
#include <span>
#include <vector>

#include "gl/draw_limits.hpp"

namespace texbench {

// One draw: a range of the mesh's indices.
struct IndexRange {
  std::size_t first = 0, count = 0;
  bool operator==(const IndexRange&) const = default;
};

// Calls draw(first_index, index_count) for each draw of `index_count` indices of patches of
// `patch_vertices` control points, `patches_per_draw` patches each (0: one draw).
template <typename Draw>
void forEachPatchDraw(std::size_t index_count, std::size_t patch_vertices, std::size_t patches_per_draw, Draw&& draw) {
  const std::size_t step = patches_per_draw == 0 ? index_count : patches_per_draw * patch_vertices;
  if (step == 0) return;
  for (std::size_t first = 0; first < index_count; first += step) draw(first, std::min(step, index_count - first));
}

// The draws of a mesh whose patches were drawn as probes (forEachPatchDraw with
// `probe_patches`) that tessellated into `vertices[i]` vertices each: consecutive probes joined
// while their vertices stay within `aim`; a probe over it, or one not counted (past the end of
// `vertices`), stays a draw of its own. Covers [0, index_count) in order.
std::vector<IndexRange> joinPatchDraws(std::span<const long> vertices, std::size_t index_count,
                                       std::size_t patch_vertices, std::size_t probe_patches, long aim);

}  // namespace texbench
