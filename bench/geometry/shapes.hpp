#pragma once
// The built-in parametric meshes. Each fits the cube [-1, 1]^3, comes with its own UVs and
// analytic tangents (T = dP/du normalised), and takes one tessellation parameter N.
#include <span>
#include <string_view>

#include "core/memory_budget.hpp"
#include "geometry/mapping.hpp"
#include "geometry/mesh.hpp"

namespace texbench {

enum class Shape { plane, box, sphere, cylinder, torus };

struct ShapeInfo {
  Shape shape;
  std::string_view name;
  std::string_view parameters;  // what N means for this shape
  int min_tess;
  int max_tess;
  int default_tess;
  Mapping default_mapping;
};
std::span<const ShapeInfo> shapes();
const ShapeInfo& shapeInfo(Shape shape);

// Exact counts at tessellation N, without generating (for budgets and listings).
MeshCounts shapeCounts(Shape shape, int tess);

// Throws UsageError naming the shape's range when N is outside it (suites check their
// fields with it before anything runs).
void checkTessellation(Shape shape, int tess);

// Checks N against the shape's range and the memory budget (UsageError naming the range or the
// computed size), then generates.
MeshData generateShape(Shape shape, int tess, const MemoryBudget& budget = {});

}  // namespace texbench
