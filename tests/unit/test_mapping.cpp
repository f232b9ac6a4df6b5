#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "core/errors.hpp"
#include "geometry/mapping.hpp"
#include "geometry/shapes.hpp"

namespace texbench {
namespace {

float uRange(const MeshData& m, std::size_t t) {
  const float a = m.vertices[m.indices[t]].uv.x, b = m.vertices[m.indices[t + 1]].uv.x,
              c = m.vertices[m.indices[t + 2]].uv.x;
  return std::max({a, b, c}) - std::min({a, b, c});
}

// Two triangles sharing the corner (1, 1, 1): one facing +X, one facing +Y.
MeshData corner() {
  MeshData m;
  const auto v = [](float x, float y, float z) { return Vertex{{x, y, z}, {0, 0, 1}, {1, 0, 0, 1}, {0, 0}}; };
  m.vertices = {v(1, 1, 1), v(1, -1, 1), v(1, 1, -1), v(-1, 1, 1)};
  m.indices = {0, 1, 2, 0, 2, 3};  // +X face (normal (1,0,0)), +Y face (normal (0,1,0))
  return m;
}

}  // namespace

TEST(Mapping, ParsesEveryNameAndRejectsOthers) {
  for (const MappingInfo& m : mappings()) EXPECT_EQ(parseMapping(m.name), m.mapping);
  try {
    parseMapping("cubic");
    FAIL();
  } catch (const UsageError& e) {
    EXPECT_NE(std::string(e.what()).find("unknown mapping 'cubic'"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("spherical"), std::string::npos);
  }
}

TEST(Mapping, PlanarYOnThePlaneIsItsOwnParametrisation) {
  const MeshData plane = generateShape(Shape::plane, 8);
  MeshData mapped = plane;
  applyMapping(mapped, Mapping::planar_y);
  ASSERT_EQ(mapped.indices.size(), plane.indices.size());
  for (std::size_t i = 0; i < plane.indices.size(); ++i) {
    const glm::vec2 a = plane.vertices[plane.indices[i]].uv, b = mapped.vertices[mapped.indices[i]].uv;
    EXPECT_NEAR(a.x, b.x, 1e-6f);
    EXPECT_NEAR(a.y, b.y, 1e-6f);
  }
  EXPECT_EQ(mapped.vertices.size(), plane.vertices.size());  // no seams: nothing split
}

TEST(Mapping, SphericalOnTheSphereMatchesItsUvsAwayFromThePoles) {
  const MeshData sphere = generateShape(Shape::sphere, 16);
  MeshData mapped = sphere;
  applyMapping(mapped, Mapping::spherical);
  for (std::size_t i = 0; i < sphere.indices.size(); ++i) {
    const Vertex& a = sphere.vertices[sphere.indices[i]];
    const Vertex& b = mapped.vertices[mapped.indices[i]];
    EXPECT_NEAR(a.uv.y, b.uv.y, 1e-5f);
    if (std::abs(a.position.y) > 0.999f) continue;  // a pole's u is its triangle's choice
    const float du = std::abs(a.uv.x - b.uv.x);
    EXPECT_TRUE(du < 1e-5f || std::abs(du - 1.0f) < 1e-5f) << a.uv.x << " vs " << b.uv.x;
  }
}

TEST(Mapping, WrapSeamsAreSplitSoNoTriangleSpansThem) {
  for (const Shape shape : {Shape::sphere, Shape::cylinder, Shape::torus, Shape::box}) {
    for (const Mapping mapping : {Mapping::cylindrical, Mapping::spherical}) {
      MeshData m = generateShape(shape, 24);
      applyMapping(m, mapping);
      for (std::size_t t = 0; t < m.indices.size(); t += 3) {
        ASSERT_LE(uRange(m, t), 0.5f) << shapeInfo(shape).name << " " << mappingName(mapping) << " triangle " << t / 3;
      }
      for (const Vertex& v : m.vertices) {
        EXPECT_GE(v.uv.x, 0.0f);
        EXPECT_LE(v.uv.x, 1.5f);  // past 1 only on the seam's far side, where the texture repeats
        EXPECT_GE(v.uv.y, 0.0f);
        EXPECT_LE(v.uv.y, 1.0f);
      }
    }
  }
}

TEST(Mapping, CylindricalUIsTheAngleAndVTheHeight) {
  MeshData m = corner();
  applyMapping(m, Mapping::cylindrical);
  // Bounding box centre (0, 0, 0), y from -1 to 1. Corner (1, 1, -1): angle atan2(1, -1) = 3pi/4.
  const Vertex& v = m.vertices[m.indices[2]];
  EXPECT_NEAR(v.uv.x, 0.375f, 1e-6f);
  EXPECT_NEAR(v.uv.y, 1.0f, 1e-6f);
}

TEST(Mapping, BoxPicksTheFaceEachTriangleFacesAndSplitsSharedCorners) {
  MeshData m = corner();
  applyMapping(m, Mapping::box);
  // The shared corner (1, 1, 1) gets one vertex per face: +X frame (t = -Z, b = +Y) gives
  // u = 0.5 + (-1)/2 = 0, v = 0.5 + 1/2 = 1; +Y frame (t = +X, b = -Z) gives u = 1, v = 0.
  ASSERT_EQ(m.vertices.size(), 5u);
  const glm::vec2 on_x = m.vertices[m.indices[0]].uv, on_y = m.vertices[m.indices[3]].uv;
  EXPECT_NEAR(on_x.x, 0.0f, 1e-6f);
  EXPECT_NEAR(on_x.y, 1.0f, 1e-6f);
  EXPECT_NEAR(on_y.x, 1.0f, 1e-6f);
  EXPECT_NEAR(on_y.y, 0.0f, 1e-6f);
  EXPECT_NE(m.indices[0], m.indices[3]);
  // (1, -1, 1) on the +X face: u = 0.5 - 1/2 = 0, v = 0.5 - 1/2 = 0.
  EXPECT_NEAR(m.vertices[m.indices[1]].uv.x, 0.0f, 1e-6f);
  EXPECT_NEAR(m.vertices[m.indices[1]].uv.y, 0.0f, 1e-6f);
}

TEST(Mapping, BoxOnTheBoxReproducesItsFaces) {
  const MeshData box = generateShape(Shape::box, 4);
  MeshData mapped = box;
  applyMapping(mapped, Mapping::box);
  for (std::size_t i = 0; i < box.indices.size(); ++i) {
    EXPECT_NEAR(box.vertices[box.indices[i]].uv.x, mapped.vertices[mapped.indices[i]].uv.x, 1e-6f);
    EXPECT_NEAR(box.vertices[box.indices[i]].uv.y, mapped.vertices[mapped.indices[i]].uv.y, 1e-6f);
  }
}

TEST(Mapping, ParamNeedsUvsOfTheMeshsOwn) {
  MeshData m = corner();
  m.has_uvs = false;
  EXPECT_THROW(applyMapping(m, Mapping::param), UsageError);
  m.has_uvs = true;
  EXPECT_NO_THROW(applyMapping(m, Mapping::param));
}

}  // namespace texbench
