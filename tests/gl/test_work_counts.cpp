// Work per frame: the occlusion query's samples are the covered pixels, every pass of a
// multi-pass technique shades them again, and the shader invocation counters (where the driver
// has them) lie within what the draw can have asked for.
#include <gtest/gtest.h>

#include "geometry/shapes.hpp"
#include "gl_fixture.hpp"
#include "render/render_once.hpp"
#include "support/image_compare.hpp"
#include "techniques/registry.hpp"

namespace texbench::testing {
namespace {

constexpr int kFrame = 128;

std::int64_t coveredPixels(const Image& img) {
  std::int64_t n = 0;
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x) {
      const Rgba8 c = img.at(x, y);
      n += c.r == kBackground.r && c.g == kBackground.g && c.b == kBackground.b ? 0 : 1;
    }
  return n;
}

}  // namespace

class WorkCountTest : public GlTest {
 protected:
  const HeightTexture tex_ = generateProcedural(Procedural::bricks, 64);

  RenderResult render(const std::string& technique, const MeshData& mesh, TechniqueRequest r = {},
                      double view = 30) {
    const TechniqueInfo& t = findTechnique(technique);
    return renderOnce(*context_, caps_, t, resolveTechnique(t, r), mesh, tex_, view, {kFrame, kFrame, 0});
  }
};

TEST_P(WorkCountTest, SamplesPassedAreTheCoveredPixelsOfOneLayerAndMoreWithOverdraw) {
  const RenderResult plane = render("phong", generateShape(Shape::plane, 8));
  const std::int64_t covered = coveredPixels(plane.image);
  ASSERT_GT(covered, kFrame * kFrame / 10);
  EXPECT_EQ(plane.work.samples_passed, covered);
  EXPECT_EQ(plane.work.source, caps_.pipeline_statistics ? "pipeline-statistics" : "occlusion");
  // A fragment shader runs at least once for every covered pixel.
  EXPECT_GE(plane.work.fragments, covered);
  // Nothing is culled: a sphere's far side passes the depth test where it is drawn before the
  // near side, so the samples count overdraw, up to both sides of it.
  const RenderResult sphere = render("phong", generateShape(Shape::sphere, 32));
  EXPECT_GT(sphere.work.samples_passed, coveredPixels(sphere.image));
  EXPECT_LE(sphere.work.samples_passed, 2 * coveredPixels(sphere.image));
}

TEST_P(WorkCountTest, EveryPassOfMultiPassEmbossShadesThePixelsAgain) {
  const MeshData plane = generateShape(Shape::plane, 8);
  TechniqueRequest r;
  r.form = Form::one_pass;
  const RenderResult one = render("emboss", plane, r);
  r.form = Form::multi_pass;
  const RenderResult multi = render("emboss", plane, r);
  const TechniqueConfig c = resolveTechnique(findTechnique("emboss"), r);
  const auto passes = static_cast<std::int64_t>(planPasses(findTechnique("emboss"), c).size());
  ASSERT_GT(passes, 1);
  EXPECT_EQ(multi.work.samples_passed, passes * one.work.samples_passed);
}

TEST_P(WorkCountTest, VertexAndTessellationCountersLieWithinTheDraw) {
  if (!caps_.pipeline_statistics) GTEST_SKIP() << "no GL_ARB_pipeline_statistics_query on " << caps_.renderer;
  const MeshData torus = generateShape(Shape::torus, 16);
  const RenderResult r = render("phong", torus);
  // At least every vertex once, at most once per index (no post-transform cache at all).
  EXPECT_GE(r.work.vertices_shaded, static_cast<std::int64_t>(torus.vertices.size()));
  EXPECT_LE(r.work.vertices_shaded, static_cast<std::int64_t>(torus.indices.size()));
  EXPECT_EQ(r.work.tess_evaluations, -1) << "phong has no tessellation stage";
  if (!caps_.tessellation_shaders) return;
  const RenderResult t = render("tess-displacement", generateShape(Shape::plane, 8));
  EXPECT_GT(t.work.tess_evaluations,
            static_cast<std::int64_t>(generateShape(Shape::plane, 8).vertices.size()));
}

TEXBENCH_GL_TEST_SUITE(WorkCountTest);

}  // namespace texbench::testing
