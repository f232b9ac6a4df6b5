#pragma once
// A pass's GLSL, exactly as texbench assembles it for GL, to SPIR-V for a Vulkan driver: glslang's
// library with its relaxed Vulkan rules (what `glslangValidator -V -R --amb --aml` does: loose
// uniforms gathered into one `gl_DefaultUniformBlock`, bindings and varying locations assigned
// automatically), the stages linked as one program so that every stage agrees on the bindings and
// locations. No GL-only construct is rewritten by hand: what glslang cannot take is a failed row.
#include <cstdint>
#include <string>
#include <vector>

#include "compile/compiler_notes.hpp"
#include "gl/program.hpp"

namespace texbench {

struct SpirvStage {
  ShaderStage stage = ShaderStage::vertex;
  std::vector<std::uint32_t> words;
};

// glslang's process-wide tables, set up for as long as this object lives (one per process that
// translates: a compile target's child).
class GlslangProcess {
 public:
  GlslangProcess();
  ~GlslangProcess();
  GlslangProcess(const GlslangProcess&) = delete;
  GlslangProcess& operator=(const GlslangProcess&) = delete;
};

// The program's stages in pipeline order. Throws ShaderError whose message starts with glslang's
// first error line (then the stage's file names).
std::vector<SpirvStage> glslToSpirv(const GlslangProcess& glslang, const std::vector<ShaderSource>& stages);

}  // namespace texbench
