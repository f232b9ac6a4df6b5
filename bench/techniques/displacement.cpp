// displacement: vertex displacement by vertex texture fetch; statically lit or normal-mapped.
#include "techniques/plans.hpp"

namespace texbench {

TechniqueInfo displacementTechnique() {
  return {
      .name = "displacement",
      .description = "vertex displacement by vertex texture fetch (thesis 3.6); wants a vertex per texel",
      .order = 70,
      .needs_vertex_texture_fetch = true,
      .maps = kAlbedoMap | kHeightMap | kNormalMap,
      .height_field = true,
      .params = {scaleParam(),
                 {.name = "normal-map",
                  .default_value = 1.0,
                  .min = 0.0,
                  .max = 1.0,
                  .description = "1: light with the normal map; 0: static (normals unchanged)"}},
      .plan =
          [](const TechniqueConfig& c) {
            std::vector<ShaderDefine> d{{"ALBEDO_TEXTURE", "1"}};
            if (c.param("normal-map") >= 0.5) d.push_back({"NORMAL_MAP", "1"});
            return std::vector<PassPlan>{
                {.stages = {"techniques/displacement.vert", "techniques/shade.frag"}, .defines = d}};
          },
  };
}

}  // namespace texbench
