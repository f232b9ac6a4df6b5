#include "geometry/mapping.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <unordered_map>

#include "core/errors.hpp"

namespace texbench {
namespace {

constexpr float kTwoPiF = 6.28318530717958647692f;
constexpr float kPiF = 3.14159265358979323846f;

constexpr MappingInfo kMappings[] = {
    {Mapping::param, "param", "the mesh's own parametric UVs (built-in meshes, OBJ files with vt)"},
    {Mapping::planar_x, "planar-x", "parallel projection along X onto the YZ plane"},
    {Mapping::planar_y, "planar-y", "parallel projection along Y onto the XZ plane"},
    {Mapping::planar_z, "planar-z", "parallel projection along Z onto the XY plane"},
    {Mapping::cylindrical, "cylindrical", "unit cylinder around Y: u = angle, v = height"},
    {Mapping::spherical, "spherical", "sphere about the centre: u = longitude, v = latitude"},
    {Mapping::box, "box", "six planar projections, each triangle on the cube face its normal faces"},
};

// A projection frame: u grows along t, v along b (t x b = the face's outward normal).
struct Frame {
  glm::vec3 t;
  glm::vec3 b;
};

// +X -X +Y -Y +Z -Z: the same frames the box generator uses, so box mapping on the box is
// its own parametrisation.
constexpr std::array<Frame, 6> kBoxFrames = {{
    {{0, 0, -1}, {0, 1, 0}},
    {{0, 0, 1}, {0, 1, 0}},
    {{1, 0, 0}, {0, 0, -1}},
    {{1, 0, 0}, {0, 0, 1}},
    {{1, 0, 0}, {0, 1, 0}},
    {{-1, 0, 0}, {0, 1, 0}},
}};

int boxFace(const glm::vec3& n) {
  const glm::vec3 a = glm::abs(n);
  if (a.x >= a.y && a.x >= a.z) return n.x >= 0 ? 0 : 1;
  if (a.y >= a.z) return n.y >= 0 ? 2 : 3;
  return n.z >= 0 ? 4 : 5;
}

glm::vec2 project(const Frame& f, const glm::vec3& d, float scale) {
  return {0.5f + glm::dot(d, f.t) / scale, 0.5f + glm::dot(d, f.b) / scale};
}

float longitude(const glm::vec3& d) {
  const float u = std::atan2(d.x, d.z) / kTwoPiF;
  return u < 0 ? u + 1.0f : u;
}

struct MappingFrame {
  Mapping mapping;
  glm::vec3 centre;
  float scale;  // largest bounding-box side
  float y_min;
  float y_extent;
};

// The UVs of one triangle's corners under the mapping, seams resolved within the triangle.
std::array<glm::vec2, 3> triangleUvs(const MappingFrame& c, const std::array<glm::vec3, 3>& p) {
  std::array<glm::vec3, 3> d{p[0] - c.centre, p[1] - c.centre, p[2] - c.centre};
  std::array<glm::vec2, 3> uv{};
  switch (c.mapping) {
    case Mapping::planar_x:
      for (int i = 0; i < 3; ++i) uv[i] = project(kBoxFrames[0], d[i], c.scale);
      return uv;
    case Mapping::planar_y:
      for (int i = 0; i < 3; ++i) uv[i] = project(kBoxFrames[2], d[i], c.scale);
      return uv;
    case Mapping::planar_z:
      for (int i = 0; i < 3; ++i) uv[i] = project(kBoxFrames[4], d[i], c.scale);
      return uv;
    case Mapping::box: {
      const Frame& f = kBoxFrames[boxFace(glm::cross(p[1] - p[0], p[2] - p[0]))];
      for (int i = 0; i < 3; ++i) uv[i] = project(f, d[i], c.scale);
      return uv;
    }
    default:
      break;
  }
  // Cylindrical and spherical: u from the longitude, wrapped consistently within the triangle.
  std::array<bool, 3> on_axis{};
  for (int i = 0; i < 3; ++i) {
    on_axis[i] = d[i].x * d[i].x + d[i].z * d[i].z < 1e-12f * c.scale * c.scale;
    uv[i].x = longitude(d[i]);
    uv[i].y =
        c.mapping == Mapping::cylindrical
            ? (c.y_extent > 0 ? (p[i].y - c.y_min) / c.y_extent : 0.5f)
            : 0.5f + std::asin(std::clamp(d[i].y / std::max(glm::length(d[i]), 1e-30f), -1.0f, 1.0f)) / kPiF;
  }
  float lo = 2.0f, hi = -1.0f;
  for (int i = 0; i < 3; ++i) {
    if (on_axis[i]) continue;
    lo = std::min(lo, uv[i].x);
    hi = std::max(hi, uv[i].x);
  }
  if (hi - lo > 0.5f) {  // the triangle straddles the seam: take its corners past 1 instead
    for (int i = 0; i < 3; ++i)
      if (!on_axis[i] && uv[i].x < 0.5f) uv[i].x += 1.0f;
  }
  // A pole has no longitude: give it the mean of the triangle's other corners.
  float sum = 0;
  int n = 0;
  for (int i = 0; i < 3; ++i) {
    if (on_axis[i]) continue;
    sum += uv[i].x;
    ++n;
  }
  for (int i = 0; i < 3; ++i)
    if (on_axis[i]) uv[i].x = n > 0 ? sum / static_cast<float>(n) : 0.5f;
  return uv;
}

struct UvCornerKey {
  std::uint32_t vertex;
  std::uint32_t u_bits;
  std::uint32_t v_bits;
  bool operator==(const UvCornerKey&) const = default;
};
struct UvCornerHash {
  std::size_t operator()(const UvCornerKey& k) const noexcept {
    std::uint64_t h = k.vertex * 0x9E3779B97F4A7C15ull;
    h ^= (static_cast<std::uint64_t>(k.u_bits) << 32 | k.v_bits) + 0x7F4A7C15ull + (h << 6) + (h >> 2);
    return static_cast<std::size_t>(h);
  }
};

std::uint32_t bits(float f) {
  std::uint32_t b = 0;
  std::memcpy(&b, &f, sizeof b);
  return b;
}

}  // namespace

std::span<const MappingInfo> mappings() {
  return kMappings;
}

Mapping parseMapping(std::string_view text) {
  std::string names;
  for (const MappingInfo& m : kMappings) {
    if (m.name == text) return m.mapping;
    names += names.empty() ? "" : ", ";
    names += m.name;
  }
  throw UsageError("unknown mapping '" + std::string(text) + "'; use one of " + names);
}

std::string_view mappingName(Mapping mapping) {
  for (const MappingInfo& m : kMappings)
    if (m.mapping == mapping) return m.name;
  return "unknown";
}

void applyMapping(MeshData& mesh, Mapping mapping) {
  if (mapping == Mapping::param) {
    if (!mesh.has_uvs) {
      throw UsageError(
          "the mesh has no UVs of its own; pick a mapping: planar-x, planar-y, planar-z, "
          "cylindrical, spherical or box");
    }
    return;
  }
  const Bounds b = bounds(mesh);
  const glm::vec3 size = b.size();
  const MappingFrame c{mapping, b.centre(), std::max({size.x, size.y, size.z, 1e-30f}), b.min.y, size.y};
  std::vector<Vertex> out;
  out.reserve(mesh.vertices.size() + mesh.vertices.size() / 8);
  std::unordered_map<UvCornerKey, std::uint32_t, UvCornerHash> seen;
  seen.reserve(mesh.vertices.size() * 2);
  for (std::size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
    const std::array<std::uint32_t, 3> idx{mesh.indices[t], mesh.indices[t + 1], mesh.indices[t + 2]};
    const std::array<glm::vec3, 3> p{mesh.vertices[idx[0]].position, mesh.vertices[idx[1]].position,
                                     mesh.vertices[idx[2]].position};
    const std::array<glm::vec2, 3> uv = triangleUvs(c, p);
    for (int i = 0; i < 3; ++i) {
      const UvCornerKey key{idx[i], bits(uv[i].x), bits(uv[i].y)};
      auto [it, inserted] = seen.try_emplace(key, static_cast<std::uint32_t>(out.size()));
      if (inserted) {
        Vertex v = mesh.vertices[idx[i]];
        v.uv = uv[i];
        out.push_back(v);
      }
      mesh.indices[t + i] = it->second;
    }
  }
  mesh.vertices = std::move(out);
  mesh.has_uvs = true;
}

}  // namespace texbench
