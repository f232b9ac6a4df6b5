#pragma once
// The grid every parametric generator is made of: (nu+1) x (nv+1) vertices from a point
// function, two triangles per cell, counter-clockwise in (u, v) so that outward means
// dP/du x dP/dv. Rows where the surface collapses to a point (sphere poles) drop the triangle
// that would have zero area.
#include <cstdint>

#include "geometry/mesh.hpp"

namespace texbench {

struct GridCollapse {
  bool first_row = false;  // row v = 0 is one point
  bool last_row = false;   // row v = 1 is one point
};

template <typename PointFn>
void appendGrid(MeshData& mesh, int nu, int nv, PointFn&& point, GridCollapse collapse = {}) {
  const auto base = static_cast<std::uint32_t>(mesh.vertices.size());
  const auto stride = static_cast<std::uint32_t>(nu + 1);
  mesh.vertices.resize(base + static_cast<std::size_t>(stride) * static_cast<std::size_t>(nv + 1));
  Vertex* out = mesh.vertices.data() + base;
  for (int j = 0; j <= nv; ++j)
    for (int i = 0; i <= nu; ++i) *out++ = point(i, j);

  const std::size_t first_index = mesh.indices.size();
  const std::size_t cells = static_cast<std::size_t>(nu) * static_cast<std::size_t>(nv);
  mesh.indices.resize(first_index + cells * 6);
  std::uint32_t* idx = mesh.indices.data() + first_index;
  for (int j = 0; j < nv; ++j) {
    const bool skip_lower = collapse.first_row && j == 0;
    const bool skip_upper = collapse.last_row && j == nv - 1;
    for (int i = 0; i < nu; ++i) {
      const std::uint32_t a = base + static_cast<std::uint32_t>(j) * stride + static_cast<std::uint32_t>(i);
      const std::uint32_t b = a + 1, c = a + stride + 1, d = a + stride;
      if (!skip_lower) *idx++ = a, *idx++ = b, *idx++ = c;
      if (!skip_upper) *idx++ = a, *idx++ = c, *idx++ = d;
    }
  }
  mesh.indices.resize(static_cast<std::size_t>(idx - mesh.indices.data()));
}

}  // namespace texbench
