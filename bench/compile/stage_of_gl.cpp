#include "compile/stage_of_gl.hpp"

namespace texbench {

ShaderStage stageOfGl(GLenum stage) {
  switch (stage) {
    case GL_TESS_CONTROL_SHADER:
      return ShaderStage::tess_control;
    case GL_TESS_EVALUATION_SHADER:
      return ShaderStage::tess_evaluation;
    case GL_GEOMETRY_SHADER:
      return ShaderStage::geometry;
    case GL_FRAGMENT_SHADER:
      return ShaderStage::fragment;
    default:
      return ShaderStage::vertex;
  }
}

}  // namespace texbench
