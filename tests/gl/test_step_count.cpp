// --count-steps against a CPU march over the same height field and rays: per pixel, the steps
// steep parallax's layers, relief's linear search and the hard shadow march take, and the same
// counts in every loop form.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "geometry/shapes.hpp"
#include "gl_fixture.hpp"
#include "render/camera.hpp"
#include "render/render_once.hpp"
#include "support/plane_rays.hpp"
#include "techniques/registry.hpp"

namespace texbench::testing {
namespace {

constexpr int kMap = 64;
constexpr int kFrame = 192;
constexpr double kView = 50;
constexpr double kScale = 0.1;
constexpr int kSteps = 24;

// Steep parallax's view march (steep.frag's viewStep), scalar: the layers that moved the ray,
// and where it stopped.
struct ViewMarchCpu {
  int steps = 0;
  glm::dvec2 uv;
  double surface = 0;  // the height field's depth where it stopped
};
ViewMarchCpu marchLayers(const FloatImage& h, const PixelRay& ray) {
  const double layer = 1.0 / kSteps;
  const glm::dvec2 step = -kScale * glm::dvec2(ray.V.x, ray.V.y) / ray.V.z * layer;
  ViewMarchCpu m{0, ray.uv, depthAt(h, ray.uv.x, ray.uv.y)};
  double depth = 0;
  for (int i = 0; i < kSteps && depth < m.surface; ++i) {
    m.uv += step;
    depth += layer;
    m.surface = depthAt(h, m.uv.x, m.uv.y);
    ++m.steps;
  }
  return m;
}

// Relief's linear search (relief.frag), scalar: steps until the first depth inside, all of them
// when none is.
int linearSearchSteps(const FloatImage& h, const PixelRay& ray) {
  const glm::dvec2 per_depth = -kScale * glm::dvec2(ray.V.x, ray.V.y) / ray.V.z;
  for (int k = 1; k <= kSteps; ++k) {
    const double z = static_cast<double>(k) / kSteps;
    const glm::dvec2 p = ray.uv + per_depth * z;
    if (z >= depthAt(h, p.x, p.y)) return k;
  }
  return kSteps;
}

// The hard shadow march (light_march.glsl), scalar: from the found point up the light ray,
// stopping at the first sample above it.
int hardShadowSteps(const FloatImage& h, glm::dvec2 uv, double depth, const glm::dvec3& L) {
  if (L.z <= 0) return 0;
  const double step_depth = depth / kSteps;
  const glm::dvec2 step = kScale * glm::dvec2(L.x, L.y) / L.z * step_depth;
  for (int i = 0; i < kSteps; ++i) {
    uv += step;
    depth -= step_depth;
    if (depthAt(h, uv.x, uv.y) < depth - 1e-3) return i + 1;
  }
  return kSteps;
}

struct Agreement {
  int pixels = 0, exact = 0;
  double gpu_sum = 0, cpu_sum = 0;
  void add(double gpu, int cpu) {
    ++pixels;
    exact += static_cast<int>(gpu) == cpu ? 1 : 0;
    gpu_sum += gpu;
    cpu_sum += cpu;
  }
  void expectClose(const char* what) const {
    std::printf("[ steps ] %s: %d of %d pixels exact; mean %.3f GPU, %.3f CPU\n", what, exact, pixels,
                gpu_sum / pixels, cpu_sum / pixels);
    ASSERT_GT(pixels, kFrame * kFrame / 4) << what;
    // Where the ray meets the surface within the R16 texture's rounding of a sample, the two
    // may step once more or less; nowhere else.
    EXPECT_GE(exact, pixels * 97 / 100) << what;
    EXPECT_NEAR(gpu_sum / pixels, cpu_sum / pixels, 0.01 * cpu_sum / pixels + 0.02) << what;
  }
};

}  // namespace

class StepCountTest : public GlTest {
 protected:
  const HeightTexture tex_ = generateProcedural(Procedural::four_shapes, kMap);
  const MeshData plane_ = generateShape(Shape::plane, 8);
  const ViewSetup view_ = makeView(kView, kFrame, kFrame);

  StepCountFrame counts(const std::string& technique, TechniqueRequest r) {
    const TechniqueInfo& t = findTechnique(technique);
    r.params = {{"scale", kScale}};
    return renderOnce(*context_, caps_, t, resolveTechnique(t, r), plane_, tex_, kView, {kFrame, kFrame, 0},
                      1, true)
        .step_frame;
  }
  static float at(const StepCountFrame& f, int x, int y, int channel) {
    return f.rgba[(static_cast<std::size_t>(y) * kFrame + static_cast<std::size_t>(x)) * 4 +
                  static_cast<std::size_t>(channel)];
  }
};

TEST_P(StepCountTest, SteepLayersAndItsHardShadowMatchACpuMarch) {
  TechniqueRequest r;
  r.linear_steps = kSteps;
  r.shadow = true;
  const StepCountFrame f = counts("steep", r);
  const glm::dvec3 L = tangentLight(view_);
  Agreement view, shadow;
  for (int y = 0; y < kFrame; ++y) {
    for (int x = 0; x < kFrame; ++x) {
      if (at(f, x, y, 3) < 0.5f) continue;  // not covered
      const ViewMarchCpu m = marchLayers(tex_.height, pixelRay(view_, x, y, kFrame));
      view.add(at(f, x, y, 0), m.steps);
      // Only where the view march agrees does the shadow march start from the same point.
      if (static_cast<int>(at(f, x, y, 0)) == m.steps)
        shadow.add(at(f, x, y, 2), hardShadowSteps(tex_.height, m.uv, m.surface, L));
      EXPECT_EQ(at(f, x, y, 1), 0.0f) << "steep has no binary search";
    }
  }
  view.expectClose("steep view march");
  shadow.expectClose("steep hard shadow");
  EXPECT_LT(view.cpu_sum / view.pixels, kSteps * 0.9) << "the height field should stop some rays early";
}

TEST_P(StepCountTest, ReliefLinearSearchMatchesACpuMarchAndBinaryStepsAreAllCounted) {
  TechniqueRequest r;
  r.linear_steps = kSteps;
  r.binary_steps = 5;
  const StepCountFrame f = counts("relief", r);
  Agreement linear;
  for (int y = 0; y < kFrame; ++y) {
    for (int x = 0; x < kFrame; ++x) {
      if (at(f, x, y, 3) < 0.5f) continue;
      linear.add(at(f, x, y, 0), linearSearchSteps(tex_.height, pixelRay(view_, x, y, kFrame)));
      ASSERT_EQ(at(f, x, y, 1), 5.0f) << "every binary step halves the interval";
      ASSERT_EQ(at(f, x, y, 2), 0.0f) << "no shadow asked for";
    }
  }
  linear.expectClose("relief linear search");
}

TEST_P(StepCountTest, EveryLoopFormCountsTheSameStepsOnEveryPixel) {
  for (const TechniqueInfo& t : techniques()) {
    if (!t.hasLoopForms()) continue;
    const std::string name(t.name);
    TechniqueRequest r;
    r.linear_steps = 20;
    if (t.steps.binary) r.binary_steps = 4;
    r.shadow = t.has_shadow;
    r.form = Form::unrolled;
    const StepCountFrame unrolled = counts(name, r);
    double total = 0;
    for (std::size_t i = 0; i < unrolled.rgba.size(); i += 4) total += unrolled.rgba[i];
    EXPECT_GT(total, 0) << name << ": the march should take steps";
    for (const Form form : {Form::constant, Form::uniform}) {
      r.form = form;
      EXPECT_TRUE(counts(name, r).rgba == unrolled.rgba) << name << " " << formName(form);
    }
  }
}

TEXBENCH_GL_TEST_SUITE(StepCountTest);

}  // namespace texbench::testing
