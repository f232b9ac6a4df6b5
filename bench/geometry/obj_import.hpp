#pragma once
// Real models from Wavefront OBJ files, read by Debian's tinyobjloader after a strict check.
#include <string>

#include "core/memory_budget.hpp"
#include "geometry/mesh.hpp"

namespace texbench {

// Reads, triangulates and cleans an OBJ: vertices are centred on their bounding box and scaled
// so that its largest side is 2 (the built-in meshes' size); zero-area triangles are dropped
// and counted (MeshData::dropped_degenerate); missing normals are computed (smooth,
// area-weighted); has_uvs says whether every corner had a texture coordinate. Tangents are not
// computed here (they follow the mapping). Throws UsageError naming the file (and line) when it
// is missing, unreadable, malformed, larger than the budget or without triangles.
MeshData importObj(const std::string& path, const MemoryBudget& budget = {});

}  // namespace texbench
