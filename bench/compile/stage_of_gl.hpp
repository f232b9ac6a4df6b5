#pragma once
// The compile rows' stage of a GL shader stage (GL_FRAGMENT_SHADER -> fragment), for the GL and
// the Vulkan back ends alike.
#include "compile/compiler_notes.hpp"
#include "gl/gl.hpp"

namespace texbench {

ShaderStage stageOfGl(GLenum stage);

}  // namespace texbench
