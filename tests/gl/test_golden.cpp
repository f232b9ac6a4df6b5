// Every technique's default frame against its golden image (scripts/update-goldens), with
// max and mean thresholds; on failure the actual image and the difference are kept.
#include <gtest/gtest.h>

#include <filesystem>

#include "geometry/shapes.hpp"
#include "gl_fixture.hpp"
#include "render/render_once.hpp"
#include "support/image_compare.hpp"
#include "techniques/registry.hpp"
#include "textures/image_io.hpp"

namespace texbench::testing {

using GoldenTest = GlTest;

TEST_P(GoldenTest, EveryTechniqueMatchesItsGoldenImage) {
  if (caps_.renderer.find("llvmpipe") == std::string::npos) GTEST_SKIP() << "goldens are llvmpipe's images";
  const MeshData plane = generateShape(Shape::plane, 16);
  const HeightTexture bricks = generateProcedural(Procedural::bricks, 128);
  for (const TechniqueInfo& t : techniques()) {
    const std::string golden = std::string(TEXBENCH_GOLDEN_DIR) + "/" + std::string(t.name) + ".png";
    ASSERT_TRUE(std::filesystem::exists(golden)) << golden << ": run scripts/update-goldens";
    const Image actual =
        renderOnce(*context_, caps_, t, resolveTechnique(t, {}), plane, bricks, 45, {128, 128, 0}).image;
    const Image expected = readImage(golden);
    const ImageDiff d = compareImages(actual, expected);
    // Exact on the same Mesa; the margin absorbs rounding changes between Mesa releases.
    const bool ok = d.max <= 16 && d.mean <= 0.5;
    EXPECT_TRUE(ok) << t.name << ": max " << d.max << ", mean " << d.mean << "; actual "
                    << keepImage(actual, std::string(t.name) + ".actual") << ", difference "
                    << keepImage(differenceImage(actual, expected), std::string(t.name) + ".diff");
  }
}

TEXBENCH_GL_TEST_SUITE(GoldenTest);

// The GL ES path's oracle: on llvmpipe's GL ES 3.2 every technique's programs, written as GLSL
// ES 3.10 (3.20 tessellated), its textures uploaded as GL ES takes them, render the desktop
// golden image: as good as the same, at most 2 of 255 on a channel (measured over the quick
// suite at 512x512 against desktop GL: at most 1, on a few pixels of six techniques' frames).
TEST(GlesGolden, EveryTechniqueRendersItsDesktopGoldenImage) {
  ContextRequest request;
  request.backend = Backend::egl;
  request.api = GlApi::gles;
  request.debug = true;
  const std::unique_ptr<Context> context = createContext(request);
  const GlCapabilities caps = queryCapabilities(*context);
  ASSERT_TRUE(caps.gles);
  EXPECT_NE(caps.version.find("OpenGL ES"), std::string::npos) << caps.version;
  if (caps.renderer.find("llvmpipe") == std::string::npos) GTEST_SKIP() << "goldens are llvmpipe's images";
  const MeshData plane = generateShape(Shape::plane, 16);
  const HeightTexture bricks = generateProcedural(Procedural::bricks, 128);
  for (const TechniqueInfo& t : techniques()) {
    const Image actual = renderOnce(*context, caps, t, resolveTechnique(t, {}), plane, bricks, 45, {128, 128, 0}).image;
    const Image expected = readImage(std::string(TEXBENCH_GOLDEN_DIR) + "/" + std::string(t.name) + ".png");
    const ImageDiff d = compareImages(actual, expected);
    EXPECT_TRUE(d.comparable && d.max <= 2 && d.mean <= 0.01) << t.name << ": max " << d.max << ", mean " << d.mean;
  }
  context->check("GL ES goldens");
}

}  // namespace texbench::testing
