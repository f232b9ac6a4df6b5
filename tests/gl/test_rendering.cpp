#include <gtest/gtest.h>

#include "core/errors.hpp"
#include "gl/gl.hpp"
#include "gl/offscreen_target.hpp"
#include "gl/program.hpp"
#include "gl_fixture.hpp"

namespace texbench::testing {
namespace {

constexpr Rgba8 kClear{10, 20, 30, 255};
constexpr Rgba8 kInk{255, 128, 0, 255};

void clearTo(Rgba8 c) {
  glClearColor(c.r / 255.0f, c.g / 255.0f, c.b / 255.0f, c.a / 255.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
}

// The test triangle: clip-space corners (-0.5,-0.5) (0.5,-0.5) (0,0.5), apex at the top.
void drawTriangle() {
  const ShaderSource stages[] = {embeddedShaderSource("test/solid_triangle.vert"),
                                 embeddedShaderSource("test/solid_color.frag")};
  const Program program = buildProgram(stages);
  const VertexArray vao = createVertexArray();
  glUseProgram(program.id());
  glUniform4f(glGetUniformLocation(program.id(), "u_color"), kInk.r / 255.0f, kInk.g / 255.0f,
              kInk.b / 255.0f, kInk.a / 255.0f);
  glBindVertexArray(vao.id());
  glDrawArrays(GL_TRIANGLES, 0, 3);
  glBindVertexArray(0);
  glUseProgram(0);
}

}  // namespace

using RenderingTest = GlTest;

TEST_P(RenderingTest, ClearReadsBackTheExactBytesAtAnOddSize) {
  // 37x23: odd widths catch row-stride mistakes, unequal sides catch a transposed flip.
  const OffscreenTarget target({37, 23, 0}, caps_);
  const Rgba8 colour{51, 102, 153, 204};  // k/255 values, exact in 8 bits
  clearTo(colour);
  const Image image = target.read();
  ASSERT_EQ(image.width, 37);
  ASSERT_EQ(image.height, 23);
  ASSERT_EQ(image.rgba.size(), 37u * 23u * 4u);
  int wrong = 0;
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x) wrong += image.at(x, y) == colour ? 0 : 1;
  EXPECT_EQ(wrong, 0) << "image kept at " << keepImage(image, "actual");
}

TEST_P(RenderingTest, TriangleCoversKnownPixelsTopRowFirst) {
  const OffscreenTarget target({64, 64, 0}, caps_);
  clearTo(kClear);
  drawTriangle();
  const Image image = target.read();
  // Image rows run top to bottom; the triangle spans GL rows 16..48 with its apex up.
  struct Probe {
    int x = 0, y = 0;
    Rgba8 want;
    const char* why = "";
  };
  const Probe probes[] = {
      {32, 37, kInk, "centroid"},
      {20, 45, kInk, "near the bottom-left corner"},
      {32, 20, kInk, "just below the apex"},
      {20, 20, kClear, "beside the apex (would be ink if rows were not flipped)"},
      {32, 52, kClear, "below the base"},
      {5, 5, kClear, "top-left corner"},
      {60, 60, kClear, "bottom-right corner"},
  };
  bool ok = true;
  for (const Probe& p : probes) {
    const Rgba8 got = image.at(p.x, p.y);
    EXPECT_EQ(got, p.want) << p.why << " at (" << p.x << "," << p.y << ") read " << int(got.r) << ","
                           << int(got.g) << "," << int(got.b) << "," << int(got.a);
    ok = ok && got == p.want;
  }
  if (!ok) ADD_FAILURE() << "image kept at " << keepImage(image, "actual");
}

TEST_P(RenderingTest, MultisampledTargetResolvesOnRead) {
  ASSERT_GE(caps_.max_samples, 4);
  const OffscreenTarget target({64, 64, 4}, caps_);
  clearTo(kClear);
  drawTriangle();
  const Image image = target.read();
  EXPECT_EQ(image.at(32, 37), kInk);
  EXPECT_EQ(image.at(5, 5), kClear);
  // Along the slanted edge some pixel is partly covered: a blend, neither colour.
  int blended = 0;
  for (int x = 0; x < 64; ++x) {
    const Rgba8 c = image.at(x, 30);
    if (!(c == kInk) && !(c == kClear)) ++blended;
  }
  EXPECT_GT(blended, 0) << "image kept at " << keepImage(image, "actual");
}

TEST_P(RenderingTest, SizesAndSamplesBeyondTheDriverAreUsageErrors) {
  EXPECT_THROW(OffscreenTarget({0, 64, 0}, caps_), UsageError);
  EXPECT_THROW(OffscreenTarget({caps_.max_renderbuffer_size + 1, 8, 0}, caps_), UsageError);
  EXPECT_THROW(OffscreenTarget({8, 8, caps_.max_samples + 1}, caps_), UsageError);
}

TEXBENCH_GL_TEST_SUITE(RenderingTest);

}  // namespace texbench::testing
