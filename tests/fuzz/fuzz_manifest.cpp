// technique.toml: the manifest parsed and checked against a folder's files (every key, the
// stages, the includes, the march's macros), as `--techniques DIR` reads a user's folder.
#include "fuzz_input.hpp"
#include "techniques/manifest.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace texbench;
  auto files = std::make_shared<ShaderFiles>();
  files->label = "fuzz/";
  files->files.emplace("technique.toml", fuzz::text(data, size));
  // A stage the manifest may name, which includes texbench's pieces and a file of its own.
  files->files.emplace("mine.frag",
                       "#version 330 core\n#include \"common/surface_inputs.glsl\"\n#include \"inc.glsl\"\n"
                       "out vec4 frag_color;\nvoid main() { REPEAT_LINEAR(if (v_uv.x > 2.0) break;) frag_color = vec4(1.0); }\n");
  files->files.emplace("inc.glsl", "float own() { return 1.0; }\n");
  fuzz::refusedOrAccepted([&] { techniqueFromFiles(files); });
  return 0;
}
