#include <gtest/gtest.h>

#include <cmath>

#include "core/errors.hpp"
#include "geometry/shapes.hpp"
#include "geometry/tangents.hpp"

namespace texbench {
namespace {

constexpr Shape kAll[] = {Shape::plane, Shape::box, Shape::sphere, Shape::cylinder, Shape::torus};

// Where the surface's outward normal must point away from, for each shape.
glm::vec3 inside(Shape shape, const glm::vec3& p) {
  switch (shape) {
    case Shape::plane: return p - glm::vec3(0, 1, 0);
    case Shape::torus: {
      const glm::vec2 ring = glm::normalize(glm::vec2(p.x, p.z)) * 0.7f;
      return {ring.x, 0, ring.y};  // the tube's centre line
    }
    default: return {0, 0, 0};
  }
}

class ShapeTest : public ::testing::TestWithParam<Shape> {};

}  // namespace

TEST_P(ShapeTest, CountsMatchTheFormulaAtEveryTessellation) {
  const ShapeInfo& info = shapeInfo(GetParam());
  for (int n : {info.min_tess, 4, 5, 7, 8, 31, 64}) {
    if (n < info.min_tess) continue;
    const MeshData m = generateShape(GetParam(), n);
    const MeshCounts c = shapeCounts(GetParam(), n);
    EXPECT_EQ(m.vertices.size(), c.vertices) << info.name << " N=" << n;
    EXPECT_EQ(m.triangleCount(), c.triangles) << info.name << " N=" << n;
    for (std::uint32_t i : m.indices) ASSERT_LT(i, m.vertices.size());
  }
}

TEST_P(ShapeTest, KnownCountsAtN8) {
  const MeshCounts c = shapeCounts(GetParam(), 8);
  switch (GetParam()) {
    case Shape::plane: EXPECT_EQ(c.triangles, 128u); EXPECT_EQ(c.vertices, 81u); break;
    case Shape::box: EXPECT_EQ(c.triangles, 768u); EXPECT_EQ(c.vertices, 486u); break;
    case Shape::sphere: EXPECT_EQ(c.triangles, 48u); EXPECT_EQ(c.vertices, 45u); break;   // 8 x 4 bands, poles single
    case Shape::cylinder: EXPECT_EQ(c.triangles, 112u); EXPECT_EQ(c.vertices, 79u); break;  // side 64 + caps 2 x 24
    case Shape::torus: EXPECT_EQ(c.triangles, 64u); EXPECT_EQ(c.vertices, 45u); break;
  }
}

TEST_P(ShapeTest, NormalsAreUnitOutwardAndAgreeWithTheWinding) {
  const MeshData m = generateShape(GetParam(), 16);
  for (const Vertex& v : m.vertices) {
    EXPECT_NEAR(glm::length(v.normal), 1.0f, 1e-5f);
    EXPECT_GT(glm::dot(v.normal, v.position - inside(GetParam(), v.position)), 0.0f);
  }
  for (std::size_t t = 0; t < m.indices.size(); t += 3) {
    const Vertex& a = m.vertices[m.indices[t]];
    const Vertex& b = m.vertices[m.indices[t + 1]];
    const Vertex& c = m.vertices[m.indices[t + 2]];
    const glm::vec3 g = glm::cross(b.position - a.position, c.position - a.position);
    ASSERT_GT(glm::length(g), 0.0f) << "degenerate triangle " << t / 3;
    EXPECT_GT(glm::dot(g, a.normal + b.normal + c.normal), 0.0f) << "triangle " << t / 3 << " winds inward";
  }
}

TEST_P(ShapeTest, UvsCoverTheUnitSquare) {
  const MeshData m = generateShape(GetParam(), 16);
  glm::vec2 lo(1e9f), hi(-1e9f);
  for (const Vertex& v : m.vertices) {
    lo = glm::min(lo, v.uv);
    hi = glm::max(hi, v.uv);
  }
  EXPECT_NEAR(lo.x, 0.0f, 1e-6f);
  EXPECT_NEAR(lo.y, 0.0f, 1e-6f);
  EXPECT_NEAR(hi.x, 1.0f, 1e-6f);
  EXPECT_NEAR(hi.y, 1.0f, 1e-6f);
  const Bounds b = bounds(m);
  EXPECT_LE(glm::length(glm::max(glm::abs(b.min), glm::abs(b.max))), std::sqrt(3.0f) + 1e-5f);  // fits [-1, 1]^3
}

TEST_P(ShapeTest, AnalyticTangentsAreOrthonormalAndAgreeWithGeneratedOnes) {
  const MeshData analytic = generateShape(GetParam(), 32);
  MeshData generated = analytic;
  computeTangents(generated);
  // The sphere's grid keeps one pole vertex per column that no triangle uses; only vertices in
  // triangles have generated tangents.
  std::vector<bool> used(analytic.vertices.size(), false);
  for (std::uint32_t i : analytic.indices) used[i] = true;
  int disagreements = 0;
  for (std::size_t i = 0; i < analytic.vertices.size(); ++i) {
    if (!used[i]) continue;
    const Vertex& a = analytic.vertices[i];
    const Vertex& g = generated.vertices[i];
    const glm::vec3 ta(a.tangent), tg(g.tangent);
    EXPECT_NEAR(glm::length(ta), 1.0f, 1e-5f);
    EXPECT_NEAR(glm::dot(ta, a.normal), 0.0f, 1e-5f) << "vertex " << i;
    EXPECT_NEAR(glm::dot(tg, g.normal), 0.0f, 1e-5f) << "vertex " << i;
    EXPECT_EQ(a.tangent.w, 1.0f);
    // dP/du over the neighbouring triangles approximates the analytic derivative to O(h).
    if (glm::dot(ta, tg) < 0.99f || g.tangent.w != a.tangent.w) ++disagreements;
  }
  EXPECT_EQ(disagreements, 0);
}

INSTANTIATE_TEST_SUITE_P(Shapes, ShapeTest, ::testing::ValuesIn(kAll),
                         [](const auto& info) { return std::string(shapeInfo(info.param).name); });

TEST(Shapes, TessellationOutsideTheRangeNamesIt) {
  try {
    generateShape(Shape::sphere, 2);
    FAIL();
  } catch (const UsageError& e) {
    EXPECT_NE(std::string(e.what()).find("outside sphere's range 3..16384"), std::string::npos) << e.what();
  }
  EXPECT_THROW(generateShape(Shape::plane, 0), UsageError);
  EXPECT_THROW(generateShape(Shape::plane, -5), UsageError);
  EXPECT_THROW(generateShape(Shape::box, 8193), UsageError);
}

TEST(Shapes, OversizedRequestIsRefusedWithItsSizeBeforeAllocating) {
  // 16385^2 vertices of 48 bytes and 2 * 16384^2 triangles: 18 GiB. Refused at once, not after
  // trying to allocate it.
  try {
    generateShape(Shape::plane, 16384);
    FAIL();
  } catch (const UsageError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("needs 18.0 GiB"), std::string::npos) << what;
    EXPECT_NE(what.find("1.00 GiB limit"), std::string::npos) << what;
    EXPECT_NE(what.find("268468225 vertices"), std::string::npos) << what;
  }
  EXPECT_THROW(generateShape(Shape::plane, 8, MemoryBudget{1000}), UsageError);
  EXPECT_NO_THROW(generateShape(Shape::plane, 8, MemoryBudget{shapeCounts(Shape::plane, 8).bytes()}));
}

}  // namespace texbench
