#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include <set>

#include "core/errors.hpp"
#include "suite/suites.hpp"

namespace texbench {
namespace {

std::vector<std::string> names(const std::vector<ConfigSpec>& c) {
  std::vector<std::string> out;
  for (const ConfigSpec& s : c) out.push_back(s.name);
  return out;
}

}  // namespace

TEST(ConfigSpec, ParsesEveryFieldIntoTypedValues) {
  int group = 0;
  const auto c = expandConfigLine(builtinCatalog(), 
      "relief:mesh=sphere:tess=16:steps=16,5:view=45:form=uniform:shadow=on:scale=0.1", group);
  ASSERT_EQ(c.size(), 1u);
  EXPECT_EQ(c[0].technique, "relief");
  EXPECT_EQ(c[0].mesh, "sphere");
  EXPECT_EQ(c[0].tess, 16);
  EXPECT_EQ(c[0].request.linear_steps, 16);
  EXPECT_EQ(c[0].request.binary_steps, 5);
  EXPECT_EQ(c[0].request.form, Form::uniform);
  EXPECT_EQ(c[0].request.shadow, true);
  EXPECT_DOUBLE_EQ(c[0].view, 45);
  EXPECT_EQ(c[0].group, -1);
  // Canonical: fixed field order whatever the order written.
  EXPECT_EQ(c[0].name, "relief:mesh=sphere:tess=16:steps=16,5:form=uniform:view=45:shadow=on:scale=0.1");
  EXPECT_EQ(expandConfigLine(builtinCatalog(), "relief:view=45:mesh=sphere", group)[0].name, "relief:mesh=sphere:view=45");
}

TEST(ConfigSpec, SweepsExpandToTheProductAndFormSweepsPair) {
  int group = 0;
  const auto c = expandConfigLine(builtinCatalog(), "steep:tess=8|64|256:form=unrolled|uniform", group);
  ASSERT_EQ(c.size(), 6u);
  EXPECT_EQ(group, 3) << "one paired group per tessellation";
  std::set<int> groups;
  for (const ConfigSpec& s : c) groups.insert(s.group);
  EXPECT_EQ(groups.size(), 3u);
  EXPECT_EQ(c[0].name, "steep:tess=8:form=unrolled");
  EXPECT_EQ(c[1].name, "steep:tess=8:form=uniform");
  EXPECT_EQ(c[0].group, c[1].group);
  EXPECT_NE(c[0].group, c[2].group);
  EXPECT_EQ(expandConfigLine(builtinCatalog(), "steep:tess=8|64", group)[0].group, -1) << "no form sweep, no group";
}

TEST(ConfigSpec, BadFieldsNameThemselves) {
  int g = 0;
  const auto error = [&](const char* line) {
    try {
      expandConfigLine(builtinCatalog(), line, g);
    } catch (const UsageError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(error("blinn:view=45").find("unknown technique 'blinn'"), std::string::npos);
  EXPECT_NE(error("relief:colour=red").find("unknown field 'colour' for relief"), std::string::npos);
  EXPECT_NE(error("relief:steps=0").find("--steps 0 must be positive"), std::string::npos);
  EXPECT_NE(error("relief:steps=16,-1").find("--steps -1 must be 0 or more"), std::string::npos);
  // Views and tessellations the flags refuse are refused in a suite too, before anything runs.
  EXPECT_NE(error("phong:view=91").find("view 91 is outside 0..89 degrees"), std::string::npos);
  EXPECT_NE(error("phong:view=-1").find("view -1 is outside"), std::string::npos);
  EXPECT_NE(error("phong:view=1e308").find("view 1e+308 is outside"), std::string::npos);
  EXPECT_NE(error("phong:tess=0").find("tessellation 0 is outside plane's range 1..16384"), std::string::npos);
  EXPECT_NE(error("phong:mesh=sphere:tess=100000").find("outside sphere's range"), std::string::npos);
  EXPECT_NE(error("relief:form=dynamic").find("relief has no form 'dynamic'"), std::string::npos);
  EXPECT_NE(error("relief:view").find("is not key=value"), std::string::npos);
  EXPECT_NE(error("relief:view=1:view=2").find("given twice"), std::string::npos);
  EXPECT_NE(error("tess-displacement:level=100").find("level 100 is outside"), std::string::npos);
  EXPECT_NE(error("relief:tess=8.5").find("not a whole number"), std::string::npos);
  // Beyond an int: refused, never cast (undefined behaviour; found by fuzzing).
  EXPECT_NE(error("relief:texture-size=1e76").find("texture-size '1e76' is out of range"), std::string::npos)
      << error("relief:texture-size=1e76");
  EXPECT_NE(error("relief:tess=-3e9").find("out of range"), std::string::npos);
  // The scene fields, refused up front with the names they could have been.
  EXPECT_NE(error("phong:mesh=plnae").find("unknown mesh 'plnae'; use one of plane, "), std::string::npos)
      << error("phong:mesh=plnae");
  EXPECT_NE(error("phong:texture=brick").find("unknown texture 'brick'; use one of bricks"), std::string::npos)
      << error("phong:texture=brick");
  EXPECT_NE(error("phong:mapping=planer").find("planer"), std::string::npos);
  EXPECT_NE(error("phong:texture-size=300").find("300"), std::string::npos) << error("phong:texture-size=300");
  // The technique's fields, each with what it takes.
  EXPECT_NE(error("relief:form=unroled").find("unknown form 'unroled'"), std::string::npos) << error("relief:form=unroled");
  EXPECT_NE(error("relief:shadow=maybe").find("maybe"), std::string::npos) << error("relief:shadow=maybe");
  EXPECT_NE(error("relief:scale=2").find("scale 2 is outside relief's range 0..0.5"), std::string::npos)
      << error("relief:scale=2");
  EXPECT_NE(error("relief:steps=ten").find("ten"), std::string::npos) << error("relief:steps=ten");
  EXPECT_NE(error("phong:shadow=on").find("phong has no self-shadowing"), std::string::npos) << error("phong:shadow=on");
  EXPECT_NE(error("sobel:steps=8").find("sobel takes no --steps"), std::string::npos) << error("sobel:steps=8");
  // A sweep is checked value by value: the bad one is named even after good ones.
  EXPECT_NE(error("phong:mesh=plane|sphere|toros").find("unknown mesh 'toros'"), std::string::npos);
  EXPECT_TRUE(error("phong:mesh=plane|bunny:texture=rock:mapping=box").empty());
  EXPECT_TRUE(error("phong:mesh=/some/model.obj:texture=/some/height.png").empty()) << "paths load later";
}

TEST(Suites, ASweepTooLargeToHoldIsRefusedBeforeItIsExpanded) {
  // 100 views x 100 scales x 100 step counts: 10^6 configs, over the limit; refused at once.
  std::string views, scales, steps, tess;
  for (int i = 0; i < 100; ++i) {
    const std::string sep = i ? "|" : "";
    views += sep + std::to_string(i % 89);
    scales += sep + std::to_string(i / 1000.0);
    steps += sep + std::to_string(i + 1);
    tess += sep + std::to_string(i + 1);
  }
  int next = 0;
  const std::string line = "relief:view=" + views + ":scale=" + scales + ":steps=" + steps;
  try {
    expandConfigLine(builtinCatalog(), line, next);
    FAIL() << "a 10^6-config line was expanded";
  } catch (const UsageError& e) {
    EXPECT_NE(std::string(e.what()).find("more than 100000 configs"), std::string::npos) << e.what();
  }
  // Lines under the limit that add up to more: refused too, with the line that crossed it.
  std::string suite;
  for (int i = 0; i < 11; ++i) suite += "phong:view=" + views + ":tess=" + tess + "\n";
  try {
    expandSuite(builtinCatalog(), suite, "big.suite");
    FAIL() << "a suite of 110000 configs was expanded";
  } catch (const UsageError& e) {
    EXPECT_NE(std::string(e.what()).find("big.suite:11: the suite expands to more than 100000"), std::string::npos)
        << e.what();
  }
}

TEST(Suites, FilesSkipCommentsAndNameBadLines) {
  const auto c =
      expandSuite(builtinCatalog(), "# a comment\n\nphong:view=45  # trailing\nrelief:form=uniform|const\n", "mine.suite");
  EXPECT_EQ(names(c),
            (std::vector<std::string>{"phong:view=45", "relief:form=uniform", "relief:form=const"}));
  try {
    expandSuite(builtinCatalog(), "phong\n\nnope:view=1\n", "mine.suite");
    FAIL();
  } catch (const UsageError& e) {
    EXPECT_NE(std::string(e.what()).find("mine.suite:3: unknown technique 'nope'"), std::string::npos)
        << e.what();
  }
  EXPECT_THROW(expandSuite(builtinCatalog(), "# nothing\n", "empty.suite"), UsageError);
}

TEST(Suites, BuiltinsExpandAndCoverEveryTechniqueAndForm) {
  for (const BuiltinSuite& b : builtinSuites(builtinCatalog())) {
    const auto c = loadSuite(builtinCatalog(), b.name);
    std::set<std::string> techs, forms;
    std::set<std::string> unique;
    for (const ConfigSpec& s : c) {
      techs.insert(s.technique);
      if (s.request.form) forms.insert(std::string(formName(*s.request.form)));
      EXPECT_TRUE(unique.insert(s.name).second) << b.name << " repeats " << s.name;
    }
    if (b.name == "fidelity") {
      // Every technique with a height field, on the plane, every loop form.
      std::set<std::string> height_field;
      for (const TechniqueInfo& t : techniques())
        if (t.height_field) height_field.insert(std::string(t.name));
      EXPECT_EQ(techs, height_field);
      EXPECT_EQ(forms, (std::set<std::string>{"unrolled", "const", "uniform", "dynamic"}));
      for (const ConfigSpec& s : c) EXPECT_EQ(s.mesh, "plane") << s.name;
      continue;
    }
    if (b.name == "claims") {
      // What the claims test: the techniques they name, every loop form, both emboss forms, the
      // linear searches without binary steps; and every claim has its configs (test_claims).
      EXPECT_EQ(techs, (std::set<std::string>{"texture", "normal", "bump", "emboss", "parallax", "displacement",
                                              "steep", "pom", "relief", "cone"}));
      EXPECT_EQ(forms, (std::set<std::string>{"unrolled", "const", "uniform", "dynamic", "one-pass", "multi-pass"}));
      EXPECT_TRUE(unique.count("relief:mesh=plane:tess=64:steps=16,0:view=45"));
      continue;
    }
    if (b.name == "steps") {
      // texbench compile's ladder: every ray march, unrolled and const, budgets 4 to 128 linear
      // steps, and 1 to 16 binary ones where the march has a binary search.
      std::set<std::string> marches;
      for (const TechniqueInfo& t : techniques())
        if (t.hasLoopForms()) marches.insert(std::string(t.name));
      EXPECT_EQ(techs, marches);
      EXPECT_EQ(forms, (std::set<std::string>{"unrolled", "const"}));
      EXPECT_TRUE(unique.count("relief:mesh=plane:steps=128,4:form=unrolled:view=45"));
      EXPECT_TRUE(unique.count("cone:mesh=plane:steps=16,16:form=const:view=45"));
      EXPECT_TRUE(unique.count("steep:mesh=plane:steps=4:form=unrolled:view=45"));
      continue;
    }
    if (b.name == "frontier") {
      // Every height-field technique at three views on the plane and the sphere; the marches'
      // ladders unrolled and uniform (dynamic for pom) on the plane, unrolled on the sphere; the
      // budgets that buy the others' quality (displacement's tessellation, tess-displacement's level).
      std::set<std::string> height_field, views, meshes;
      for (const TechniqueInfo& t : techniques())
        if (t.height_field) height_field.insert(std::string(t.name));
      EXPECT_EQ(techs, height_field);
      EXPECT_EQ(forms, (std::set<std::string>{"unrolled", "uniform", "dynamic"}));
      for (const ConfigSpec& s : c) views.insert(std::to_string(static_cast<int>(s.view))), meshes.insert(s.mesh);
      EXPECT_EQ(views, (std::set<std::string>{"0", "45", "75"}));
      EXPECT_EQ(meshes, (std::set<std::string>{"plane", "sphere"}));
      for (const char* name : {"relief:mesh=plane:steps=4,0:form=unrolled:view=0",
                               "relief:mesh=plane:steps=64,8:form=uniform:view=75",
                               "pom:mesh=plane:steps=32:form=dynamic:view=45", "steep:mesh=sphere:steps=16:form=unrolled:view=45",
                               "displacement:mesh=plane:tess=256:view=0", "displacement:mesh=sphere:tess=512:view=75",
                               "tess-displacement:mesh=plane:tess=16:view=45:level=16",
                               "tess-displacement:mesh=sphere:tess=16:view=75:level=32", "parallax:mesh=sphere:view=0"})
        EXPECT_TRUE(unique.count(name)) << name;
      continue;
    }
    EXPECT_EQ(techs.size(), techniques().size()) << b.name;
    EXPECT_EQ(forms,
              (std::set<std::string>{"unrolled", "const", "uniform", "dynamic", "one-pass", "multi-pass"}))
        << b.name;
  }
  EXPECT_THROW(loadSuite(builtinCatalog(), "nightly"), UsageError);
}

TEST(Suites, FilterKeepsMatchesAndTheirWholeGroups) {
  const auto c = filterConfigs(loadSuite(builtinCatalog(), "quick"), Pattern("--filter", "relief.*form=const"));
  // Unrolled first: the group's ratios are uniform/unrolled and const/unrolled.
  EXPECT_EQ(names(c), (std::vector<std::string>{"relief:form=unrolled:view=45", "relief:form=uniform:view=45",
                                                "relief:form=const:view=45"}));
  EXPECT_TRUE(filterConfigs(loadSuite(builtinCatalog(), "quick"), Pattern("--filter", "^nothing$")).empty());
  EXPECT_THROW(Pattern("--filter", "(unclosed"), UsageError);
}

// Issue 28, findings 1 and 2: std::regex recursed in its compiler (30,000 nested groups) and in
// its matcher (a per-character alternation over a 100,000-character name); RE2 does neither.
TEST(Pattern, NeitherDeepNestingNorLongTextsRecurse) {
  const Pattern deep("--filter", std::string(30000, '(') + "relief" + std::string(30000, ')'));
  EXPECT_TRUE(deep.search("relief:form=const:view=45"));
  EXPECT_FALSE(deep.search("pom:view=45"));
  const Pattern star("--filter", "(a|b)*z");
  const std::string name = "phong:mesh=" + std::string(100000, 'a') + ".obj";
  EXPECT_FALSE(star.search(name));
  EXPECT_TRUE(star.search(name + "z"));
  // The syntax users write: anchors, classes, alternation, case-insensitivity, \d.
  EXPECT_TRUE(Pattern("--filter", "^(pom|relief):.*steps=\\d+,5").search("pom:steps=16,5:view=45"));
  EXPECT_TRUE(Pattern("--filter", "(?i)RELIEF").search("relief:view=45"));
  // A pattern past RE2's memory budget, and back-references (ECMAScript's, not RE2's), are refused.
  EXPECT_THROW(Pattern("--filter", "((a{100}){100}){100}"), UsageError);
  EXPECT_THROW(Pattern("--filter", "(a)\\1"), UsageError);
}

TEST(Suites, ShardsPartitionTheSuiteExactlyWithoutSplittingGroups) {
  const auto all = loadSuite(builtinCatalog(), "default");
  for (int n : {1, 2, 3, 7}) {
    std::multiset<std::string> seen;
    for (int i = 0; i < n; ++i) {
      std::map<int, int> group_shard;
      for (const ConfigSpec& c : shardConfigs(all, {i, n})) {
        seen.insert(c.name);
        if (c.group >= 0) EXPECT_TRUE(group_shard.try_emplace(c.group, i).first->second == i);
      }
    }
    EXPECT_EQ(seen.size(), all.size()) << n << " shards";
    std::set<std::string> unique(seen.begin(), seen.end());
    EXPECT_EQ(unique.size(), all.size()) << n << " shards overlap";
  }
  EXPECT_EQ(parseShard("2/3").index, 1);
  EXPECT_EQ(parseShard("2/3").count, 3);
  for (const char* bad : {"0/3", "4/3", "3", "a/b", "1/0"}) EXPECT_THROW(parseShard(bad), UsageError) << bad;
}

}  // namespace texbench

namespace texbench {
namespace {

// A folder's technique with a narrower march than the built-ins (at most 24 steps, no const
// form) is in every built-in suite that takes it, with only the counts and forms it accepts.
TEST(Suites, AFoldersTechniqueGetsOnlyTheStepsAndFormsItTakes) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "texbench-suites-narrow";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "technique.toml") << "name = \"narrow\"\ndescription = \"a short march\"\nheight_field = true\n"
                                           "forms = [\"unrolled\", \"uniform\"]\n[march]\nsteps = 8\nmax_steps = 24\n"
                                           "[[param]]\nname = \"scale\"\ndefault = 0.05\nmin = 0.0\nmax = 0.5\n"
                                           "uniform = \"u_scale\"\ndescription = \"depth\"\n[[pass]]\n"
                                           "stages = [\"common/surface.vert\", \"narrow.frag\"]\n";
  std::ofstream(dir / "narrow.frag") << "#version 330 core\n#include \"common/surface_inputs.glsl\"\n"
                                        "#include \"common/loops.glsl\"\nout vec4 c;\n"
                                        "void main() { float x = 0.0; REPEAT_LINEAR(x += 1.0;) c = vec4(x); }\n";
  const TechniqueCatalog catalog({dir.string()});
  for (const BuiltinSuite& b : builtinSuites(catalog)) {
    std::vector<ConfigSpec> configs;
    ASSERT_NO_THROW(configs = loadSuite(catalog, b.name)) << b.name;
    for (const ConfigSpec& c : configs) {
      if (c.technique != "narrow") continue;
      EXPECT_LE(c.request.linear_steps.value_or(8), 24) << b.name << " " << c.name;
      EXPECT_NE(c.request.form, Form::constant) << b.name << " " << c.name;
    }
  }
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace texbench
