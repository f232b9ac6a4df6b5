#pragma once
// Relaxed cone maps for relaxed cone stepping (Policarpo and Oliveira, GPU Gems 3 ch. 18).
//
// Depth d = 1 - h, 0 at the top. The relaxed cone at a texel p is the widest upward cone with
// its apex at (p, d_p) that contains no point where a view ray from the top (depth 0 above p)
// leaves the height field after entering it. The book finds those points by marching, per
// texel, a ray towards every other texel; that is O(n^4 * steps). Here they are found by
// their defining property instead: a surface point q (depth d_q < d_p, distance t from p in
// UV units) is such an exit exactly when the depth rises faster along the ray than the ray
// descends, grad d(q) . dir(p -> q) > d_q / t. The cone ratio is then
//   min over exits q of  t / (d_p - d_q),  capped at 1,
// searched through a quadtree of depth minima and gradient maxima with branch and bound: a
// block is skipped when even its nearest texel at its least depth could not lower the ratio, or
// when no texel in it is steep enough to be an exit. Textures tile, so distances wrap.
#include <cstdint>

#include "textures/float_image.hpp"

namespace texbench {

struct ConeMapStats {
  std::uint64_t texels_tested = 0;  // leaf candidates examined, for the performance note
};

// Two channels: depth (1 - h) and the relaxed cone ratio in [0, 1]. `threads` 0 = all cores.
FloatImage relaxedConeMap(const FloatImage& height, int threads = 0, ConeMapStats* stats = nullptr);

// The same map by testing every texel against every other: O(n^4), for tests on small maps.
FloatImage relaxedConeMapBruteForce(const FloatImage& height);

}  // namespace texbench
