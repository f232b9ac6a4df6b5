#include "geometry/mesh.hpp"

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

}  // namespace texbench
