#include "geometry/mesh_source.hpp"

#include "core/errors.hpp"
#include "geometry/obj_import.hpp"
#include "geometry/tangents.hpp"

namespace texbench {

std::string MeshSpec::name() const {
  if (const Shape* s = std::get_if<Shape>(&source)) return std::string(shapeInfo(*s).name);
  const std::string& path = std::get<std::string>(source);
  return path == kBunnyPath ? "bunny" : path;
}

MeshSpec parseMeshSpec(std::string_view text) {
  MeshSpec spec;
  std::string names;
  for (const ShapeInfo& s : shapes()) {
    if (s.name == text) {
      spec.source = s.shape;
      return spec;
    }
    names += std::string(s.name) + ", ";
  }
  if (text == "bunny") {
    spec.source = std::string(kBunnyPath);
    return spec;
  }
  if (text.find('/') != std::string_view::npos || text.ends_with(".obj") || text.ends_with(".OBJ")) {
    spec.source = std::string(text);
    return spec;
  }
  throw UsageError("unknown mesh " + quoteValue(text) + "; use one of " + names +
                   "bunny, or a path to an .obj file");
}

Mapping defaultMapping(const MeshSpec& spec, bool has_uvs) {
  if (const Shape* s = std::get_if<Shape>(&spec.source)) return shapeInfo(*s).default_mapping;
  return has_uvs ? Mapping::param : Mapping::box;
}

LoadedMesh loadMesh(const MeshSpec& spec, const MemoryBudget& budget) {
  LoadedMesh out;
  if (const Shape* shape = std::get_if<Shape>(&spec.source)) {
    out.tess = spec.tess.value_or(shapeInfo(*shape).default_tess);
    out.mesh = generateShape(*shape, out.tess, budget);
    out.mapping = spec.mapping.value_or(shapeInfo(*shape).default_mapping);
    // A shape's default mapping is the one its own UVs realise: keep them and the analytic tangents.
    if (out.mapping != shapeInfo(*shape).default_mapping && out.mapping != Mapping::param) {
      applyMapping(out.mesh, out.mapping);
      computeTangents(out.mesh);
    }
    return out;
  }
  if (spec.tess) {
    throw UsageError("--tess applies to built-in meshes; '" + spec.name() + "' is a fixed model");
  }
  out.mesh = importObj(std::get<std::string>(spec.source), budget);
  out.mapping = spec.mapping.value_or(defaultMapping(spec, out.mesh.has_uvs));
  applyMapping(out.mesh, out.mapping);
  computeTangents(out.mesh);
  return out;
}

}  // namespace texbench
