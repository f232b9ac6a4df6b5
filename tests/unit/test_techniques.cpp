#include <gtest/gtest.h>

#include <algorithm>
#include <functional>
#include <set>

#include "core/errors.hpp"
#include "core/parse.hpp"
#include "gl/shader_assembly.hpp"
#include "gl/shader_log.hpp"
#include "render/camera.hpp"
#include "render/technique_program.hpp"
#include "techniques/loop_defines.hpp"
#include "render/step_count.hpp"
#include "techniques/registry.hpp"
#include "support/usage_error.hpp"

namespace texbench {
namespace {

using testing::usageError;

std::string define(const std::vector<ShaderDefine>& d, const std::string& name) {
  for (const ShaderDefine& x : d)
    if (x.name == name) return x.value;
  return "<absent>";
}

}  // namespace

TEST(Registry, ListsEveryTechniqueOnceInItsOrder) {
  std::set<std::string_view> names;
  std::set<int> orders;
  int last = -1;
  for (const TechniqueInfo& t : techniques()) {
    EXPECT_TRUE(names.insert(t.name).second) << t.name;
    EXPECT_TRUE(orders.insert(t.order).second) << t.name << ": order " << t.order << " taken twice";
    EXPECT_GT(t.order, last) << t.name;
    last = t.order;
    EXPECT_FALSE(t.description.empty()) << t.name;
    ASSERT_FALSE(t.forms.empty()) << t.name;
    EXPECT_EQ(t.passes.empty(), t.name == "null") << t.name << ": only null draws nothing";
    EXPECT_TRUE(t.builtIn()) << t.name;
    EXPECT_EQ(t.content_hash.size(), 16u) << t.name;
  }
  // The thesis's techniques and those after it are all there (every folder under
  // shaders/techniques/ is one, so a lost folder would show here).
  for (const char* n :
       {"null", "gouraud", "phong", "texture", "bump", "emboss", "normal", "displacement", "tess-displacement",
        "parallax", "parallax-limited", "steep", "pom", "relief", "cone", "procedural"}) {
    EXPECT_TRUE(names.count(n)) << n;
  }
  EXPECT_NE(usageError([] { findTechnique("blinn"); }).find("unknown technique 'blinn'"), std::string::npos);
}

TEST(Registry, ATechniquesNeedsAreItsOwnFlags) {
  for (const TechniqueInfo& t : techniques()) {
    // A height field is measured against itself as geometry at its `scale`.
    EXPECT_EQ(t.height_field, t.param("scale") != nullptr) << t.name;
    if (t.marches()) EXPECT_TRUE(t.height_field) << t.name << ": a march marches a height field";
    if (t.has_shadow) EXPECT_TRUE(t.marches()) << t.name << ": its shadow is a march";
    for (const ParamSpec& p : t.params) {
      EXPECT_LE(p.min, p.default_value) << t.name << " " << p.name;
      EXPECT_LE(p.default_value, p.max) << t.name << " " << p.name;
      if (!p.uniform.empty()) EXPECT_TRUE(p.uniform.starts_with("u_")) << t.name << " " << p.name;
    }
  }
  EXPECT_TRUE(findTechnique("displacement").needs_vertex_texture_fetch);
  EXPECT_FALSE(findTechnique("tess-displacement").needs_vertex_texture_fetch);  // samples in the TES
  EXPECT_TRUE(findTechnique("tess-displacement").needs_tessellation);
  EXPECT_TRUE(findTechnique("bump").height_field);
}

TEST(Registry, AConfigsParametersAreReadByName) {
  const TechniqueInfo& d = findTechnique("displacement");
  TechniqueRequest r;
  r.params = {{"normal-map", 0.0}};
  const TechniqueConfig c = resolveTechnique(d, r);
  EXPECT_EQ(c.param("normal-map"), 0.0);
  EXPECT_EQ(c.param("scale"), 0.05);
  EXPECT_EQ(c.heightScale(), 0.05);
  EXPECT_THROW(c.param("bias"), std::logic_error);  // another technique's parameter: a bug
  EXPECT_EQ(resolveTechnique(findTechnique("phong"), {}).heightScale(), 0.0);
}

TEST(Registry, DefaultsAreThePublishedOnes) {
  const TechniqueConfig relief = resolveTechnique(findTechnique("relief"), {});
  EXPECT_EQ(relief.linear_steps, 10);  // Policarpo et al.
  EXPECT_EQ(relief.binary_steps, 5);
  const TechniqueConfig cone = resolveTechnique(findTechnique("cone"), {});
  EXPECT_EQ(cone.linear_steps, 15);  // GPU Gems 3
  EXPECT_EQ(cone.binary_steps, 8);
  const TechniqueConfig pom = resolveTechnique(findTechnique("pom"), {});
  EXPECT_EQ(pom.form, Form::dynamic);
  EXPECT_EQ(pom.linear_steps, 32);  // 32 down to 8: LearnOpenGL
  const TechniqueInfo& parallax = findTechnique("parallax");
  EXPECT_DOUBLE_EQ(resolveTechnique(parallax, {}).param("bias"), -0.5);  // b = -s/2
}

TEST(Registry, BadRequestsAreRefusedWithOneLine) {
  const TechniqueInfo& relief = findTechnique("relief");
  TechniqueRequest r;
  r.linear_steps = 0;
  EXPECT_NE(
      usageError([&] { resolveTechnique(relief, r); }).find("--steps 0 is outside relief's range 1..256"),
      std::string::npos);
  r = {};
  r.binary_steps = 300;
  EXPECT_NE(usageError([&] { resolveTechnique(relief, r); }).find("outside relief's binary-search range 0..256"),
            std::string::npos);
  // No binary search at all is relief's and cone's linear search alone, a config of its own;
  // steep has no binary search to leave out, and 0 linear steps is no march.
  r = {};
  r.binary_steps = 0;
  EXPECT_EQ(resolveTechnique(relief, r).binary_steps, 0);
  EXPECT_EQ(resolveTechnique(findTechnique("cone"), r).binary_steps, 0);
  EXPECT_NE(usageError([&] { resolveTechnique(findTechnique("steep"), r); }).find("takes one step count"),
            std::string::npos);
  r = {};
  r.form = Form::dynamic;
  EXPECT_NE(usageError([&] { resolveTechnique(relief, r); }).find("relief has no form 'dynamic'"),
            std::string::npos);
  r = {};
  r.params = {{"scale", 0.9}};
  EXPECT_NE(
      usageError([&] { resolveTechnique(relief, r); }).find("scale 0.9 is outside relief's range 0..0.5"),
      std::string::npos);
  r = {};
  r.params = {{"depth", 0.1}};
  EXPECT_NE(usageError([&] { resolveTechnique(relief, r); }).find("has no parameter 'depth'"),
            std::string::npos);
  r = {};
  r.shadow = true;
  EXPECT_NE(usageError([&] { resolveTechnique(findTechnique("cone"), r); }).find("no self-shadowing"),
            std::string::npos);
  r = {};
  r.linear_steps = 8;
  EXPECT_NE(usageError([&] { resolveTechnique(findTechnique("phong"), r); }).find("takes no --steps"),
            std::string::npos);
  r = {};
  r.binary_steps = 4;
  EXPECT_NE(usageError([&] { resolveTechnique(findTechnique("steep"), r); }).find("one step count"),
            std::string::npos);
}

TEST(Registry, UnsupportedTechniquesSayWhy) {
  GlCapabilities caps;
  caps.renderer = "a 3.3 driver";
  caps.context_version = {3, 3};
  caps.max_vertex_texture_units = 16;
  EXPECT_NE(unsupportedReason(findTechnique("tess-displacement"), caps).find("needs tessellation shaders"),
            std::string::npos);
  EXPECT_EQ(unsupportedReason(findTechnique("relief"), caps), "");
  caps.max_vertex_texture_units = 0;
  EXPECT_NE(unsupportedReason(findTechnique("displacement"), caps).find("vertex texture fetch"),
            std::string::npos);
}

TEST(LoopDefines, EveryFormRunsTheBodyTheSameNumberOfTimes) {
  EXPECT_EQ(define(loopDefines("LINEAR", Form::unrolled, 3), "REPEAT_LINEAR(B)"),
            "do { B B B } while (false);");
  EXPECT_EQ(define(loopDefines("LINEAR", Form::unrolled, 3), "STEPS_LINEAR"), "3");
  EXPECT_EQ(define(loopDefines("LINEAR", Form::constant, 12), "REPEAT_LINEAR(B)"),
            "for (int i_LINEAR = 0; i_LINEAR < 12; ++i_LINEAR) { B }");
  const auto u = loopDefines("BINARY", Form::uniform, 5);
  EXPECT_EQ(define(u, "REPEAT_BINARY(B)"),
            "for (int i_BINARY = 0; i_BINARY < u_steps_binary; ++i_BINARY) { B }");
  EXPECT_EQ(define(u, "LOOP_UNIFORM_BINARY"), "u_steps_binary");
  EXPECT_EQ(define(u, "STEPS_BINARY"), "u_steps_binary");
  const auto d = loopDefines("LINEAR", Form::dynamic, 32);
  EXPECT_EQ(define(d, "DYNAMIC_MAX_LINEAR"), "32");
  EXPECT_EQ(define(d, "DYNAMIC_MIN_LINEAR"), "8");
  EXPECT_EQ(define(d, "STEPS_LINEAR"), "dynamic_steps_linear");
}

TEST(ShaderAssembly, IncludesDefinesAndLinesNameTheRealFiles) {
  const ShaderSource s = assembleShader("techniques/relief/relief.frag", {{"STEPS_LINEAR", "4"}});
  EXPECT_EQ(s.files.front(), "shaders/techniques/relief/relief.frag");
  EXPECT_NE(std::find(s.files.begin(), s.files.end(), "shaders/common/lighting.glsl"), s.files.end());
  EXPECT_EQ(s.text.rfind("#version 330 core\n#define STEPS_LINEAR 4\n#line 2 0\n", 0), 0u)
      << s.text.substr(0, 80);
  EXPECT_EQ(s.text.find("#include"), std::string::npos);
  // Each included file is numbered from its index * 100000 + 1, and the includer resumes after.
  const std::size_t lighting = static_cast<std::size_t>(
      std::find(s.files.begin(), s.files.end(), "shaders/common/lighting.glsl") - s.files.begin());
  EXPECT_NE(s.text.find(lineDirective(static_cast<int>(lighting), 1)), std::string::npos);
  // Each file appears once per stage, however many files include it.
  EXPECT_EQ(std::count(s.files.begin(), s.files.end(), "shaders/common/height_field.glsl"), 1);
  EXPECT_EQ(s.stage, static_cast<GLenum>(GL_FRAGMENT_SHADER));
  EXPECT_NE(usageError([] {
              assembleShader("techniques/missing.frag", {});
            }).find("shaders/techniques/missing.frag"),
            std::string::npos);
}

TEST(ShaderAssembly, SourceHashFollowsTheFinalText) {
  const TechniqueInfo& t = findTechnique("relief");
  TechniqueConfig a = resolveTechnique(t, {});
  TechniqueConfig b = a;
  b.linear_steps = 11;
  b.form = Form::constant;
  const auto sa = assembleTechnique(t, a), sb = assembleTechnique(t, b);
  EXPECT_EQ(sourceHash(sa.front()), sourceHash(assembleTechnique(t, a).front()));
  EXPECT_NE(sourceHash(sa.front()), sourceHash(sb.front()));
  EXPECT_EQ(sourceHash(sa.front()).size(), 16u);
}

TEST(ShaderAssembly, OnlyTheCountingVariantCountsSteps) {
  for (const TechniqueInfo& t : techniques()) {
    if (!t.marches()) continue;
    const std::string_view name = t.name;
    TechniqueConfig c = resolveTechnique(t, {});
    const std::string timed = assembleTechnique(t, c).front().back().text;
    c.count_steps = true;
    const std::string counting = assembleTechnique(t, c).front().back().text;
    EXPECT_EQ(timed.find("#define COUNT_STEPS 1\n"), std::string::npos) << name;
    EXPECT_NE(counting.find("#define COUNT_STEPS 1\n"), std::string::npos) << name;
  }
}

TEST(StepCounts, SummariseOverCoveredPixelsOnly) {
  // Four pixels: three covered with 2, 4 and 12 linear steps, one background (alpha 0) whose
  // values must not count.
  StepCountFrame f{2, 2, {2, 5, 0, 1, 4, 5, 8, 1, 12, 5, 16, 1, 99, 99, 99, 0}};
  const StepsTaken s = summariseStepCounts(f);
  EXPECT_EQ(s.pixels, 3u);
  EXPECT_DOUBLE_EQ(s.linear_mean, 6.0);
  EXPECT_DOUBLE_EQ(s.linear_p95, 11.2);  // 4 + 0.9 * (12 - 4), numpy's linear rule
  EXPECT_DOUBLE_EQ(s.binary_mean, 5.0);
  EXPECT_DOUBLE_EQ(s.shadow_mean, 8.0);
  f.rgba = {1, 1, 1, 0};
  f.width = f.height = 1;
  EXPECT_THROW(summariseStepCounts(f), std::invalid_argument);
  TechniqueConfig c;
  c.linear_steps = 16;
  c.binary_steps = 4;
  c.shadow = true;
  EXPECT_EQ(stepsBudget(c, true), "16/4/16");
  c.shadow = false;
  EXPECT_EQ(stepsBudget(c, false), "16/0/0");
}

TEST(Parse, StepsSizesSwitchesAndParams) {
  EXPECT_EQ(parseSteps("16").linear, 16);
  EXPECT_EQ(parseSteps("16").binary, -1);
  EXPECT_EQ(parseSteps("10,5").binary, 5);
  EXPECT_EQ(parseSteps("16,0").binary, 0);  // the linear search alone
  for (const char* bad : {"0", "-3", "ten", "4,", "4,x", "", "4,-1", "0,4"})
    EXPECT_THROW(parseSteps(bad), UsageError) << bad;
  EXPECT_EQ(parseSize("640x480"), (std::pair{640, 480}));
  for (const char* bad : {"640", "0x10", "ax3", "10x"}) EXPECT_THROW(parseSize(bad), UsageError) << bad;
  try {
    parseSize("9x");
  } catch (const UsageError& e) {
    EXPECT_NE(std::string(e.what()).find("--size '9x' is not WIDTHxHEIGHT"), std::string::npos) << e.what();
  }
  EXPECT_TRUE(parseOnOff("--shadow", "on"));
  EXPECT_FALSE(parseOnOff("--shadow", "off"));
  EXPECT_THROW(parseOnOff("--shadow", "yes"), UsageError);
  EXPECT_EQ(parseParam("level=8").first, "level");
  EXPECT_DOUBLE_EQ(parseParam("shift=1.5").second, 1.5);
  for (const char* bad : {"level", "=3", "level=", "level=nan", "level=x"})
    EXPECT_THROW(parseParam(bad), UsageError) << bad;
}

TEST(Camera, ViewAngleIsBetweenTheViewDirectionAndTheNormal) {
  for (const double deg : {0.0, 45.0, 75.0, 85.0}) {
    const ViewSetup v = makeView(deg, 512, 512);
    const double angle = glm::degrees(std::acos(glm::dot(glm::normalize(v.eye), glm::vec3(0, 1, 0))));
    EXPECT_NEAR(angle, deg, 1e-3);
    EXPECT_NEAR(glm::length(v.light_dir), 1.0f, 1e-6f);
    // The origin projects to the centre of the frame.
    const glm::vec4 c = v.view_proj * glm::vec4(0, 0, 0, 1);
    EXPECT_NEAR(c.x / c.w, 0.0f, 1e-5f);
    EXPECT_NEAR(c.y / c.w, 0.0f, 1e-5f);
  }
  EXPECT_EQ(makeView(45, 512, 512).light_dir, makeView(75, 512, 512).light_dir);  // one light for all views
}

}  // namespace texbench
