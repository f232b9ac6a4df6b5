#include "geometry/tangents.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace texbench {
namespace {

float cornerAngle(const glm::vec3& a, const glm::vec3& b, const glm::vec3& c) {
  const glm::vec3 e1 = b - a;
  const glm::vec3 e2 = c - a;
  const float l = std::sqrt(glm::dot(e1, e1) * glm::dot(e2, e2));
  if (l <= 0) return 0;
  return std::acos(std::clamp(glm::dot(e1, e2) / l, -1.0f, 1.0f));
}

}  // namespace

glm::vec3 anyPerpendicular(const glm::vec3& n) {
  const glm::vec3 axis = std::abs(n.x) < 0.9f ? glm::vec3(1, 0, 0) : glm::vec3(0, 1, 0);
  return glm::normalize(glm::cross(axis, n));
}

void computeNormals(MeshData& mesh) {
  std::vector<glm::vec3> sum(mesh.vertices.size(), glm::vec3(0));
  for (std::size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
    const std::uint32_t i0 = mesh.indices[t], i1 = mesh.indices[t + 1], i2 = mesh.indices[t + 2];
    // The cross product's length is twice the area: the weighting comes for free.
    const glm::vec3 n = glm::cross(mesh.vertices[i1].position - mesh.vertices[i0].position,
                                   mesh.vertices[i2].position - mesh.vertices[i0].position);
    sum[i0] += n;
    sum[i1] += n;
    sum[i2] += n;
  }
  for (std::size_t i = 0; i < sum.size(); ++i) {
    const float l = glm::length(sum[i]);
    mesh.vertices[i].normal = l > 0 ? sum[i] / l : glm::vec3(0, 1, 0);
  }
}

void computeTangents(MeshData& mesh) {
  std::vector<glm::vec3> tan(mesh.vertices.size(), glm::vec3(0));
  std::vector<glm::vec3> bit(mesh.vertices.size(), glm::vec3(0));
  for (std::size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
    const std::array<std::uint32_t, 3> idx{mesh.indices[t], mesh.indices[t + 1], mesh.indices[t + 2]};
    const Vertex& a = mesh.vertices[idx[0]];
    const Vertex& b = mesh.vertices[idx[1]];
    const Vertex& c = mesh.vertices[idx[2]];
    const glm::vec3 e1 = b.position - a.position;
    const glm::vec3 e2 = c.position - a.position;
    const glm::vec2 d1 = b.uv - a.uv;
    const glm::vec2 d2 = c.uv - a.uv;
    const float det = d1.x * d2.y - d2.x * d1.y;
    if (std::abs(det) < 1e-20f) continue;  // no UV area: the triangle says nothing about direction
    // Solve [e1 e2] = [T B] [d1 d2]: T = dP/du, B = dP/dv over this triangle. Normalised, so a
    // large triangle does not outvote small ones; the corner angle does the weighting.
    const glm::vec3 tu = (e1 * d2.y - e2 * d1.y) / det;
    const glm::vec3 tv = (e2 * d1.x - e1 * d2.x) / det;
    const float lu = glm::length(tu);
    const float lv = glm::length(tv);
    if (lu <= 0 || lv <= 0) continue;
    const std::array<float, 3> w{cornerAngle(a.position, b.position, c.position),
                                 cornerAngle(b.position, c.position, a.position),
                                 cornerAngle(c.position, a.position, b.position)};
    for (int i = 0; i < 3; ++i) {
      tan[idx[i]] += tu / lu * w[i];
      bit[idx[i]] += tv / lv * w[i];
    }
  }
  for (std::size_t i = 0; i < mesh.vertices.size(); ++i) {
    Vertex& v = mesh.vertices[i];
    glm::vec3 t = tan[i] - v.normal * glm::dot(v.normal, tan[i]);
    const float l = glm::length(t);
    t = l > 1e-12f ? t / l : anyPerpendicular(v.normal);
    const float w = glm::dot(glm::cross(v.normal, t), bit[i]) < 0.0f ? -1.0f : 1.0f;
    v.tangent = glm::vec4(t, w);
  }
}

}  // namespace texbench
