#pragma once
// The flags that choose a scene (--mesh, --tess, --mapping, --texture, --texture-size), shared
// by inspect and render, parsed once into a MeshSpec and a TextureSpec.
#include <CLI/CLI.hpp>

#include <limits>
#include <string>

#include "geometry/mesh_source.hpp"
#include "textures/texture_source.hpp"

namespace texbench {

struct SceneOptions {
  static constexpr int kNotGiven = std::numeric_limits<int>::min();
  std::string mesh = "plane";
  int tess = kNotGiven;
  std::string mapping;
  std::string texture = "bricks";
  int texture_size = kDefaultTextureSize;
};

void addSceneOptions(CLI::App& command, SceneOptions& options);

struct SceneSpec {
  MeshSpec mesh;
  TextureSpec texture;
};
// Throws UsageError for an unknown mesh, mapping or texture.
SceneSpec toSceneSpec(const SceneOptions& options);

}  // namespace texbench
