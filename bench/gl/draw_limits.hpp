#pragma once
// What a driver's draw can take: Mesa's draw module, where llvmpipe runs the vertex and
// tessellation stages, numbers the vertices a segment of a draw (1023 indices, 341 triangle
// patches) tessellates into in 16 bits: past 65,536 they wrap onto earlier ones and the surface
// tears (the plane at tess 16, 512 patches, level 32, 817 vertices a patch: 80 patches a draw,
// 65,360 vertices, render right; 81, 66,177 vertices, tear; one draw of all 512 tore to 17.8 dB
// against the geometry's 42 dB and took 5.5 s a frame). Pure: render/patch_draws.hpp splits the
// draws by these figures, gl/capabilities.cpp says them.
#include <cstddef>
#include <string_view>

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

}  // namespace texbench
