#pragma once
// One binding number per resource name across a program's stages, as a GL program has: glslang
// numbers each stage's samplers on its own (a fragment stage of samplers alone starts at 0, where
// the vertex stage's default uniform block is), so the linked stages would disagree. This rewrites
// the Binding decorations of every stage's SPIR-V in place: the default uniform block 0, every
// other resource by name from 1, in the order the stages first name them. Pure, on the words.
#include <string>
#include <vector>

#include "compile/vulkan/spirv_build.hpp"

namespace texbench {

// Throws ShaderError for SPIR-V too damaged to walk (an instruction running past the end).
void unifyBindings(std::vector<SpirvStage>& stages);

}  // namespace texbench
