#include "render/scene.hpp"

#include "gl/texture_upload.hpp"
#include "techniques/technique.hpp"
#include "textures/cone_map.hpp"
#include "textures/cone_map_cache.hpp"
#include "textures/derived_maps.hpp"

namespace texbench {

SceneMaps deriveMaps(const HeightTexture& texture, unsigned maps, float scale, const std::string& cone_cache_dir) {
  SceneMaps m;
  if (maps & kAlbedoMap) m.albedo = texture.albedo;
  if (maps & kHeightMap) m.height = texture.height;
  if (maps & kNormalMap) m.normal = encodeNormalMap(normalsFromHeight(texture.height, scale), texture.height);
  if (maps & kEmbossMap) m.emboss = embossPair(texture.height);
  if (maps & kConeMap)
    m.cone = cone_cache_dir.empty() ? relaxedConeMap(texture.height) : cachedConeMap(texture.height, cone_cache_dir);
  return m;
}

Scene uploadScene(const MeshData& mesh, const SceneMaps& maps, const GlCapabilities& caps) {
  Scene s;
  s.mesh = uploadMesh(mesh);
  s.world_per_uv = worldPerUv(mesh);
  const bool es = caps.gles;
  const bool norm16 = !es || caps.norm16_textures;
  if (!maps.albedo.rgba.empty()) s.albedo = uploadTexture(maps.albedo, GL_RGBA8);
  if (!maps.height.data.empty()) s.height = uploadTexture(maps.height, norm16 ? GL_R16 : GL_R16F, es);
  if (!maps.normal.rgba.empty()) s.normal = uploadTexture(maps.normal, GL_RGBA8);
  if (!maps.emboss.data.empty()) s.emboss = uploadTexture(maps.emboss, GL_RG8, es);
  if (!maps.cone.data.empty()) s.cone = uploadTexture(maps.cone, norm16 ? GL_RG16 : GL_RG16F, es);
  return s;
}

void Scene::bindTextures() const {
  const std::pair<int, const Texture*> units[] = {{kUnitAlbedo, &albedo},
                                                  {kUnitHeight, &height},
                                                  {kUnitNormal, &normal},
                                                  {kUnitEmboss, &emboss},
                                                  {kUnitCone, &cone}};
  for (const auto& [unit, tex] : units) {
    glActiveTexture(static_cast<GLenum>(GL_TEXTURE0 + unit));
    glBindTexture(GL_TEXTURE_2D, tex->id());
  }
  glActiveTexture(GL_TEXTURE0);
}

}  // namespace texbench
