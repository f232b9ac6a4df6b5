#include <gtest/gtest.h>

#include <cmath>

#include "geometry/shapes.hpp"
#include "gl/gl.hpp"
#include "gl/gpu_mesh.hpp"
#include "gl/offscreen_target.hpp"
#include "gl/program.hpp"
#include "gl/texture_upload.hpp"
#include "gl_fixture.hpp"

namespace texbench::testing {
namespace {

int channel(float v) { return static_cast<int>(std::lround(v * 255.0f)); }

}  // namespace

using UploadTest = GlTest;

TEST_P(UploadTest, MeshAttributesArriveAtTheirLocations) {
  const OffscreenTarget target({64, 64, 0}, caps_);
  const GpuMesh mesh = uploadMesh(generateShape(Shape::plane, 4));
  EXPECT_EQ(mesh.index_count, 4 * 4 * 6);
  const ShaderSource stages[] = {embeddedShaderSource("test/mesh_attribute.vert"),
                                 embeddedShaderSource("test/mesh_attribute.frag")};
  const Program program = buildProgram(stages);
  glUseProgram(program.id());
  const GLint which = glGetUniformLocation(program.id(), "u_attribute");
  glDisable(GL_DEPTH_TEST);
  for (int attribute = 0; attribute < 3; ++attribute) {
    glClearColor(0, 0, 0, 0);
    glClear(GL_COLOR_BUFFER_BIT);
    glUniform1i(which, attribute);
    mesh.draw();
    const Image image = target.read();
    if (attribute == 0) EXPECT_EQ(image.at(20, 40), (Rgba8{128, 255, 128, 255})) << "normal +Y";
    if (attribute == 1) EXPECT_EQ(image.at(20, 40), (Rgba8{255, 128, 128, 255})) << "tangent +X";
    if (attribute == 2) {
      // The plane fills the viewport; u runs right, v up, w is +1.
      for (const auto [x, y] : {std::pair{4, 60}, std::pair{40, 10}, std::pair{63, 0}}) {
        const Rgba8 c = image.at(x, y);
        EXPECT_NEAR(c.r, channel((static_cast<float>(x) + 0.5f) / 64), 1) << x << "," << y;
        EXPECT_NEAR(c.g, channel(1 - (static_cast<float>(y) + 0.5f) / 64), 1) << x << "," << y;
        EXPECT_EQ(c.b, 255);
      }
    }
  }
  glUseProgram(0);
}

TEST_P(UploadTest, TexturesKeepTheirValuesFormatAndOrientation) {
  // Top row of the image (y = 0) white, the rest black: after upload the top row is v = 1.
  FloatImage img(8, 8, 1);
  for (int x = 0; x < 8; ++x) img.at(x, 0) = 1.0f;
  img.at(3, 5) = 0.25f;
  const Texture tex = uploadTexture(img, GL_R16);
  glBindTexture(GL_TEXTURE_2D, tex.id());
  GLint format = 0, levels_width = 0;
  glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_INTERNAL_FORMAT, &format);
  glGetTexLevelParameteriv(GL_TEXTURE_2D, 3, GL_TEXTURE_WIDTH, &levels_width);
  EXPECT_EQ(format, GL_R16);
  EXPECT_EQ(levels_width, 1) << "the mipmap chain reaches 1x1";
  std::vector<float> back(64);
  glGetTexImage(GL_TEXTURE_2D, 0, GL_RED, GL_FLOAT, back.data());  // row 0 = v = 0, the bottom
  for (int x = 0; x < 8; ++x) EXPECT_EQ(back[static_cast<std::size_t>(7 * 8 + x)], 1.0f);
  EXPECT_NEAR(back[static_cast<std::size_t>((7 - 5) * 8 + 3)], 0.25f, 1.0f / 65535);
  EXPECT_EQ(back[0], 0.0f);

  // Drawn across the screen, the picture stands upright: its top row at the top.
  const OffscreenTarget target({8, 8, 0}, caps_);
  const ShaderSource stages[] = {embeddedShaderSource("common/fullscreen_triangle.vert"),
                                 embeddedShaderSource("test/texture_probe.frag")};
  const Program program = buildProgram(stages);
  const VertexArray vao = createVertexArray();
  glUseProgram(program.id());
  glBindVertexArray(vao.id());
  glDrawArrays(GL_TRIANGLES, 0, 3);
  const Image shown = target.read();
  EXPECT_EQ(shown.at(2, 0).r, 255);
  EXPECT_EQ(shown.at(2, 1).r, 0);
  EXPECT_EQ(shown.at(3, 5).r, 64);
  glBindVertexArray(0);
  glUseProgram(0);

  const Texture rgba = uploadTexture(Image{1, 1, {10, 20, 30, 40}}, GL_RGBA8);
  glBindTexture(GL_TEXTURE_2D, rgba.id());
  std::uint8_t px[4] = {};
  glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, px);
  EXPECT_EQ(px[0], 10);
  EXPECT_EQ(px[3], 40);
  glBindTexture(GL_TEXTURE_2D, 0);
}

TEXBENCH_GL_TEST_SUITE(UploadTest);

}  // namespace texbench::testing
