#include "geometry/mesh.hpp"

#include <cmath>

namespace texbench {

Bounds bounds(const MeshData& mesh) {
  if (mesh.vertices.empty()) return {};
  Bounds b{mesh.vertices.front().position, mesh.vertices.front().position};
  for (const Vertex& v : mesh.vertices) {
    b.min = glm::min(b.min, v.position);
    b.max = glm::max(b.max, v.position);
  }
  return b;
}

float worldPerUv(const MeshData& mesh) {
  double world = 0, uv = 0;
  for (std::size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
    const Vertex& a = mesh.vertices[mesh.indices[t]];
    const Vertex& b = mesh.vertices[mesh.indices[t + 1]];
    const Vertex& c = mesh.vertices[mesh.indices[t + 2]];
    world += glm::length(glm::cross(b.position - a.position, c.position - a.position));
    const glm::vec2 e1 = b.uv - a.uv, e2 = c.uv - a.uv;
    uv += std::abs(e1.x * e2.y - e1.y * e2.x);
  }
  return uv > 0 ? static_cast<float>(std::sqrt(world / uv)) : 1.0f;
}

}  // namespace texbench
