#pragma once
// A mesh in GL buffers: one interleaved vertex buffer, one 32-bit index buffer, and the vertex
// array that binds them to attribute locations 0 position, 1 normal, 2 tangent, 3 uv.
#include "geometry/mesh.hpp"
#include "gl/handles.hpp"

namespace texbench {

struct GpuMesh {
  VertexArray vao;
  Buffer vertices;
  Buffer indices;
  GLsizei index_count = 0;

  void draw() const;  // glDrawElements of every triangle; binds and unbinds the VAO
};

// Uploads with GL_STATIC_DRAW; an out-of-memory shows at the next Context::check.
GpuMesh uploadMesh(const MeshData& mesh);

}  // namespace texbench
