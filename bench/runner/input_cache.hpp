#pragma once
// CPU-side inputs shared between the configs of one process: meshes, textures and derived maps
// are built once (a cone map costs seconds), and the reference frames of --fidelity rendered
// once. The runner and `texbench compile` prepare their configs from it alike.
#include <map>
#include <string>

#include "geometry/mesh_source.hpp"
#include "gl/capabilities.hpp"
#include "gl/context.hpp"
#include "suite/config_spec.hpp"
#include "render/scene.hpp"
#include "textures/procedural.hpp"

namespace texbench {

struct RunSettings;

struct InputCache {
  std::map<std::string, LoadedMesh> meshes;
  std::map<std::string, HeightTexture> textures;
  std::map<std::string, SceneMaps> maps;
  std::map<std::string, Image> references;

  static std::string textureKey(const ConfigSpec& c) { return c.texture + "|" + std::to_string(c.texture_size); }

  const LoadedMesh& mesh(const ConfigSpec& c);
  const HeightTexture& texture(const ConfigSpec& c);
  std::string cone_cache_dir;  // RunSettings::input_cache_dir

  const SceneMaps& sceneMaps(const ConfigSpec& c, unsigned bits, float scale);
  // The height field as real geometry, rendered once per texture, scale, view and size.
  const Image& reference(Context& context, const GlCapabilities& caps, const ConfigSpec& c, double scale,
                         const RunSettings& s);
};

}  // namespace texbench
