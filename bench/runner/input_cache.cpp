#include "runner/input_cache.hpp"

#include "render/fidelity.hpp"
#include "runner/runner.hpp"
#include "textures/texture_source.hpp"

namespace texbench {

const LoadedMesh& InputCache::mesh(const ConfigSpec& c) {
  const std::string key = c.mesh + "|" + std::to_string(c.tess.value_or(-1)) + "|" + c.mapping;
  auto it = meshes.find(key);
  if (it == meshes.end()) {
    MeshSpec spec = parseMeshSpec(c.mesh);
    spec.tess = c.tess;
    if (!c.mapping.empty()) spec.mapping = parseMapping(c.mapping);
    it = meshes.emplace(key, loadMesh(spec)).first;
  }
  return it->second;
}

const HeightTexture& InputCache::texture(const ConfigSpec& c) {
  auto t = textures.find(textureKey(c));
  if (t == textures.end()) {
    TextureSpec spec = parseTextureSpec(c.texture);
    spec.size = c.texture_size;
    t = textures.emplace(textureKey(c), loadTexture(spec)).first;
  }
  return t->second;
}

const SceneMaps& InputCache::sceneMaps(const ConfigSpec& c, unsigned bits, float scale) {
  const HeightTexture& tex = texture(c);
  const std::string key = textureKey(c) + "|" + std::to_string(bits) + "|" + std::to_string(scale);
  auto it = maps.find(key);
  if (it == maps.end()) it = maps.emplace(key, deriveMaps(tex, bits, scale, cone_cache_dir)).first;
  return it->second;
}

const Image& InputCache::reference(Context& context, const GlCapabilities& caps, const ConfigSpec& c, double scale,
                                   const RunSettings& s) {
  const std::string key =
      textureKey(c) + "|" + std::to_string(scale) + "|" + std::to_string(c.view) + "|" + c.mesh + "|" + c.mapping;
  auto it = references.find(key);
  if (it == references.end()) {
    MeshSpec mesh = parseMeshSpec(c.mesh);
    if (!c.mapping.empty()) mesh.mapping = parseMapping(c.mapping);
    it = references
             .emplace(key, renderReference(context, caps, texture(c), scale, c.view, {s.width, s.height, 0}, mesh))
             .first;
  }
  return it->second;
}

}  // namespace texbench
