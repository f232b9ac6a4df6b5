#pragma once
// A mesh's patches drawn a few at a time where the driver cannot take all their tessellated
// vertices in one draw. Mesa's draw module, where llvmpipe runs the vertex and tessellation
// stages, numbers the vertices a segment of a draw (1023 indices, 341 triangle patches)
// tessellates into in 16 bits: past 65,536 they wrap onto earlier ones and the surface tears
// (the plane at tess 16, 512 patches, level 32, 817 vertices a patch: 80 patches a draw, 65,360
// vertices, render right; 81, 66,177 vertices, tear; one draw of all 512 tore to 17.8 dB
// against the geometry's 42 dB and took 5.5 s a frame). Pure: no GL (technique_program.cpp
// counts the vertices and draws).
#include <algorithm>
#include <cstddef>
#include <span>
#include <string_view>
#include <vector>

namespace texbench {

// The vertices one draw may tessellate into on this renderer (GL_RENDERER), 0 where no limit
// is known: Mesa's software rasterisers, which share the draw module, have one.
long tessVerticesPerDraw(std::string_view renderer);

// The most vertices one patch can tessellate into at `max_level` (GL_MAX_TESS_GEN_LEVEL): a quad
// patch with every level at the most, (L + 1)^2, more than a triangle's or isolines' at L.
long maxVerticesPerPatch(int max_level);

// Patches a draw may hold so that none passes `vertex_limit` whatever levels a technique's
// control stage sets (at least one); 0, one draw for the whole mesh, where there is no limit.
std::size_t patchesPerDraw(long vertex_limit, int max_level);

// Vertices a draw aims at on a limited driver. llvmpipe's time for a tessellated draw grows
// faster than its vertices (plane tess 16, level 32, 512x512: 101 ms a frame at 6,536 vertices a
// draw, 202 at 24,510, 435 at 65,360), while each draw costs about 0.06 ms of its own (8192
// level-4 patches in draws of 15: 73 ms against 41 in one): probes are joined up to this many.
// Aims of 1024 to 8192 measured alike (level 16 on the tess-64 plane: 376 to 389 ms; 16384: 466;
// 65536: 1273), and level 4 on the tess-64 plane as fast as in one draw (43 to 50 ms, both).
inline constexpr long kTessVerticesPerDrawAim = 4096;

// One draw: a range of the mesh's indices.
struct IndexRange {
  std::size_t first = 0, count = 0;
  bool operator==(const IndexRange&) const = default;
};

// The draws of a mesh whose patches were drawn as probes (forEachPatchDraw with
// `probe_patches`) that tessellated into `vertices[i]` vertices each: consecutive probes joined
// while their vertices stay within `aim`; a probe over it, or one not counted (past the end of
// `vertices`), stays a draw of its own. Covers [0, index_count) in order.
std::vector<IndexRange> joinPatchDraws(std::span<const long> vertices, std::size_t index_count,
                                       std::size_t patch_vertices, std::size_t probe_patches, long aim);

// Calls draw(first_index, index_count) for each draw of `index_count` indices of patches of
// `patch_vertices` control points, `patches_per_draw` patches each (0: one draw). No allocation:
// it runs inside every timed frame.
template <typename Draw>
void forEachPatchDraw(std::size_t index_count, std::size_t patch_vertices, std::size_t patches_per_draw, Draw&& draw) {
  const std::size_t step = patches_per_draw == 0 ? index_count : patches_per_draw * patch_vertices;
  if (step == 0) return;
  for (std::size_t first = 0; first < index_count; first += step) draw(first, std::min(step, index_count - first));
}

}  // namespace texbench
