#pragma once
// What a frame draws: the mesh and the maps its technique samples, on the GPU. Built once per
// configuration; frames only bind and draw it.
#include <string>

#include "geometry/mesh.hpp"
#include "gl/gpu_mesh.hpp"
#include "gl/capabilities.hpp"
#include "gl/handles.hpp"
#include "textures/float_image.hpp"
#include "textures/image.hpp"
#include "textures/procedural.hpp"

namespace texbench {

// The maps derived on the CPU for one technique (only those its MapBits ask for are filled).
struct SceneMaps {
  Image albedo;
  FloatImage height;
  Image normal;  // derived with the technique's scale, so the lighting matches its relief
  FloatImage emboss;
  FloatImage cone;
};
// `cone_cache_dir`: where cone maps are kept between processes (textures/cone_map_cache.hpp);
// "" computes them here.
SceneMaps deriveMaps(const HeightTexture& texture, unsigned maps, float scale, const std::string& cone_cache_dir = "");

// Texture units, fixed: the programs' samplers are set to these once.
enum TextureUnit : int { kUnitAlbedo = 0, kUnitHeight = 1, kUnitNormal = 2, kUnitEmboss = 3, kUnitCone = 4 };

struct Scene {
  GpuMesh mesh;
  Texture albedo, height, normal, emboss, cone;
  float world_per_uv = 1.0f;

  void bindTextures() const;
};
// The maps in the formats the context takes: on GL ES without GL_EXT_texture_norm16 the 16-bit
// height and cone maps are half floats (capabilities.hpp).
Scene uploadScene(const MeshData& mesh, const SceneMaps& maps, const GlCapabilities& caps);

}  // namespace texbench
