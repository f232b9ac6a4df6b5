#pragma once
// What `--mesh NAME|PATH`, `--tess N` and `--mapping M` ask for, parsed once, and the finished
// mesh they give: positions, normals, UVs by the mapping and tangents, ready to upload.
#include <optional>
#include <string>
#include <string_view>
#include <variant>

#include "core/memory_budget.hpp"
#include "geometry/mapping.hpp"
#include "geometry/mesh.hpp"
#include "geometry/shapes.hpp"

namespace texbench {

// The suite's real model, from Debian's glmark2-data (scripts/setup installs it).
inline constexpr std::string_view kBunnyPath = "/usr/share/glmark2/models/bunny.obj";

struct MeshSpec {
  std::variant<Shape, std::string> source = Shape::plane;  // a built-in shape or an OBJ path
  std::optional<int> tess;                                 // built-ins only; default per shape
  std::optional<Mapping> mapping;                          // default per mesh

  std::string name() const;  // "plane", "bunny", or the path as given
};

// A built-in name (plane, box, sphere, cylinder, torus), `bunny`, or a path to an .obj file.
// Throws UsageError for an unknown name.
MeshSpec parseMeshSpec(std::string_view text);

// The mapping a mesh gets when none is asked for: the shape's own (its UVs realise it), an
// OBJ's own UVs where it has them, else box mapping.
Mapping defaultMapping(const MeshSpec& spec, bool has_uvs);

struct LoadedMesh {
  MeshData mesh;
  Mapping mapping = Mapping::param;
  int tess = 0;  // 0 for OBJ models
};

// Generates or imports, applies the mapping and computes the tangents (built-in shapes keep
// their analytic ones when the mapping is their own). Throws UsageError for every bad input.
LoadedMesh loadMesh(const MeshSpec& spec, const MemoryBudget& budget = {});

}  // namespace texbench
