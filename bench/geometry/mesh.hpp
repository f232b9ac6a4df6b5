#pragma once
// Mesh data as plain CPU structs: what generators and the OBJ importer produce, what mapping
// and tangent functions transform, and what upload turns into GL buffers.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include <glm/glm.hpp>

namespace texbench {

// Interleaved, 48 bytes: the layout the vertex shaders read (locations 0..3).
struct Vertex {
  glm::vec3 position{0.0f};
  glm::vec3 normal{0.0f, 0.0f, 1.0f};
  glm::vec4 tangent{1.0f, 0.0f, 0.0f, 1.0f};  // xyz unit, w handedness: B = cross(N, T) * w
  glm::vec2 uv{0.0f};
};
static_assert(sizeof(Vertex) == 48, "the vertex layout is part of the shader interface");

struct MeshData {
  std::vector<Vertex> vertices;
  std::vector<std::uint32_t> indices;  // triangles, counter-clockwise seen from outside
  int dropped_degenerate = 0;          // zero-area triangles removed on import
  bool has_uvs = false;                // false until a generator or a mapping set them

  std::size_t triangleCount() const { return indices.size() / 3; }
};

struct MeshCounts {
  std::uint64_t vertices = 0;
  std::uint64_t triangles = 0;
  std::uint64_t bytes() const { return vertices * sizeof(Vertex) + triangles * 3 * sizeof(std::uint32_t); }
};

// Axis-aligned bounds of the positions; an empty mesh gives min = max = 0.
struct Bounds {
  glm::vec3 min{0.0f};
  glm::vec3 max{0.0f};
  glm::vec3 centre() const { return (min + max) * 0.5f; }
  glm::vec3 size() const { return max - min; }
};
Bounds bounds(const MeshData& mesh);

// World units per UV unit, averaged over the surface: sqrt(world area / UV area). Displacement
// moves vertices by depth * this, so that geometry matches what per-pixel techniques trace with
// a depth given in UV units. 1 when the UVs cover no area.
float worldPerUv(const MeshData& mesh);

}  // namespace texbench
