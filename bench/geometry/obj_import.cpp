#include "geometry/obj_import.hpp"

#include <tiny_obj_loader.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <unordered_map>

#include "core/errors.hpp"
#include "core/input_file.hpp"
#include "geometry/obj_validate.hpp"
#include "geometry/tangents.hpp"

namespace texbench {
namespace {

std::string readText(const std::string& path, const MemoryBudget& budget) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) throw UsageError("mesh file '" + path + "' does not exist");
  if (!std::filesystem::is_regular_file(path, ec))
    throw UsageError("mesh '" + path + "' is not a regular file");
  const auto size = std::filesystem::file_size(path, ec);
  // The text is a lower bound on what the parsed mesh takes: a file over budget is refused unread.
  requireWithinBudget(ec ? 0 : size, budget, "mesh file '" + path + "'", "use a smaller model");
  return readInputFile(path, static_cast<std::size_t>(budget.bytes));
}

struct ObjCornerKey {
  int v, vt, vn;
  bool operator==(const ObjCornerKey&) const = default;
};
struct ObjCornerHash {
  std::size_t operator()(const ObjCornerKey& k) const noexcept {
    return (static_cast<std::size_t>(k.v) * 73856093u) ^ (static_cast<std::size_t>(k.vt + 1) * 19349663u) ^
           (static_cast<std::size_t>(k.vn + 1) * 83492791u);
  }
};

// Centre on the bounding box, largest side 2.
void normalise(MeshData& mesh, const std::string& path) {
  const Bounds b = bounds(mesh);
  const glm::vec3 s = b.size();
  const float side = std::max({s.x, s.y, s.z});
  // Both ends of single precision: a span beyond it is infinite, and 2/side overflows for a
  // mesh smaller than about 1e-38 (the scale would be infinite, the positions NaN).
  const double scale = side > 0 ? 2.0 / static_cast<double>(side) : 1.0;
  if (!std::isfinite(side) || !std::isfinite(static_cast<float>(scale)) || !std::isfinite(b.centre().x) ||
      !std::isfinite(b.centre().y) || !std::isfinite(b.centre().z)) {
    char size[32];
    std::snprintf(size, sizeof size, "%g", static_cast<double>(side));
    throw UsageError("mesh file '" + path + "' spans " + size +
                     " units, beyond what single precision can scale to a side of 2; rescale the model");
  }
  for (Vertex& v : mesh.vertices) v.position = (v.position - b.centre()) * static_cast<float>(scale);
}

// Drops triangles with a repeated corner or (near) zero area; returns how many.
int dropDegenerate(MeshData& mesh) {
  std::size_t out = 0;
  int dropped = 0;
  for (std::size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
    const std::uint32_t a = mesh.indices[t], b = mesh.indices[t + 1], c = mesh.indices[t + 2];
    const glm::vec3 n = glm::cross(mesh.vertices[b].position - mesh.vertices[a].position,
                                   mesh.vertices[c].position - mesh.vertices[a].position);
    // Positions are normalised to a side of 2: an area below 1e-12 is a rounding residue.
    if (a == b || b == c || a == c || glm::length(n) < 2e-12f) {
      ++dropped;
      continue;
    }
    mesh.indices[out++] = a;
    mesh.indices[out++] = b;
    mesh.indices[out++] = c;
  }
  mesh.indices.resize(out);
  return dropped;
}

}  // namespace

MeshData importObj(const std::string& path, const MemoryBudget& budget) {
  const std::string text = readText(path, budget);
  validateObj(path, text);
  tinyobj::ObjReaderConfig config;
  config.triangulate = true;
  config.vertex_color = false;
  config.mtl_search_path = "";  // materials play no part; a missing .mtl must not fail the load
  tinyobj::ObjReader reader;
  if (!reader.ParseFromString(text, "", config)) {
    throw UsageError("cannot parse mesh file '" + path + "': " + oneLine(reader.Error()));
  }
  const tinyobj::attrib_t& attrib = reader.GetAttrib();
  MeshData mesh;
  std::unordered_map<ObjCornerKey, std::uint32_t, ObjCornerHash> seen;
  bool all_normals = true;
  bool all_uvs = true;
  for (const tinyobj::shape_t& shape : reader.GetShapes()) {
    for (const tinyobj::index_t& i : shape.mesh.indices) {
      all_normals = all_normals && i.normal_index >= 0;
      all_uvs = all_uvs && i.texcoord_index >= 0;
      const ObjCornerKey key{i.vertex_index, i.texcoord_index, i.normal_index};
      auto [it, inserted] = seen.try_emplace(key, static_cast<std::uint32_t>(mesh.vertices.size()));
      if (inserted) {
        // The validator has checked every index; this holds the line should the two parsers
        // ever read a corner differently (they did: "1/ 3" was read as texture index 3).
        const auto fits = [](int index, std::size_t count, std::size_t width) {
          return index < 0 || static_cast<std::size_t>(index) * width + width <= count;
        };
        if (i.vertex_index < 0 || !fits(i.vertex_index, attrib.vertices.size(), 3) ||
            !fits(i.normal_index, attrib.normals.size(), 3) || !fits(i.texcoord_index, attrib.texcoords.size(), 2))
          throw UsageError("mesh file '" + path + "' has a face index beyond the data it defines");
        Vertex v;
        const auto p = static_cast<std::size_t>(i.vertex_index) * 3;
        v.position = {attrib.vertices[p], attrib.vertices[p + 1], attrib.vertices[p + 2]};
        if (i.normal_index >= 0) {
          const auto n = static_cast<std::size_t>(i.normal_index) * 3;
          v.normal = {attrib.normals[n], attrib.normals[n + 1], attrib.normals[n + 2]};
        }
        if (i.texcoord_index >= 0) {
          const auto t = static_cast<std::size_t>(i.texcoord_index) * 2;
          v.uv = {attrib.texcoords[t], attrib.texcoords[t + 1]};
        }
        mesh.vertices.push_back(v);
      }
      mesh.indices.push_back(it->second);
    }
  }
  normalise(mesh, path);
  mesh.dropped_degenerate = dropDegenerate(mesh);
  if (mesh.indices.empty()) throw UsageError("mesh file '" + path + "' has no triangles with any area");
  if (all_normals) {
    for (Vertex& v : mesh.vertices) {
      const float l = glm::length(v.normal);
      v.normal = l > 0 ? v.normal / l : glm::vec3(0, 1, 0);
    }
  } else {
    computeNormals(mesh);  // some or all corners lack one: smooth normals for all
  }
  mesh.has_uvs = all_uvs;
  return mesh;
}

}  // namespace texbench
