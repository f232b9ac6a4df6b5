// A technique from a folder of GLSL (examples/pom-layers), end to end as a user has it: listed,
// measured with every loop form and its steps counted, gated against an edited copy of itself by
// `ab --base-techniques/--current-techniques` (a slower march flagged, an identical copy not) and
// drawn on the two-run page; `new-technique` writing a folder that runs as it is; and every bad
// folder refused before anything is measured, exit 2, one line.
#include <gtest/gtest.h>

#include <sys/stat.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <set>

#include "run_command.hpp"
#include "support/scratch_dir.hpp"

namespace texbench::testing {
namespace {

namespace fs = std::filesystem;

const std::string kExample = std::string(TEXBENCH_SOURCE_DIR) + "/examples/pom-layers";
const std::vector<std::string> kFast = {"--size", "48x48", "--min-time", "0.05", "--max-time", "0.15", "--quiet"};

class TechniqueFolder : public ScratchDir {
 protected:
  // `run` of a folder's configs that match `filter`, into `out`, at the fast settings.
  CommandResult runFolder(const std::string& folder, const std::string& filter, const std::string& out,
                          const std::vector<std::string>& more = {}) {
    return runTexbench(with(with({"run", "--techniques", folder, "--filter", filter, "--out", out}, more), kFast), {},
                       180);
  }
  // A copy of the example, with `from` replaced by `to` in `file` (nothing when `from` is empty).
  std::string copyOfExample(const std::string& name, const std::string& file = "", const std::string& from = "",
                            const std::string& to = "") {
    const fs::path dst = dir_ / name;
    fs::copy(kExample, dst, fs::copy_options::recursive);
    if (!from.empty()) {
      std::string text = slurp((dst / file).string());
      const std::size_t at = text.find(from);
      EXPECT_NE(at, std::string::npos) << from << " not in " << file;
      if (at != std::string::npos) text.replace(at, from.size(), to);
      std::ofstream((dst / file).string(), std::ios::binary | std::ios::trunc) << text;
    }
    return dst.string();
  }
  // The verdict compare gives each config of an ab, by name.
  std::map<std::string, std::string> verdicts(const std::string& ab_dir) {
    const CommandResult c = runTexbench({"compare", ab_dir + "/base", ab_dir + "/current", "--format", "json"}, {}, 60);
    EXPECT_TRUE(c.exit_code == 0 || c.exit_code == 1) << c.err;
    std::map<std::string, std::string> out;
    const nlohmann::json doc = nlohmann::json::parse(c.out, nullptr, false);
    if (!doc.is_object() || !doc.contains("configs")) return out;
    for (const auto& row : doc["configs"]) out[row["name"].get<std::string>()] = row["verdict"].get<std::string>();
    return out;
  }
};

}  // namespace

TEST_F(TechniqueFolder, TheExampleIsListedMeasuredInEveryFormAndItsStepsCounted) {
  const CommandResult l = runTexbench({"list", "--techniques", kExample, "--json"});
  ASSERT_EQ(l.exit_code, 0) << l.err;
  const nlohmann::json listed = nlohmann::json::parse(l.out);
  std::string hash;
  for (const auto& t : listed["techniques"])
    if (t["name"] == "pom-layers") {
      hash = t["hash"].get<std::string>();
      EXPECT_EQ(t["folder"], kExample);
      EXPECT_EQ(t["forms"].size(), 4u);
    }
  ASSERT_EQ(hash.size(), 16u) << l.out;
  // The same through the environment, as scripts and CI set it.
  const CommandResult e = runTexbench({"list", "--techniques"}, {{"TEXBENCH_TECHNIQUES", kExample}});
  EXPECT_NE(e.out.find("pom-layers"), std::string::npos) << e.err;

  const CommandResult r = runFolder(kExample, "^pom-layers:", path("run"), {"--count-steps"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto rows = readCsv(path("run/results.csv"));
  ASSERT_EQ(rows.size(), 5u) << "a header and the four forms";
  std::set<std::string> forms;
  for (std::size_t i = 1; i < rows.size(); ++i) {
    EXPECT_EQ(rows[i][col(rows[0], "technique")], "pom-layers");
    EXPECT_EQ(rows[i][col(rows[0], "status")], "ok") << rows[i][col(rows[0], "error")];
    EXPECT_GT(std::stod(rows[i][col(rows[0], "steps_linear_mean")]), 1.0) << "the macros count its layers";
    forms.insert(rows[i][col(rows[0], "form")]);
  }
  EXPECT_EQ(forms, (std::set<std::string>{"unrolled", "const", "uniform", "dynamic"}));
  const nlohmann::json meta = readJson(path("run/meta.json"));
  EXPECT_EQ(meta["techniques"]["pom-layers"]["hash"], hash) << "the folder's version is in the results";
  EXPECT_EQ(meta["techniques"]["pom-layers"]["folder"], kExample);
}

TEST_F(TechniqueFolder, AbOfTwoVersionsFlagsASlowerMarchAndNotAnIdenticalCopy) {
  // Twice the layers' fetches: the march samples the height field a second time at every layer.
  const std::string slower = copyOfExample(
      "slower", "pom_layers.frag", "  m.surface = 1.0 - textureGrad(u_height, uvAt(m, m.depth), dx, dy).r;",
      "  m.surface = 1.0 - textureGrad(u_height, uvAt(m, m.depth), dx, dy).r;\n"
      "  for (int k = 0; k < 6; ++k) m.surface = min(m.surface, 1.0 - textureGrad(u_height, uvAt(m, m.depth) + "
      "vec2(1e-7 * float(k)), dx, dy).r);");
  const std::string same = copyOfExample("same");
  // Three pairs of short launches, at a size where the march is most of the frame: the slowed
  // copy is several times slower there, far past the interval three pairs give. Measured by the
  // release build where the tests run under the sanitizers (as the compile tests are): what is
  // tested is two versions of one technique paired by one executable, and ab's own code runs
  // under the sanitizers in test_ab.cpp; a sanitized ab of this took 75 s of the suite.
  const std::vector<std::string> ab = {"ab", "--filter", "^pom-layers:form=uniform", "--repetitions", "3",
                                       "--max-repetitions", "3", "--size", "96x96", "--min-time", "0.05", "--max-time",
                                       "0.15", "--quiet", "--cpus", "all"};
  const CommandResult s =
      runBinary(TEXBENCH_COMPILE_BINARY,
                with(ab, {"--base-techniques", kExample, "--current-techniques", slower, "--out", path("ab-slow")}), {},
                300);
  ASSERT_EQ(s.exit_code, 0) << s.err;
  const nlohmann::json mb = readJson(path("ab-slow/base/meta.json")), mc = readJson(path("ab-slow/current/meta.json"));
  EXPECT_NE(mb["techniques"]["pom-layers"]["hash"], mc["techniques"]["pom-layers"]["hash"]);
  EXPECT_EQ(mc["ab"]["current_techniques"][0], slower);
  EXPECT_EQ(verdicts(path("ab-slow"))["pom-layers:form=uniform:view=45"], "regressed");
  // compare says the two runs measured two versions of the technique.
  const CommandResult text = runTexbench({"compare", path("ab-slow/base"), path("ab-slow/current")});
  EXPECT_NE(text.out.find("pom-layers"), std::string::npos);
  EXPECT_NE(text.out.find("technique changed"), std::string::npos) << text.out;

  const CommandResult i =
      runBinary(TEXBENCH_COMPILE_BINARY,
                with(ab, {"--base-techniques", kExample, "--current-techniques", same, "--out", path("ab-same")}), {},
                300);
  ASSERT_EQ(i.exit_code, 0) << i.err;
  // Not flagged: the gate fails on regressed (and an identical copy is no improvement either).
  const std::string v = verdicts(path("ab-same"))["pom-layers:form=uniform:view=45"];
  EXPECT_FALSE(v.empty());
  EXPECT_NE(v, "regressed");
  EXPECT_NE(v, "improved");
  EXPECT_EQ(runTexbench({"compare", path("ab-same/base"), path("ab-same/current")}).exit_code, 0);

  // Drawn on the two-run page, the slower version's config among its rows.
  const CommandResult p = runBinary("/usr/bin/python3",
                                    {std::string(TEXBENCH_SOURCE_DIR) + "/scripts/plot", path("ab-slow/base"),
                                     path("ab-slow/current"), "--out", path("page")},
                                    {{"TEXBENCH", TEXBENCH_BINARY}}, 180);
  ASSERT_EQ(p.exit_code, 0) << p.err;
  EXPECT_NE(slurp(path("page/index.html")).find("pom-layers:form=uniform"), std::string::npos);
}

TEST_F(TechniqueFolder, MatrixAndClaimsRefuseTwoVersionsOfOneTechnique) {
  const std::string edited = copyOfExample("edited", "technique.toml", "default = 2.0", "default = 3.0");
  for (const auto& [folder, out] : {std::pair{kExample, path("a")}, std::pair{edited, path("b")}}) {
    const CommandResult r = runFolder(folder, "^pom-layers:form=uniform", out, {"--cpus", "all"});
    ASSERT_EQ(r.exit_code, 0) << r.err;
  }
  expectUsageError(runTexbench({"matrix", path("a"), path("b")}), "measured two versions of pom-layers");
  expectUsageError(runTexbench({"claims", path("a"), path("b")}), "measured two versions of pom-layers");
  expectUsageError(runTexbench({"claims", path("a"), "--techniques", edited}), "but --techniques " + edited + " is version");
  EXPECT_EQ(runTexbench({"claims", path("a"), "--techniques", kExample}).exit_code, 0);
}

TEST_F(TechniqueFolder, NewTechniqueWritesAFolderThatRunsAsItIs) {
  const CommandResult n = runTexbench({"new-technique", "my-relief", "--from", "relief", "--out", path("mine")});
  ASSERT_EQ(n.exit_code, 0) << n.err;
  EXPECT_TRUE(fs::exists(path("mine/technique.toml")));
  EXPECT_TRUE(fs::exists(path("mine/relief.frag")));
  EXPECT_NE(slurp(path("mine/technique.toml")).find("#   [[param]]"), std::string::npos) << "the keys explained";
  const CommandResult r = runFolder(path("mine"), "^my-relief:form=uniform", path("run"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto rows = readCsv(path("run/results.csv"));
  ASSERT_EQ(rows.size(), 4u) << "a header and relief's three forms, a paired group";
  EXPECT_EQ(rows[1][col(rows[0], "technique")], "my-relief");
  EXPECT_EQ(rows[1][col(rows[0], "status")], "ok");
  expectUsageError(runTexbench({"new-technique", "other", "--out", path("mine")}), "exists");
  expectUsageError(runTexbench({"new-technique", "relief", "--out", path("x")}), "built-in");
  expectUsageError(runTexbench({"new-technique", "Bad Name", "--out", path("x")}), "lower case");
  expectUsageError(runTexbench({"new-technique", "x", "--from", "nope", "--out", path("x")}), "unknown technique 'nope'");
  EXPECT_FALSE(fs::exists(path("x")));
  // "DIR/" is DIR, its temporary name beside it.
  ASSERT_EQ(runTexbench({"new-technique", "slashed", "--out", path("slashed") + "/"}).exit_code, 0);
  EXPECT_TRUE(fs::exists(path("slashed/technique.toml")));
  // What is not GLSL is not read: an editor's lock link, a hidden folder, a README.
  fs::create_symlink("/nowhere", path("slashed/.#relief.frag"));
  fs::create_directories(path("slashed/.git/a/b/c/d/e"));
  std::ofstream(path("slashed/README.md")) << "notes\n";
  const CommandResult l = runTexbench({"list", "--techniques", path("slashed")});
  EXPECT_EQ(l.exit_code, 0) << l.err;
}

TEST_F(TechniqueFolder, EveryBadFolderIsOneLineAndExit2BeforeAnythingIsMeasured) {
  const auto refused = [&](const std::string& folder, const std::string& needle) {
    const CommandResult r = runFolder(folder, "^pom-layers:form=uniform", path("r"));
    expectUsageError(r, needle);
    EXPECT_FALSE(fs::exists(path("r"))) << needle << ": nothing written";
  };
  const std::string toml = "technique.toml";
  refused(copyOfExample("key", toml, "height_field = true", "height_field = true\nheigth = 3"), "unknown key 'heigth'");
  refused(copyOfExample("stage", toml, "\"pom_layers.frag\"", "\"pom_layer.frag\""), "no file 'pom_layer.frag'");
  refused(copyOfExample("shadow", toml, "name = \"pom-layers\"", "name = \"pom\""), "is a built-in technique's");
  refused(copyOfExample("range", toml, "min = 1.0\nmax = 4.0\n", ""), "has no range");
  refused(copyOfExample("escape", "pom_layers.frag", "#include \"common/lighting.glsl\"", "#include \"../../etc/passwd\""),
          "pom_layers.frag:10: '../../etc/passwd' leaves");
  refused(copyOfExample("macros", "pom_layers.frag", "REPEAT_LINEAR(if (layerStep(m, dx, dy)) break;)",
                        "for (int i = 0; i < 32; ++i) { if (layerStep(m, dx, dy)) break; }"),
          "REPEAT_LINEAR");
  // A compile error names the user's file and line (pom_layers.frag's line 36), not the
  // assembled source's.
  refused(copyOfExample("glsl", "pom_layers.frag", "  m.layer += m.step;", "  m.layer += m.stepp;"),
          "pom_layers.frag:36");
  refused(path("nowhere"), "does not exist");
  const std::string linked = copyOfExample("linked");
  fs::create_symlink("/etc/hostname", linked + "/outside.glsl");
  refused(linked, "symbolic link");
  // Two folders of one technique, and a folder given to a command that measures nothing.
  const CommandResult twice = runTexbench({"list", "--techniques", kExample, "--techniques", copyOfExample("twin")});
  expectUsageError(twice, "in two folders");
}

}  // namespace texbench::testing
