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

}  // namespace texbench::testing
