#include <gtest/gtest.h>

#include "geometry/tangents.hpp"

namespace texbench {
namespace {

// A unit quad in the XY plane facing +Z, UVs along X and Y (or mirrored in u).
MeshData quad(bool mirror_u) {
  MeshData m;
  const float u0 = mirror_u ? 1.0f : 0.0f, u1 = mirror_u ? 0.0f : 1.0f;
  m.vertices = {{{0, 0, 0}, {0, 0, 1}, {}, {u0, 0}},
                {{1, 0, 0}, {0, 0, 1}, {}, {u1, 0}},
                {{1, 1, 0}, {0, 0, 1}, {}, {u1, 1}},
                {{0, 1, 0}, {0, 0, 1}, {}, {u0, 1}}};
  m.indices = {0, 1, 2, 0, 2, 3};
  m.has_uvs = true;
  return m;
}

}  // namespace

TEST(Tangents, FollowDpDuWithRightHandedness) {
  MeshData m = quad(false);
  computeTangents(m);
  for (const Vertex& v : m.vertices) {
    EXPECT_NEAR(v.tangent.x, 1.0f, 1e-6f);
    EXPECT_NEAR(v.tangent.y, 0.0f, 1e-6f);
    EXPECT_EQ(v.tangent.w, 1.0f);
    // B = cross(N, T) * w must be dP/dv = +Y.
    const glm::vec3 b = glm::cross(v.normal, glm::vec3(v.tangent)) * v.tangent.w;
    EXPECT_NEAR(b.y, 1.0f, 1e-6f);
  }
}

TEST(Tangents, MirroredUvsFlipTheHandedness) {
  MeshData m = quad(true);
  computeTangents(m);
  for (const Vertex& v : m.vertices) {
    EXPECT_NEAR(v.tangent.x, -1.0f, 1e-6f);  // u grows towards -X
    EXPECT_EQ(v.tangent.w, -1.0f);
    const glm::vec3 b = glm::cross(v.normal, glm::vec3(v.tangent)) * v.tangent.w;
    EXPECT_NEAR(b.y, 1.0f, 1e-6f);  // v still grows along +Y
  }
}

TEST(Tangents, AreOrthogonalisedAgainstATiltedNormal) {
  MeshData m = quad(false);
  for (Vertex& v : m.vertices) v.normal = glm::normalize(glm::vec3(0.3f, 0, 1));
  computeTangents(m);
  for (const Vertex& v : m.vertices) {
    EXPECT_NEAR(glm::dot(glm::vec3(v.tangent), v.normal), 0.0f, 1e-6f);
    EXPECT_NEAR(glm::length(glm::vec3(v.tangent)), 1.0f, 1e-6f);
  }
}

TEST(Tangents, DegenerateUvsStillGiveAUnitPerpendicular) {
  MeshData m = quad(false);
  for (Vertex& v : m.vertices) v.uv = {0.5f, 0.5f};
  computeTangents(m);
  for (const Vertex& v : m.vertices) {
    EXPECT_NEAR(glm::length(glm::vec3(v.tangent)), 1.0f, 1e-6f);
    EXPECT_NEAR(glm::dot(glm::vec3(v.tangent), v.normal), 0.0f, 1e-6f);
  }
}

TEST(Normals, SmoothNormalsAreUnitAndAreaWeighted) {
  MeshData m = quad(false);
  for (Vertex& v : m.vertices) v.normal = {0, 0, 0};
  computeNormals(m);
  for (const Vertex& v : m.vertices) EXPECT_NEAR(v.normal.z, 1.0f, 1e-6f);
  // Fold the quad along its diagonal: the shared corners average both faces.
  m.vertices[3].position.z = 1;
  computeNormals(m);
  EXPECT_NEAR(glm::length(m.vertices[0].normal), 1.0f, 1e-6f);
  EXPECT_GT(m.vertices[0].normal.z, 0.0f);
  EXPECT_LT(m.vertices[0].normal.y, 0.0f);  // the raised triangle tilts it towards -Y
  EXPECT_NEAR(m.vertices[1].normal.z, 1.0f, 1e-6f);  // only in the flat triangle
}

}  // namespace texbench
