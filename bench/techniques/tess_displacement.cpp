// tess-displacement: displacement of GL 4 tessellation-shader vertices, the level a parameter.
#include "techniques/plans.hpp"

namespace texbench {

TechniqueInfo tessDisplacementTechnique() {
  return {
      .name = "tess-displacement",
      .description = "displacement of vertices made by GL 4 tessellation shaders, normal-mapped",
      .order = 80,
      .min_version = {4, 0},
      .needs_tessellation = true,
      .maps = kAlbedoMap | kHeightMap | kNormalMap,
      .height_field = true,
      .params = {scaleParam(),
                 {.name = "level",
                  .default_value = 4.0,
                  .min = 1.0,
                  .max = 64.0,
                  .description = "tessellation level of every edge and interior",
                  .uniform = "u_tess_level"}},
      .plan =
          [](const TechniqueConfig&) {
            return std::vector<PassPlan>{{.stages = {"techniques/tess_displacement.vert",
                                                     "techniques/tess_displacement.tesc",
                                                     "techniques/tess_displacement.tese", "techniques/shade.frag"},
                                          .defines = {{"ALBEDO_TEXTURE", "1"}, {"NORMAL_MAP", "1"}},
                                          .patches = true}};
          },
  };
}

}  // namespace texbench
