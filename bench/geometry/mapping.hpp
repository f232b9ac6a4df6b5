#pragma once
// Texture-coordinate generators for any mesh: the thesis's four mapping functions (planar,
// cylindrical, spherical, box) plus `param`, a generator's own parametric coordinates.
#include <span>
#include <string>
#include <string_view>

#include "geometry/mesh.hpp"

namespace texbench {

enum class Mapping { param, planar_x, planar_y, planar_z, cylindrical, spherical, box };

struct MappingInfo {
  Mapping mapping;
  std::string_view name;
  std::string_view description;
};
std::span<const MappingInfo> mappings();

// Throws UsageError naming the value and the choices.
Mapping parseMapping(std::string_view text);
std::string_view mappingName(Mapping mapping);

// Replaces the mesh's UVs with the mapping's, about the centre of its bounding box and scaled
// by its largest side (so a texture keeps its aspect). Vertices are split wherever the UVs of
// adjacent triangles differ: along the wrap seam of cylindrical and spherical mapping, at the
// poles, and between box faces; so no triangle interpolates across a seam. Tangents are left
// stale: call computeTangents after. `param` keeps the mesh's own UVs and throws UsageError
// when it has none.
void applyMapping(MeshData& mesh, Mapping mapping);

}  // namespace texbench
