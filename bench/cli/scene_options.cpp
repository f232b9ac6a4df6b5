#include "cli/scene_options.hpp"

namespace texbench {

void addSceneOptions(CLI::App& command, SceneOptions& o) {
  command.add_option("--mesh", o.mesh,
                     "Built-in mesh name, bunny, or a path to an .obj file (default plane)");
  command.add_option("--tess", o.tess,
                     "Tessellation of a built-in mesh (default per mesh; see texbench list)");
  command.add_option("--mapping", o.mapping, "UV mapping (default per mesh; see texbench list --mappings)");
  command.add_option("--texture", o.texture, "Built-in texture name or an image path (default bricks)");
  command.add_option("--texture-size", o.texture_size,
                     "Size of a built-in texture, a power of two (default 512)");
}

SceneSpec toSceneSpec(const SceneOptions& o) {
  SceneSpec s{parseMeshSpec(o.mesh), parseTextureSpec(o.texture)};
  if (o.tess != SceneOptions::kNotGiven) s.mesh.tess = o.tess;
  if (!o.mapping.empty()) s.mesh.mapping = parseMapping(o.mapping);
  s.texture.size = o.texture_size;
  return s;
}

}  // namespace texbench
