// technique.toml and a stage of its folder: the manifest parsed and checked against the folder's
// files (every key, the stages, their #version lines, the includes, the march's macros), as
// `--techniques DIR` reads a user's folder. The input is the manifest, then, after a line that is
// exactly "@@", the text of mine.frag (without one, a stage that includes texbench's pieces and a
// file of its own): issue 42's shapes live in both halves (a define's value, a pass's forms, an
// include with text after its name, a #version GLSL lacks or above min_gl).
#include "fuzz_input.hpp"
#include "techniques/manifest.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace texbench;
  const std::string text = fuzz::text(data, size);
  const std::size_t sep = text.find("\n@@\n");
  auto files = std::make_shared<ShaderFiles>();
  files->label = "fuzz/";
  files->files.emplace("technique.toml", sep == std::string::npos ? text : text.substr(0, sep));
  files->files.emplace("mine.frag",
                       sep != std::string::npos
                           ? text.substr(sep + 4)
                           : "#version 330 core\n#include \"common/surface_inputs.glsl\"\n#include \"inc.glsl\"\n"
                             "out vec4 frag_color;\nvoid main() { REPEAT_LINEAR(if (v_uv.x > 2.0) break;) frag_color = vec4(1.0); }\n");
  files->files.emplace("inc.glsl", "float own() { return 1.0; }\n");
  files->files.emplace("d/d/d/d/d/deep.glsl", "float deep() { return 1.0; }\n");  // past the folder depth read
  fuzz::refusedOrAccepted([&] { techniqueFromFiles(files); });
  return 0;
}
