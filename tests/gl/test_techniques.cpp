// Rendering oracles for the techniques, on llvmpipe through both backends.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <map>

#include "geometry/shapes.hpp"
#include "gl_fixture.hpp"
#include "render/render_once.hpp"
#include "support/image_compare.hpp"
#include "techniques/registry.hpp"

namespace texbench::testing {
namespace {

constexpr int kSize = 96;

HeightTexture flat(float h, Rgba8 albedo = {180, 90, 60, 255}) {
  HeightTexture t{FloatImage(64, 64, 1), Image::blank(64, 64)};
  std::fill(t.height.data.begin(), t.height.data.end(), h);
  for (std::size_t i = 0; i < t.albedo.rgba.size(); i += 4) {
    t.albedo.rgba[i] = albedo.r;
    t.albedo.rgba[i + 1] = albedo.g;
    t.albedo.rgba[i + 2] = albedo.b;
    t.albedo.rgba[i + 3] = 255;
  }
  return t;
}

class TechniqueTest : public GlTest {
 protected:
  Image render(std::string_view name, TechniqueRequest request, const HeightTexture& texture,
               double view = 45, const MeshData* mesh = nullptr, int size = kSize) {
    const TechniqueInfo& t = findTechnique(name);
    const TechniqueConfig c = resolveTechnique(t, request);
    const MeshData& m = mesh ? *mesh : plane_;
    return renderOnce(*context_, caps_, t, c, m, texture, view, {size, size, 0}).image;
  }
  // Compares, keeping both images and their difference when over the thresholds.
  ImageDiff expectClose(const Image& a, const Image& b, int max, double mean, const std::string& what) {
    const ImageDiff d = compareImages(a, b);
    EXPECT_LE(d.max, max) << what;
    EXPECT_LE(d.mean, mean) << what;
    if (d.max > max || d.mean > mean) {
      ADD_FAILURE() << what << ": kept " << keepImage(a, what + ".a") << ", " << keepImage(b, what + ".b")
                    << ", " << keepImage(differenceImage(a, b), what + ".diff");
    }
    return d;
  }
  static TechniqueRequest withScale(double s) {
    TechniqueRequest r;
    r.params = {{"scale", s}};
    return r;
  }

  MeshData plane_ = generateShape(Shape::plane, 8);
  HeightTexture shapes_ = generateProcedural(Procedural::four_shapes, 128);
};

}  // namespace

TEST_P(TechniqueTest, EveryProgramOfEveryFormBuildsAndDraws) {
  const HeightTexture tex = generateProcedural(Procedural::bricks, 32);
  for (const TechniqueInfo& t : techniques()) {
    for (TechniqueRequest r : everyVariant(t)) {
      if (t.steps.linear) r.linear_steps = 4;
      const Image img = render(t.name, r, tex, 30, nullptr, 16);
      EXPECT_EQ(img.width, 16) << t.name << " " << formName(*r.form) << (*r.shadow ? " shadow" : "");
    }
  }
}

TEST_P(TechniqueTest, NormalMappingWithAFlatNormalMapEqualsTexture) {
  const HeightTexture tex = flat(0.5f);
  // The flat map encodes (128, 128, 255): a normal 0.002 off the plain one. Within 2 levels.
  expectClose(render("normal", {}, tex), render("texture", {}, tex), 2, 0.5, "normal-vs-texture");
}

TEST_P(TechniqueTest, ParallaxWithZeroScaleEqualsTexture) {
  const HeightTexture tex = generateProcedural(Procedural::bricks, 64);
  const Image plain = render("texture", {}, tex);
  expectClose(render("parallax", withScale(0), tex), plain, 2, 0.5, "parallax-vs-texture");
  expectClose(render("parallax-limited", withScale(0), tex), plain, 2, 0.5, "parallax-limited-vs-texture");
}

TEST_P(TechniqueTest, PhongEqualsTextureOfItsOwnMaterialColour) {
  // u_material is (0.75, 0.72, 0.68): 191.25, 183.6, 173.4 in 8 bits.
  expectClose(render("phong", {}, flat(0.5f)), render("texture", {}, flat(0.5f, {191, 184, 173, 255})), 2,
              0.5, "phong-vs-texture");
}

TEST_P(TechniqueTest, SobelEqualsBumpWhereTheHeightVariesAlongOneAxis) {
  // Sobel's kernel is bump's central difference smoothed 1-2-1 across the other axis, and
  // smoothing a field constant along that axis changes nothing: on waves along u (periodic, so
  // the repeat at the border is seamless) the two gradients are the same numbers and so are
  // the frames. On the bricks, with corners, the smoothing shows but the shading stays close.
  HeightTexture waves = flat(0.0f);
  const int n = waves.height.width;
  for (int y = 0; y < n; ++y)
    for (int x = 0; x < n; ++x)
      waves.height.at(x, y, 0) = 0.5f + 0.4f * std::sin(6.2831853f * 3.0f * static_cast<float>(x) / static_cast<float>(n));
  expectClose(render("sobel", withScale(0.1), waves), render("bump", withScale(0.1), waves), 1, 0.05,
              "sobel-vs-bump-waves");
  const HeightTexture bricks = generateProcedural(Procedural::bricks, 64);
  const ImageDiff d = compareImages(render("sobel", {}, bricks), render("bump", {}, bricks));
  EXPECT_GT(d.psnr, 25.0) << "sobel and bump should shade the same bricks";
  EXPECT_GT(d.max, 0) << "at the bricks' corners the Sobel kernel smooths: the frames should differ there";
}

TEST_P(TechniqueTest, BumpMatchesNormalMappingWithTheDerivedMap) {
  // The same central differences, once per pixel and once per texel in 8 bits.
  const HeightTexture tex = generateProcedural(Procedural::four_shapes, 64);
  const ImageDiff d =
      expectClose(render("bump", {}, tex), render("normal", {}, tex), 40, 2.0, "bump-vs-normal");
  EXPECT_GT(d.psnr, 30.0);
}

TEST_P(TechniqueTest, EveryLoopFormRendersTheSameImage) {
  for (const TechniqueInfo& t : techniques()) {
    if (!t.hasLoopForms()) continue;
    const std::string name(t.name);
    for (const bool shadow : {false, true}) {
      if (shadow && !t.has_shadow) continue;
      std::map<Form, Image> images;
      for (const Form form : {Form::uniform, Form::constant, Form::unrolled}) {
        TechniqueRequest r;
        r.form = form;
        r.shadow = shadow;
        images[form] = render(name, r, shapes_, 60);
      }
      const std::string what = name + (shadow ? "-shadow" : "");
      expectClose(images[Form::constant], images[Form::uniform], 1, 0.01, what + "-const-vs-uniform");
      expectClose(images[Form::unrolled], images[Form::uniform], 1, 0.01, what + "-unrolled-vs-uniform");
    }
  }
}

TEST_P(TechniqueTest, EmbossMultiPassEqualsOnePass) {
  // The passes blend in the 8-bit framebuffer, the single pass in floats: a few levels apart.
  const HeightTexture tex = generateProcedural(Procedural::four_shapes, 64);
  TechniqueRequest one, multi;
  one.form = Form::one_pass;
  multi.form = Form::multi_pass;
  expectClose(render("emboss", multi, tex), render("emboss", one, tex), 4, 1.0, "emboss-multi-vs-one");
}

TEST_P(TechniqueTest, FrameNIsFrameOne) {
  const Image a = render("relief", {}, shapes_);
  const Image b = render("relief", {}, shapes_);
  EXPECT_EQ(a.rgba, b.rgba);
}

TEST_P(TechniqueTest, RayMarchersConvergeToOneAnotherAtHighStepCounts) {
  const auto marched = [&](const char* name, int linear, int binary) {
    TechniqueRequest r;
    r.linear_steps = linear;
    if (binary > 0) r.binary_steps = binary;
    return render(name, r, shapes_, 45);
  };
  const Image relief = marched("relief", 256, 8);
  const ImageDiff pom = compareImages(marched("pom", 256, 0), relief);
  const ImageDiff steep = compareImages(marched("steep", 256, 0), relief);
  const ImageDiff cone = compareImages(marched("cone", 64, 8), relief);
  std::printf(
      "[ psnr ] against relief 256+8 at 45 degrees: pom 256 %.1f dB, steep 256 %.1f dB, cone 64+8 %.1f dB\n",
      pom.psnr, steep.psnr, cone.psnr);
  EXPECT_GT(pom.psnr, 50.0) << "pom vs relief";
  EXPECT_GT(steep.psnr, 45.0) << "steep vs relief";
  EXPECT_GT(cone.psnr, 45.0) << "cone vs relief";
  // And few steps are measurably worse than many (the comparison can tell).
  EXPECT_LT(compareImages(marched("steep", 4, 0), relief).psnr, steep.psnr);
}

TEST_P(TechniqueTest, HeadOnRayMarchingConvergesToTrueDisplacement) {
  // One vertex per texel: the displaced plane is the height field itself.
  const MeshData dense = generateShape(Shape::plane, 128);
  TechniqueRequest many;
  many.linear_steps = 256;
  many.binary_steps = 8;
  const Image relief = render("relief", many, shapes_, 0, &dense);
  const Image geometry = render("displacement", {}, shapes_, 0, &dense);
  // Only where both show the surface: displacement moves the silhouette, relief cannot.
  const ImageDiff d = compareImages(relief, geometry, true);
  std::printf("[ psnr ] relief 256+8 against displacement at one vertex per texel, head-on: %.1f dB\n",
              d.psnr);
  EXPECT_GT(d.psnr, 40.0) << "relief vs displacement, max " << d.max << " mean " << d.mean;
  TechniqueRequest few;
  few.linear_steps = 2;
  few.binary_steps = 1;
  EXPECT_LT(compareImages(render("relief", few, shapes_, 0, &dense), geometry, true).psnr, d.psnr);
}

TEST_P(TechniqueTest, TessellationPastADrawsVertexLimitMatchesDisplacementAtItsDensity) {
  // 512 patches at level 32 tessellate into 418,304 vertices, six times what Mesa's draw module
  // numbers in one draw (render/patch_draws.hpp): drawn at once on llvmpipe, the surface tore
  // into strips of the clear colour (17.8 dB against the geometry at 256x256, where drawn 15
  // patches at a time it is 42 dB). The same density as a grid: a tess-16 plane's every edge
  // cut 32 times is a tess-512 plane.
  if (!caps_.tessellation_shaders) GTEST_SKIP() << "no tessellation on " << caps_.renderer;
  const MeshData coarse = generateShape(Shape::plane, 16);
  const MeshData fine = generateShape(Shape::plane, 512);
  TechniqueRequest level;
  level.params = {{"level", 32.0}};
  const Image tess = render("tess-displacement", level, shapes_, 75, &coarse, 128);
  const Image geometry = render("displacement", {}, shapes_, 75, &fine, 128);
  const ImageDiff d = compareImages(tess, geometry);
  std::printf("[ psnr ] tess-displacement at level 32 on 512 patches against displacement at tess 512: %.1f dB\n",
              d.psnr);
  EXPECT_GT(d.psnr, 35.0) << "kept " << keepImage(tess, "tess-level-32") << ", "
                          << keepImage(geometry, "displacement-512");
}

TEST_P(TechniqueTest, PhongTessellationCurvesASpheresPatchesAndLeavesThePlaneAsItIs) {
  // tess-displacement's patches are a coarse mesh's triangles: flat (curve 0), the tess-16
  // sphere stays a polyhedron however high the level; curved towards the vertex normals (0.75,
  // Boubekeur and Alexa's), its silhouette and relief land nearer the sphere's own dense mesh,
  // displaced (at 512x512, 45 degrees, level 16 against the geometry: 22.5 dB flat, 25.4 curved).
  if (!caps_.tessellation_shaders) GTEST_SKIP() << "no tessellation on " << caps_.renderer;
  const MeshData coarse = generateShape(Shape::sphere, 16);
  const MeshData dense = generateShape(Shape::sphere, 256);
  auto tess = [&](const MeshData& m, double curve) {
    TechniqueRequest r;
    r.params = {{"level", 16.0}, {"curve", curve}};
    return render("tess-displacement", r, shapes_, 45, &m, 128);
  };
  const Image geometry = render("displacement", {}, shapes_, 45, &dense, 128);
  const double flat = compareImages(tess(coarse, 0.0), geometry).psnr;
  const double curved = compareImages(tess(coarse, 0.75), geometry).psnr;
  std::printf("[ psnr ] tess-displacement on the tess-16 sphere, level 16, against displacement at tess 256: "
              "flat %.1f dB, curved %.1f dB\n", flat, curved);
  EXPECT_GT(curved, flat + 1.5);
  // On the plane every corner's tangent plane is the plane: the curve moves nothing.
  const MeshData plane = generateShape(Shape::plane, 16);
  expectClose(tess(plane, 0.0), tess(plane, 0.75), 2, 0.05, "tess-displacement-plane-curve");
}

TEXBENCH_GL_TEST_SUITE(TechniqueTest);

}  // namespace texbench::testing
