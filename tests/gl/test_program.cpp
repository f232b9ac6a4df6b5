#include <gtest/gtest.h>

#include "core/errors.hpp"
#include "gl/gl.hpp"
#include "gl/program.hpp"
#include "gl/shader_log.hpp"
#include "gl_fixture.hpp"

namespace texbench::testing {
namespace {

std::string buildError(std::initializer_list<ShaderSource> stages) {
  try {
    buildProgram(std::vector<ShaderSource>(stages));
  } catch (const ShaderError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

using ProgramTest = GlTest;

TEST_P(ProgramTest, BrokenShaderIsReportedWithItsFileAndLine) {
  const ShaderSource broken{GL_FRAGMENT_SHADER,
                            "#version 330 core\n"
                            "out vec4 colour;\n"
                            "void main() {\n"
                            "  colour = vec4(1.0);\n"
                            "  undeclared_thing = 2.0;\n"
                            "}\n",
                            {"shaders/broken.frag"}};
  const std::string what = buildError({broken});
  EXPECT_NE(what.find("shaders/broken.frag failed to compile"), std::string::npos) << what;
  EXPECT_NE(what.find("shaders/broken.frag:5:"), std::string::npos) << what;
  EXPECT_NE(what.find("undeclared_thing"), std::string::npos) << what;
}

TEST_P(ProgramTest, LineDirectivesNameTheIncludedFile) {
  // What the include mechanism emits: lineDirective(i, n) switches to line n of files[i].
  const ShaderSource assembled{GL_FRAGMENT_SHADER,
                               "#version 330 core\n" + lineDirective(1, 1) +
                                   "\n"
                                   "float helper() { return 1.0; }\n"
                                   "float broken() { return missing_value; }\n" +
                                   lineDirective(0, 3) +
                                   "\n"
                                   "out vec4 colour;\n"
                                   "void main() { colour = vec4(helper()); }\n",
                               {"shaders/main.frag", "shaders/common/helpers.glsl"}};
  const std::string what = buildError({assembled});
  EXPECT_NE(what.find("shaders/common/helpers.glsl:2:25: error: `missing_value' undeclared"),
            std::string::npos)
      << what;
  EXPECT_EQ(what.find("shaders/main.frag:2:"), std::string::npos) << what;
}

TEST_P(ProgramTest, LinkFailureNamesTheStages) {
  const ShaderSource vert = embeddedShaderSource("test/solid_triangle.vert");
  const ShaderSource frag{GL_FRAGMENT_SHADER,
                          "#version 330 core\nfloat defined_nowhere();\nout vec4 c;\n"
                          "void main() { c = vec4(defined_nowhere()); }\n",
                          {"shaders/needs_input.frag"}};
  const std::string what = buildError({vert, frag});
  EXPECT_NE(what.find("failed to link"), std::string::npos) << what;
  EXPECT_NE(what.find("shaders/test/solid_triangle.vert + shaders/needs_input.frag"), std::string::npos)
      << what;
}

TEST_P(ProgramTest, EmbeddedShadersTakeTheirStageFromTheExtensionAndBuild) {
  const ShaderSource vert = embeddedShaderSource("common/fullscreen_triangle.vert");
  const ShaderSource frag = embeddedShaderSource("calibration/alu_loop.frag");
  EXPECT_EQ(vert.stage, static_cast<GLenum>(GL_VERTEX_SHADER));
  EXPECT_EQ(frag.stage, static_cast<GLenum>(GL_FRAGMENT_SHADER));
  EXPECT_EQ(frag.files.at(0), "shaders/calibration/alu_loop.frag");
  const ShaderSource stages[] = {vert, frag};
  const Program program = buildProgram(stages);
  GLint linked = 0;
  glGetProgramiv(program.id(), GL_LINK_STATUS, &linked);
  EXPECT_EQ(linked, GL_TRUE);
  EXPECT_GE(glGetUniformLocation(program.id(), "u_iterations"), 0);
  EXPECT_THROW(embeddedShaderSource("common/fullscreen_triangle.txt"), UsageError);
}

TEXBENCH_GL_TEST_SUITE(ProgramTest);

}  // namespace texbench::testing
