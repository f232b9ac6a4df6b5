// technique.toml read by parseManifest (pure): what each key becomes in TechniqueInfo, and each
// refusal naming the file and line. The built-ins' manifests are read by the same function
// (test_techniques.cpp checks what they say).
#include <gtest/gtest.h>

#include "core/errors.hpp"
#include "techniques/manifest.hpp"

namespace texbench {
namespace {

std::string refusal(const std::string& text) {
  try {
    parseManifest(text, "dir/technique.toml");
  } catch (const UsageError& e) {
    return e.what();
  }
  return "(accepted)";
}

const std::string kMarch = R"(name = "mine"
description = "a march"
maps = ["albedo", "height"]
height_field = true
shadow = true
forms = ["uniform", "unrolled"]

[march]
steps = 12
binary_steps = 3
min_binary_steps = 0

[[param]]
name = "scale"
default = 0.05
min = 0.0
max = 0.5
uniform = "u_scale"
description = "depth"

[[pass]]
stages = ["common/surface.vert", "mine.frag"]
defines = { OCCLUSION = "1", LAYERS = "4" }
)";

TEST(Manifest, EveryKeyBecomesItsField) {
  const TechniqueInfo t = parseManifest(kMarch, "dir/technique.toml");
  EXPECT_EQ(t.name, "mine");
  EXPECT_EQ(t.order, 1000) << "a folder's technique comes after the built-ins";
  EXPECT_EQ(t.maps, kAlbedoMap | kHeightMap);
  EXPECT_TRUE(t.height_field);
  EXPECT_TRUE(t.has_shadow);
  EXPECT_EQ(t.forms, (std::vector<Form>{Form::uniform, Form::unrolled}));
  EXPECT_TRUE(t.steps.linear && t.steps.binary);
  EXPECT_EQ(t.steps.default_linear, 12);
  EXPECT_EQ(t.steps.default_binary, 3);
  EXPECT_EQ(t.steps.binary_min, 0);
  EXPECT_EQ(t.steps.max, 256);
  ASSERT_EQ(t.params.size(), 1u);
  EXPECT_EQ(t.params[0].uniform, "u_scale");
  ASSERT_EQ(t.passes.size(), 1u);
  ASSERT_EQ(t.passes[0].defines.size(), 2u);
  // A TOML table has no order: the defines come by name.
  EXPECT_EQ(t.passes[0].defines[0].name, "LAYERS");
  EXPECT_EQ(t.passes[0].defines[0].value, "4") << "a whole number is its digits";
  EXPECT_EQ(t.passes[0].defines[1].name, "OCCLUSION");
  // The march's loop defines reach the pass, and after them its own.
  TechniqueConfig c;
  c.form = Form::uniform;
  c.linear_steps = 12;
  c.params = {{"scale", 0.05}};
  const std::vector<PassPlan> plans = planPasses(t, c);
  ASSERT_EQ(plans.size(), 1u);
  EXPECT_EQ(plans[0].defines.front().name, "LOOP_UNIFORM_LINEAR");
  EXPECT_EQ(plans[0].defines.back().name, "OCCLUSION");
}

TEST(Manifest, EachRefusalNamesTheFileAndLine) {
  const auto replaced = [](const std::string& from, const std::string& to) {
    std::string s = kMarch;
    s.replace(s.find(from), from.size(), to);
    return s;
  };
  EXPECT_EQ(refusal(replaced("shadow = true", "shadwo = true")).rfind("dir/technique.toml:5: unknown key 'shadwo'", 0), 0u)
      << refusal(replaced("shadow = true", "shadwo = true"));
  EXPECT_NE(refusal(replaced("min = 0.0\nmax = 0.5\n", "")).find(":13: parameter 'scale' has no range"), std::string::npos);
  EXPECT_NE(refusal(replaced("steps = 12", "steps = 0")).find("steps 0 is outside 1..256"), std::string::npos);
  EXPECT_NE(refusal(replaced("\"uniform\", \"unrolled\"", "\"uniform\", \"loop\"")).find("'loop' is not one of forms"),
            std::string::npos);
  EXPECT_NE(refusal(replaced("name = \"mine\"", "name = \"Mine\"")).find("lower case"), std::string::npos);
  EXPECT_NE(refusal(replaced("name = \"scale\"", "name = \"steps\"")).find("is a config field"), std::string::npos);
  EXPECT_NE(refusal(replaced("uniform = \"u_scale\"", "uniform = \"u scale\"")).find("not a GLSL name"), std::string::npos);
  EXPECT_NE(refusal("name = \"x\"\ndescription = \"y\"\nforms = [\"uniform\"]\n").find("needs a [march]"),
            std::string::npos);
  EXPECT_NE(refusal("name = \"x\"\ndescription = \"y\"\nheight_field = true\n").find("named scale"), std::string::npos);
  EXPECT_NE(refusal("name = \"x\"\ndescription = \"y\"\n[[pass]]\nstages = [\"a.frag\"]\npatches = true\n")
                .find("needs = [\"tessellation\"]"),
            std::string::npos);
  EXPECT_NE(refusal("name = \"x\"\ndescription = \"y\"\nname = \"z\"\n").find("dir/technique.toml:3:"), std::string::npos)
      << "a TOML error keeps its line";
  EXPECT_NE(refusal("description = \"y\"\n").find("needs name"), std::string::npos);
  // Names texbench defines and sets itself: a define SHADOW would switch its code under shadow=off.
  EXPECT_NE(refusal(replaced("OCCLUSION = \"1\"", "SHADOW = \"1\"")).find("texbench defines itself"), std::string::npos);
  EXPECT_NE(refusal(replaced("OCCLUSION = \"1\"", "REPEAT_LINEAR = \"1\"")).find("texbench defines itself"),
            std::string::npos);
  EXPECT_NE(refusal(replaced("uniform = \"u_scale\"", "uniform = \"u_eye\"")).find("texbench sets itself"),
            std::string::npos);
}

// What only the folder's files can say: the stages' kinds, tessellation declared with its stages,
// the first line of a stage, the march's macros in every form.
TEST(Manifest, ChecksAgainstTheFolderFiles) {
  const auto check = [](const std::string& manifest, const std::string& frag) {
    auto files = std::make_shared<ShaderFiles>();
    files->label = "dir/";
    files->files.emplace("technique.toml", manifest);
    files->files.emplace("mine.frag", frag);
    files->files.emplace("mine.tese", "#version 400 core\nlayout(triangles) in;\nvoid main() {}\n");
    try {
      techniqueFromFiles(files);
    } catch (const UsageError& e) {
      return std::string(e.what());
    }
    return std::string("(accepted)");
  };
  const std::string head = "name = \"x\"\ndescription = \"y\"\n";
  const std::string frag = "#version 330 core\nout vec4 c;\nvoid main() { c = vec4(1.0); }\n";
  EXPECT_EQ(check(head + "[[pass]]\nstages = [\"common/surface.vert\", \"mine.frag\"]\n", frag), "(accepted)");
  EXPECT_NE(check(head + "[[pass]]\nstages = [\"common/surface.vert\", \"mine.frag\"]\n", "// first\n" + frag)
                .find("dir/mine.frag:1: a stage's first line must be its #version"),
            std::string::npos);
  EXPECT_NE(check(head + "[[pass]]\nstages = [\"common/surface.vert\", \"mine.tese\", \"mine.frag\"]\n", frag)
                .find("add patches = true"),
            std::string::npos);
  EXPECT_NE(check(head + "needs = [\"tessellation\"]\n[[pass]]\nstages = [\"common/surface.vert\", \"mine.tese\", "
                         "\"mine.frag\"]\npatches = true\n",
                  frag)
                .find("min_gl = \"4.0\""),
            std::string::npos);
  EXPECT_NE(check(head + "[[pass]]\nstages = [\"common/surface.vert\", \"nope.frag\"]\n", frag).find("no file 'nope.frag' in dir/"),
            std::string::npos);
  EXPECT_NE(check(head + "[march]\nsteps = 4\nforms = [\"uniform\"]\n[[pass]]\nstages = [\"common/surface.vert\", "
                         "\"mine.frag\"]\n",
                  frag)
                .find("unknown key 'forms' in [march]"),
            std::string::npos);
  EXPECT_NE(check("forms = [\"uniform\"]\n" + head + "[march]\nsteps = 4\n[[pass]]\nstages = [\"common/surface.vert\", "
                  "\"mine.frag\"]\n",
                  frag)
                .find("no stage writes its loop as REPEAT_LINEAR(body)"),
            std::string::npos);
}

}  // namespace
}  // namespace texbench
