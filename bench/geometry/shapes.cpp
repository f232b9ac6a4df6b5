#include "geometry/shapes.hpp"

#include <cmath>
#include <string>
#include <vector>

#include "core/errors.hpp"
#include "geometry/grid.hpp"

namespace texbench {
namespace {

constexpr double kTwoPi = 6.28318530717958647692;
constexpr double kPi = 3.14159265358979323846;
constexpr float kTorusMajor = 0.7f;  // ring radius + tube radius = 1: the torus fits the cube
constexpr float kTorusMinor = 0.3f;

constexpr ShapeInfo kShapes[] = {
    {Shape::plane, "plane", "N x N quads on the XZ plane, normal +Y", 1, 16384, 64, Mapping::planar_y},
    {Shape::box, "box", "N x N quads on each of 6 faces", 1, 8192, 16, Mapping::box},
    {Shape::sphere, "sphere", "UV sphere: N segments around Y, max(2, N/2) rings", 3, 16384, 64,
     Mapping::spherical},
    {Shape::cylinder, "cylinder", "N segments, max(1, N/2) bands, caps of max(1, N/4) rings", 3, 16384, 64,
     Mapping::cylindrical},
    {Shape::torus, "torus", "N segments around Y, max(3, N/2) around the tube; radii 0.7 and 0.3", 3, 16384,
     64, Mapping::param},
};

int sphereRings(int n) {
  return std::max(2, n / 2);
}
int cylinderBands(int n) {
  return std::max(1, n / 2);
}
int capRings(int n) {
  return std::max(1, n / 4);
}
int torusSides(int n) {
  return std::max(3, n / 2);
}

// sin and cos of 2*pi*i/n for i = 0..n, exact at the quarter turns (so seams and poles meet).
struct Circle {
  std::vector<float> s, c;
  explicit Circle(int n, double turn = kTwoPi) : s(static_cast<std::size_t>(n) + 1), c(s.size()) {
    for (int i = 0; i <= n; ++i) {
      const double a = turn * i / n;
      s[static_cast<std::size_t>(i)] = static_cast<float>(std::sin(a));
      c[static_cast<std::size_t>(i)] = static_cast<float>(std::cos(a));
    }
    if (turn == kTwoPi) s[static_cast<std::size_t>(n)] = s[0], c[static_cast<std::size_t>(n)] = c[0];
  }
};

void plane(MeshData& m, int n) {
  const float inv = 1.0f / static_cast<float>(n);
  appendGrid(m, n, n, [inv](int i, int j) {
    const float u = static_cast<float>(i) * inv, v = static_cast<float>(j) * inv;
    return Vertex{{2 * u - 1, 0, 1 - 2 * v}, {0, 1, 0}, {1, 0, 0, 1}, {u, v}};
  });
}

void box(MeshData& m, int n) {
  // (t, b) per face with t x b = the outward normal; the same frames as box mapping.
  const glm::vec3 frames[6][2] = {{{0, 0, -1}, {0, 1, 0}}, {{0, 0, 1}, {0, 1, 0}}, {{1, 0, 0}, {0, 0, -1}},
                                  {{1, 0, 0}, {0, 0, 1}},  {{1, 0, 0}, {0, 1, 0}}, {{-1, 0, 0}, {0, 1, 0}}};
  const float inv = 1.0f / static_cast<float>(n);
  for (const auto& f : frames) {
    const glm::vec3 t = f[0], b = f[1], nrm = glm::cross(t, b);
    appendGrid(m, n, n, [&, inv](int i, int j) {
      const float u = static_cast<float>(i) * inv, v = static_cast<float>(j) * inv;
      return Vertex{nrm + (2 * u - 1) * t + (2 * v - 1) * b, nrm, glm::vec4(t, 1), {u, v}};
    });
  }
}

void sphere(MeshData& m, int n) {
  const int rings = sphereRings(n);
  const Circle around(n);
  const Circle polar(rings, kPi);  // theta = pi * j / rings from the north pole
  const float du = 1.0f / static_cast<float>(n), dv = 1.0f / static_cast<float>(rings);
  appendGrid(
      m, n, rings,
      [&](int i, int j) {
        // Row j runs from the south pole (v = 0) to the north (v = 1).
        const auto k = static_cast<std::size_t>(rings - j);
        const float st = (j == 0 || j == rings) ? 0.0f : polar.s[k], ct = polar.c[k];
        const float sp = around.s[static_cast<std::size_t>(i)], cp = around.c[static_cast<std::size_t>(i)];
        const glm::vec3 p{st * sp, ct, st * cp};
        return Vertex{p, p, {cp, 0, -sp, 1}, {static_cast<float>(i) * du, static_cast<float>(j) * dv}};
      },
      GridCollapse{true, true});
}

void cap(MeshData& m, int n, bool top) {
  const int rings = capRings(n);
  const Circle around(n);
  const float y = top ? 1.0f : -1.0f;
  const auto centre = static_cast<std::uint32_t>(m.vertices.size());
  // UVs: planar, u along +X; v along -Z on the top and +Z on the bottom, so t x b is outward.
  const auto vertex = [&](float x, float z) {
    return Vertex{{x, y, z}, {0, y, 0}, {1, 0, 0, 1}, {0.5f + x / 2, top ? 0.5f - z / 2 : 0.5f + z / 2}};
  };
  m.vertices.push_back(vertex(0, 0));
  for (int k = 1; k <= rings; ++k) {
    const float r = static_cast<float>(k) / static_cast<float>(rings);
    for (int i = 0; i < n; ++i)
      m.vertices.push_back(
          vertex(r * around.s[static_cast<std::size_t>(i)], r * around.c[static_cast<std::size_t>(i)]));
  }
  const auto un = static_cast<std::uint32_t>(n);
  const auto ring = [&](int k, int i) {
    return centre + 1 + static_cast<std::uint32_t>(k - 1) * un + static_cast<std::uint32_t>(i) % un;
  };
  // Counter-clockwise seen from +Y is increasing angle; the bottom cap reverses each triangle.
  const auto tri = [&](std::uint32_t a, std::uint32_t b, std::uint32_t c) {
    m.indices.insert(m.indices.end(), {a, top ? b : c, top ? c : b});
  };
  for (int i = 0; i < n; ++i) tri(centre, ring(1, i), ring(1, i + 1));
  for (int k = 1; k < rings; ++k) {
    for (int i = 0; i < n; ++i) {
      tri(ring(k, i), ring(k + 1, i), ring(k + 1, i + 1));
      tri(ring(k, i), ring(k + 1, i + 1), ring(k, i + 1));
    }
  }
}

void cylinder(MeshData& m, int n) {
  const int bands = cylinderBands(n);
  const Circle around(n);
  const float du = 1.0f / static_cast<float>(n), dv = 1.0f / static_cast<float>(bands);
  appendGrid(m, n, bands, [&](int i, int j) {
    const float sp = around.s[static_cast<std::size_t>(i)], cp = around.c[static_cast<std::size_t>(i)];
    const float v = static_cast<float>(j) * dv;
    return Vertex{{sp, 2 * v - 1, cp}, {sp, 0, cp}, {cp, 0, -sp, 1}, {static_cast<float>(i) * du, v}};
  });
  cap(m, n, true);
  cap(m, n, false);
}

void torus(MeshData& m, int n) {
  const int sides = torusSides(n);
  const Circle around(n);
  const Circle tube(sides);
  const float du = 1.0f / static_cast<float>(n), dv = 1.0f / static_cast<float>(sides);
  appendGrid(m, n, sides, [&](int i, int j) {
    const float sp = around.s[static_cast<std::size_t>(i)], cp = around.c[static_cast<std::size_t>(i)];
    const float ss = tube.s[static_cast<std::size_t>(j)], cs = tube.c[static_cast<std::size_t>(j)];
    const float r = kTorusMajor + kTorusMinor * cs;
    return Vertex{{r * sp, kTorusMinor * ss, r * cp},
                  {cs * sp, ss, cs * cp},
                  {cp, 0, -sp, 1},
                  {static_cast<float>(i) * du, static_cast<float>(j) * dv}};
  });
}

}  // namespace

std::span<const ShapeInfo> shapes() {
  return kShapes;
}

const ShapeInfo& shapeInfo(Shape shape) {
  for (const ShapeInfo& s : kShapes)
    if (s.shape == shape) return s;
  return kShapes[0];
}

MeshCounts shapeCounts(Shape shape, int tess) {
  const auto n = static_cast<std::uint64_t>(tess);
  const auto grid = [](std::uint64_t nu, std::uint64_t nv) {
    return MeshCounts{(nu + 1) * (nv + 1), 2 * nu * nv};
  };
  switch (shape) {
    case Shape::plane:
      return grid(n, n);
    case Shape::box:
      return {6 * (n + 1) * (n + 1), 12 * n * n};
    case Shape::sphere: {
      const MeshCounts g = grid(n, static_cast<std::uint64_t>(sphereRings(tess)));
      return {g.vertices, g.triangles - 2 * n};
    }
    case Shape::cylinder: {
      const MeshCounts side = grid(n, static_cast<std::uint64_t>(cylinderBands(tess)));
      const auto rings = static_cast<std::uint64_t>(capRings(tess));
      return {side.vertices + 2 * (1 + rings * n), side.triangles + 2 * n * (2 * rings - 1)};
    }
    case Shape::torus:
      return grid(n, static_cast<std::uint64_t>(torusSides(tess)));
  }
  return {};
}

void checkTessellation(Shape shape, int tess) {
  const ShapeInfo& info = shapeInfo(shape);
  if (tess < info.min_tess || tess > info.max_tess) {
    throw UsageError("tessellation " + std::to_string(tess) + " is outside " + std::string(info.name) +
                     "'s range " + std::to_string(info.min_tess) + ".." + std::to_string(info.max_tess));
  }
}

MeshData generateShape(Shape shape, int tess, const MemoryBudget& budget) {
  const ShapeInfo& info = shapeInfo(shape);
  const std::string name(info.name);
  checkTessellation(shape, tess);
  const MeshCounts counts = shapeCounts(shape, tess);
  requireWithinBudget(counts.bytes(), budget,
                      name + " at tessellation " + std::to_string(tess) + " (" +
                          std::to_string(counts.vertices) + " vertices, " + std::to_string(counts.triangles) +
                          " triangles)",
                      "lower the tessellation");
  MeshData mesh;
  mesh.vertices.reserve(counts.vertices);
  mesh.indices.reserve(counts.triangles * 3);
  switch (shape) {
    case Shape::plane:
      plane(mesh, tess);
      break;
    case Shape::box:
      box(mesh, tess);
      break;
    case Shape::sphere:
      sphere(mesh, tess);
      break;
    case Shape::cylinder:
      cylinder(mesh, tess);
      break;
    case Shape::torus:
      torus(mesh, tess);
      break;
  }
  mesh.has_uvs = true;
  return mesh;
}

}  // namespace texbench
