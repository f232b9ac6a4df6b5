#pragma once
// Per-vertex normals and tangent frames from a mesh's triangles and UVs.
#include "geometry/mesh.hpp"

namespace texbench {

// Smooth normals: each vertex gets the area-weighted mean of its triangles' normals (for meshes
// that come without them, such as bunny.obj).
void computeNormals(MeshData& mesh);

// Tangents by glTF's MikkTSpace conventions: each triangle's tangent and bitangent from its UV
// derivatives, summed per vertex weighted by the corner angle, T orthonormalised against N
// (Gram-Schmidt), w = +1 when cross(N, T) points along the UV bitangent and -1 when mirrored,
// so the shader's B = cross(N, T) * w. Unlike the full MikkTSpace, vertices are not split where
// the handedness flips within a shared vertex (mirrored UVs meeting at one vertex); where UVs
// give no direction (degenerate mapping) T is any unit vector perpendicular to N.
void computeTangents(MeshData& mesh);

// A unit vector perpendicular to n (n unit).
glm::vec3 anyPerpendicular(const glm::vec3& n);

}  // namespace texbench
