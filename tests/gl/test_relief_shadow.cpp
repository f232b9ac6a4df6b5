// Relief mapping's self-shadow against a CPU ray march along the light, texel by texel.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>
#include <cstdio>

#include <glm/gtc/matrix_transform.hpp>

#include "geometry/shapes.hpp"
#include "gl_fixture.hpp"
#include "support/plane_rays.hpp"
#include "render/camera.hpp"
#include "render/render_once.hpp"
#include "techniques/registry.hpp"

namespace texbench::testing {
namespace {

constexpr int kMap = 32;
constexpr int kFrame = 256;
constexpr double kScale = 0.25;  // deep enough for shadows several texels long
constexpr double kMargin = 0.05;  // relief.frag: a hit this far above the point occludes it

// The same test relief.frag makes, finely: from where the light ray enters the relief, the
// first depth at which it is inside; occluded when that is well above the point.
bool occluded(const FloatImage& h, double u, double v, const glm::dvec3& L) {
  const double d = depthAt(h, u, v);
  const glm::dvec2 per_depth = -kScale * glm::dvec2(L.x, L.y) / L.z;
  const glm::dvec2 entry = glm::dvec2(u, v) - per_depth * d;
  for (int i = 1; i <= 2048; ++i) {
    const double z = static_cast<double>(i) / 2048.0;
    const glm::dvec2 p = entry + per_depth * z;
    if (z >= depthAt(h, p.x, p.y)) return z < d - kMargin;
  }
  return false;
}

// The first point of the relief a view ray (per_depth: UV per unit of depth) meets from uv0.
glm::dvec2 traceView(const FloatImage& h, glm::dvec2 uv0, glm::dvec2 per_depth) {
  for (int i = 0; i <= 2048; ++i) {
    const double z = static_cast<double>(i) / 2048.0;
    const glm::dvec2 p = uv0 + per_depth * z;
    if (z >= depthAt(h, p.x, p.y)) return p;
  }
  return uv0 + per_depth;
}

// The CPU verdict on a grid of kGrid x kGrid UV points, looked up by nearest point.
constexpr int kGrid = 256;
struct OcclusionGrid {
  std::vector<bool> cells;
  OcclusionGrid(const FloatImage& h, const glm::dvec3& L) : cells(static_cast<std::size_t>(kGrid * kGrid)) {
    for (int j = 0; j < kGrid; ++j)
      for (int i = 0; i < kGrid; ++i)
        cells[static_cast<std::size_t>(j * kGrid + i)] = occluded(h, (i + 0.5) / kGrid, (j + 0.5) / kGrid, L);
  }
  bool at(double u, double v) const {
    const int i = std::clamp(static_cast<int>(u * kGrid), 0, kGrid - 1), j = std::clamp(static_cast<int>(v * kGrid), 0, kGrid - 1);
    return cells[static_cast<std::size_t>(j * kGrid + i)];
  }
};

int luminance(const Image& img, int x, int y) {
  const Rgba8 c = img.at(x, y);
  return (c.r * 2 + c.g * 5 + c.b) / 8;
}

}  // namespace

using ReliefShadowTest = GlTest;

TEST_P(ReliefShadowTest, DarkensExactlyTheTexelsACpuMarchFindsOccluded) {
  const HeightTexture tex = generateProcedural(Procedural::four_shapes, kMap);
  const MeshData plane = generateShape(Shape::plane, 8);
  const TechniqueInfo& relief = findTechnique("relief");
  TechniqueRequest r;
  r.linear_steps = 256;
  r.binary_steps = 8;
  r.params = {{"scale", kScale}};
  r.shadow = false;
  const Image lit = renderOnce(*context_, caps_, relief, resolveTechnique(relief, r), plane, tex, 0, {kFrame, kFrame, 0}).image;
  r.shadow = true;
  const Image shadowed = renderOnce(*context_, caps_, relief, resolveTechnique(relief, r), plane, tex, 0, {kFrame, kFrame, 0}).image;

  // The tangent frame of the plane is (+X, -Z, +Y): the light in tangent space.
  const ViewSetup view = makeView(0, kFrame, kFrame);
  const glm::dvec3 L = tangentLight(view);
  const OcclusionGrid grid(tex.height, L);
  int agree = 0, judged = 0, dark = 0;
  for (int y = 0; y < kFrame; ++y) {
    for (int x = 0; x < kFrame; ++x) {
      // Where the pixel's view ray meets the relief: the point relief mapping shades.
      const PixelRay ray = pixelRay(view, x, y, kFrame);
      const glm::dvec2 uv = traceView(tex.height, ray.uv, -kScale * glm::dvec2(ray.V.x, ray.V.y) / ray.V.z);
      if (uv.x < 0.02 || uv.x > 0.98 || uv.y < 0.02 || uv.y > 0.98) continue;
      // Judge only where the verdict holds for a neighbourhood of half a texel: the pixel's
      // found point lies a little off its own UV (perspective), and edges are a matter of sampling.
      const double r_uv = 0.5 / kMap;
      const bool centre = grid.at(uv.x, uv.y);
      bool uniform = true;
      for (const auto [dx, dy] : {std::pair{1, 0}, std::pair{-1, 0}, std::pair{0, 1}, std::pair{0, -1}})
        uniform = uniform && grid.at(uv.x + dx * r_uv, uv.y + dy * r_uv) == centre;
      if (!uniform || luminance(lit, x, y) < 40) continue;  // facing away: a shadow would not show
      const bool darkened = luminance(shadowed, x, y) < luminance(lit, x, y) - 6;
      ++judged;
      dark += centre ? 1 : 0;
      agree += darkened == centre ? 1 : 0;
    }
  }
  std::printf("[ shadow ] %d of %d judged pixels agree with the CPU march (%d occluded)\n", agree, judged, dark);
  ASSERT_GT(judged, kFrame * kFrame / 4);
  EXPECT_GT(dark, judged / 50) << "the light should leave some shadow to judge";
  EXPECT_GE(agree, judged * 995 / 1000);
}

TEXBENCH_GL_TEST_SUITE(ReliefShadowTest);

}  // namespace texbench::testing
