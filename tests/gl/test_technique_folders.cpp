// The example technique folder (examples/pom-layers) as the renderer sees it, through the
// catalog every command loads: its loop forms render one image, and with its layers spaced
// evenly (layer-power 1) it renders pom's image, the technique it was made from.
#include <gtest/gtest.h>

#include <map>

#include "gl_fixture.hpp"
#include "geometry/shapes.hpp"
#include "render/render_once.hpp"
#include "support/image_compare.hpp"
#include "techniques/registry.hpp"

namespace texbench::testing {
namespace {

class TechniqueFolderTest : public GlTest {
 protected:
  Image render(std::string_view name, TechniqueRequest r) {
    const TechniqueInfo& t = catalog_.find(name);
    return renderOnce(*context_, caps_, t, resolveTechnique(t, r), plane_, shapes_, 60, {96, 96, 0}).image;
  }
  TechniqueCatalog catalog_{{std::string(TEXBENCH_SOURCE_DIR) + "/examples/pom-layers"}};
  MeshData plane_ = generateShape(Shape::plane, 8);
  HeightTexture shapes_ = generateProcedural(Procedural::four_shapes, 128);
};

}  // namespace

TEST_P(TechniqueFolderTest, TheExamplesLoopFormsRenderTheSameImage) {
  for (const bool shadow : {false, true}) {
    std::map<Form, Image> images;
    for (const Form form : {Form::uniform, Form::constant, Form::unrolled}) {
      TechniqueRequest r;
      r.form = form;
      r.shadow = shadow;
      images[form] = render("pom-layers", r);
    }
    for (const Form form : {Form::constant, Form::unrolled}) {
      const ImageDiff d = compareImages(images[form], images[Form::uniform]);
      EXPECT_LE(d.max, 1) << formName(form) << (shadow ? " shadow" : "");
      EXPECT_LE(d.mean, 0.01) << formName(form) << (shadow ? " shadow" : "");
    }
  }
}

TEST_P(TechniqueFolderTest, EvenLayersArePomsAndUnevenOnesAreNot) {
  TechniqueRequest r;
  r.form = Form::uniform;
  const Image pom = render("pom", r);
  r.params = {{"layer-power", 1.0}};
  // pom accumulates its layers' UV, the example computes each from the depth: rounding apart.
  const ImageDiff even = compareImages(render("pom-layers", r), pom);
  EXPECT_LE(even.max, 2);
  EXPECT_LE(even.mean, 0.01);
  r.params = {{"layer-power", 2.0}};
  const ImageDiff uneven = compareImages(render("pom-layers", r), pom);
  EXPECT_GT(uneven.mean, 10 * even.mean + 0.001) << "the layer spacing reaches the image";
}

TEXBENCH_GL_TEST_SUITE(TechniqueFolderTest);

}  // namespace texbench::testing
