// Issue 42's seventeen findings of an independent probe of the history databases, the compile
// gate, technique folders, --shaders trees and the scripts (the scripts' own in
// tests/scripts/test_gate.sh and test_bisect.sh), each as it was found and the class around it:
// before the issue each of these exited 0 on bad input, kept nothing, passed a gate that judged
// nothing, or answered in a library's words. Each test names its finding's number.
#include <gtest/gtest.h>

#include <sys/stat.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "run_command.hpp"
#include "support/raw_sql.hpp"
#include "support/scratch_dir.hpp"

namespace texbench::testing {
namespace {

namespace fs = std::filesystem;

const std::string kCompileBaseline = std::string(TEXBENCH_SOURCE_DIR) + "/reports/baselines/compile/quick";

class HardeningThird : public ScratchDir {
 protected:
  // The recorded fixture run filed under c1 in a new history; its path.
  std::string history(const std::string& name = "h.sqlite") {
    const std::string db = path(name);
    const CommandResult r = runTexbench({"history", "add", TEXBENCH_RUN_FIXTURE, "--db", db, "--commit", "c1"});
    EXPECT_EQ(r.exit_code, 0) << r.err;
    return db;
  }
  // A hand edit, as the probe made them, through SQLite itself.
  static void sql(const std::string& file, const std::string& text) { rawSql(file, text); }
  // The recorded compile run of the quick suite on every target (the gate's baseline), its
  // first target's rows alone: a whole compile run, small enough for a sanitizer build.
  std::string compileRun(const std::string& name) {
    const std::string dir = path(name);
    fs::create_directories(dir);
    fs::copy_file(kCompileBaseline + "/meta.json", dir + "/meta.json");
    std::stringstream in(slurp(kCompileBaseline + "/compile.csv"));
    std::string line, out;
    std::getline(in, line);
    out = line + "\n";
    while (std::getline(in, line))
      if (line.find(",ivb,intel,") != std::string::npos) out += line + "\n";
    write(name + "/compile.csv", out);
    // compile.json of the same rows (every reader reads it beside compile.csv: issue 47).
    nlohmann::json doc = readJson(kCompileBaseline + "/compile.json");
    nlohmann::json kept = nlohmann::json::array();
    for (const auto& row : doc["rows"])
      if (row["target"] == "ivb") kept.push_back(row);
    doc["rows"] = kept;
    write(name + "/compile.json", doc.dump());
    return dir;
  }
  static void replaceIn(const std::string& file, const std::string& from, const std::string& to) {
    std::string text = slurp(file);
    const std::size_t at = text.find(from);
    ASSERT_NE(at, std::string::npos) << from << " in " << file;
    text.replace(at, from.size(), to);
    std::ofstream(file, std::ios::binary) << text;
  }
  // A technique folder copied from a built-in by texbench new-technique.
  std::string folder(const std::string& name, const std::string& from) {
    const std::string dir = path(name);
    const CommandResult r = runTexbench({"new-technique", "mine-" + name, "--from", from, "--out", dir});
    EXPECT_EQ(r.exit_code, 0) << r.err;
    return dir;
  }
  // The folder's manifest with `line` put before its first [[pass]] (inside that pass) or at the top.
  static void manifestLine(const std::string& dir, const std::string& line, bool in_pass) {
    if (in_pass) {
      replaceIn(dir + "/technique.toml", "[[pass]]\n", "[[pass]]\n" + line + "\n");
    } else {
      const std::string text = slurp(dir + "/technique.toml");
      const std::size_t at = text.find("\nname = ");
      std::ofstream(dir + "/technique.toml", std::ios::binary) << text.substr(0, at + 1) << line << "\n" << text.substr(at + 1);
    }
  }
  static CommandResult listFolder(const std::string& dir) { return runTexbench({"list", "--techniques", dir}); }
};

TEST_F(HardeningThird, F01AnEmptyDbIsRefusedNotATemporaryDatabase) {
  expectUsageError(runTexbench({"history", "add", TEXBENCH_RUN_FIXTURE, "--db", "", "--commit", "c1"}), "--db");
  // The class: every command's every option given '' (here a path, a name, a filter).
  for (const std::vector<std::string>& args :
       {std::vector<std::string>{"history", "list", "--db", ""}, {"run", "--out", ""}, {"compile", "--targets-from", ""},
        {"list", "--techniques", ""}, {"compare", "", path("x")}, {"run", "--shaders", ""}})
    expectUsageError(runTexbench(args), "is given an empty value");
}

TEST_F(HardeningThird, F02ACompileGateOverAHeaderAloneIsRefusedOnEitherSide) {
  const std::string good = compileRun("good"), bad = compileRun("bad");
  write("bad/compile.csv", slurp(good + "/compile.csv").substr(0, slurp(good + "/compile.csv").find('\n') + 1));
  // No rows at all is no whole compile run for every reader, the gate's current side included
  // since issue 47 (before, exit 1 with every config gone there and exit 2 on the base side).
  for (const std::vector<std::string>& args : {std::vector<std::string>{"compare", good, bad}, {"compare", bad, good},
                                               {"claims", bad}, {"compile", "--targets-from", bad, "--out", path("o")}})
    expectUsageError(runTexbench(args), "holds no rows: not a whole compile run");
}

TEST_F(HardeningThird, F03ADamagedCompileMetaIsOneLineForCompareAndClaims) {
  const std::string good = compileRun("good");
  for (const auto& [name, text] : std::vector<std::pair<std::string, std::string>>{{"empty", ""}, {"nan", "NaN\n"}}) {
    const std::string dir = compileRun(name);
    write(name + "/meta.json", text);
    for (const std::vector<std::string>& args : {std::vector<std::string>{"compare", good, dir}, {"claims", dir}}) {
      const CommandResult r = runTexbench(args);
      expectUsageError(r, dir + "/meta.json");
      EXPECT_EQ(r.err.find("json.exception"), std::string::npos) << r.err;
    }
  }
}

TEST_F(HardeningThird, F04ADirectoryWithoutCompileCsvIsNotCalledATimingRun) {
  const std::string good = compileRun("good");
  fs::create_directories(path("none"));
  fs::copy_file(good + "/meta.json", path("none/meta.json"));
  expectUsageError(runTexbench({"compare", good, path("none")}), "holds neither compile.csv nor results.csv");
  // A compile.csv that is a FIFO is named as such, not taken for its absence.
  const std::string fifo = compileRun("fifo");
  fs::remove(fifo + "/compile.csv");
  ASSERT_EQ(::mkfifo((fifo + "/compile.csv").c_str(), 0600), 0);
  expectUsageError(runTexbench({"compare", good, fifo}), "is a FIFO");
}

TEST_F(HardeningThird, F05ADefineThatIsNotOneLineOfGlslIsRefusedAtLoadNamingTheManifest) {
  int made = 0;
  for (const std::string& value : {std::string("\"\\u0000\""), std::string("\"/*\""), std::string("\"1 // x\""),
                                   std::string("\"\\u00e9\""),
                                   std::string("\"1 \\\\\"")}) {
    const std::string dir = folder("d" + std::to_string(++made), "phong");
    manifestLine(dir, "defines = { A = " + value + " }", true);
    expectUsageError(listFolder(dir), "technique.toml:");
  }
}

TEST_F(HardeningThird, F06ManifestValuesThatLoadedButShouldNotAreRefused) {
  struct Case {
    std::string from, line, needle;
    bool in_pass;
  };
  int made = 0;
  for (const Case& c : std::vector<Case>{
           {"phong", "min_gl = \"\"", "min_gl \"\"", false},
           {"phong", "forms = []", "the pass's forms is empty", true},
           {"phong", "defines = { A = 1 }", "must be a string in quotes", true},
           {"steep", "forms = [\"one-pass\"]", "loop forms only", false},
           {"steep", "forms = [\"none\"]", "loop forms only", false}}) {
    const std::string dir = folder("c" + std::to_string(++made), c.from);
    if (c.line.starts_with("forms = [\"")) {
      std::string text = slurp(dir + "/technique.toml");
      const std::size_t at = text.find("\nforms = ");
      ASSERT_NE(at, std::string::npos);
      text.replace(at + 1, text.find('\n', at + 1) - at - 1, c.line);
      std::ofstream(dir + "/technique.toml", std::ios::binary) << text;
    } else {
      manifestLine(dir, c.line, c.in_pass);
    }
    expectUsageError(listFolder(dir), c.needle);
  }
  // The GLSL's own lines: text after an include's name, a #version GLSL lacks or above min_gl.
  const std::string inc = folder("inc", "steep");
  write("inc/x.glsl", "// nothing\n");
  replaceIn(inc + "/steep.frag", "\n", "\n#include \"x.glsl\" extra\n");
  expectUsageError(listFolder(inc), "nothing after it; 'extra' follows");
  for (const auto& [version, needle] : std::vector<std::pair<std::string, std::string>>{
           {"#version 100", "is not a desktop GLSL version"},
           {"#version 9999", "is not a desktop GLSL version"},
           {"#version 450 core", "set min_gl = \"4.5\""}}) {
    const std::string dir = folder("v" + std::to_string(version.size()), "steep");
    replaceIn(dir + "/steep.frag", "#version 330 core", version);
    expectUsageError(listFolder(dir), needle);
  }
  // The re-probe's variants: a GL version there never was, a stage of no bytes.
  const std::string gl35 = folder("gl35", "phong");
  manifestLine(gl35, "min_gl = \"3.5\"", false);
  expectUsageError(listFolder(gl35), "min_gl \"3.5\" is not a GL version");
  const std::string empty = folder("empty", "steep");
  write("empty/steep.frag", "");
  expectUsageError(listFolder(empty), "steep.frag:1: a stage's first line must be its #version");
}

TEST_F(HardeningThird, F07ALinkIsNamedByItsOwnNameInFoldersAndShadersTrees) {
  const std::string dir = folder("t", "steep");
  fs::create_directories(path("t0"));
  fs::rename(dir + "/steep.frag", path("t0/steep.frag"));
  fs::create_symlink("../t0/steep.frag", dir + "/steep.frag");
  const CommandResult r = listFolder(dir);
  expectUsageError(r, dir + "/steep.frag is a symbolic link; a technique folder");
  EXPECT_EQ(r.err.find("t0"), std::string::npos) << r.err;
  fs::copy(std::string(TEXBENCH_SOURCE_DIR) + "/shaders", path("tree"), fs::copy_options::recursive);
  fs::create_symlink("/etc/passwd", path("tree/common/evil.glsl"));
  const CommandResult t = runTexbench({"run", "--shaders", path("tree"), "--suite", "quick", "--out", path("o")});
  expectUsageError(t, path("tree") + "/common/evil.glsl is a symbolic link; a --shaders tree holds plain files");
  EXPECT_EQ(t.err.find("passwd"), std::string::npos) << t.err;
  EXPECT_FALSE(fs::exists(path("o")));
}

TEST_F(HardeningThird, F08AnIncludePastTheDepthLimitSaysTheLimit) {
  const std::string dir = folder("deep", "steep");
  fs::create_directories(dir + "/d/d/d/d/d");
  write("deep/d/d/d/d/d/x.glsl", "// too deep\n");
  replaceIn(dir + "/steep.frag", "\n", "\n#include \"d/d/d/d/d/x.glsl\"\n");
  expectUsageError(listFolder(dir), "is nested deeper than the 4 folders");
  // The same in a --shaders tree's common/, named by the tree's own path.
  fs::copy(std::string(TEXBENCH_SOURCE_DIR) + "/shaders", path("tree"), fs::copy_options::recursive);
  fs::create_directories(path("tree/common/d/d/d/d/d"));
  write("tree/common/d/d/d/d/d/x.glsl", "// too deep\n");
  replaceIn(path("tree/common/shade.frag"), "\nvoid main", "\n#include \"common/d/d/d/d/d/x.glsl\"\nvoid main");
  expectUsageError(runTexbench({"list", "--techniques", dir}, {}), "is nested deeper");
  const CommandResult t = runTexbench({"run", "--shaders", path("tree"), "--suite", "quick", "--filter", "^phong:",
                                       "--size", "16x16", "--quiet", "--out", path("o")});
  expectUsageError(t, path("tree") + "/common/shade.frag:");
  EXPECT_NE(t.err.find("is nested deeper than the 4 folders texbench reads of " + path("tree") + "/common/"),
            std::string::npos) << t.err;
}

TEST_F(HardeningThird, F09ADeviceOrAFifoIsNoHistoryAndNothingIsWrittenBesideIt) {
  for (const std::string& device : {"/dev/null", "/dev/full"}) {
    expectUsageError(runTexbench({"history", "list", "--db", device}), device + " is a character device");
    expectUsageError(runTexbench({"history", "add", TEXBENCH_RUN_FIXTURE, "--db", device, "--commit", "c1"}),
                     "not a history file");
  }
  EXPECT_FALSE(fs::exists("/dev/null-journal"));
  ASSERT_EQ(::mkfifo(path("fifo").c_str(), 0600), 0);
  expectUsageError(runTexbench({"history", "changes", "--db", path("fifo")}), "is a FIFO");
  fs::create_symlink(path("nothing"), path("dangling"));
  expectUsageError(runTexbench({"history", "add", TEXBENCH_RUN_FIXTURE, "--db", path("dangling"), "--commit", "c1"}),
                   "symbolic link to nothing");
  expectUsageError(runTexbench({"history", "add", TEXBENCH_RUN_FIXTURE, "--db", path("none/h.sqlite"), "--commit", "c1"}),
                   "no directory");
  EXPECT_FALSE(fs::exists(path("nothing")));
  // The class: every option a command writes to. A device, a FIFO or a link to nothing is named
  // as what it is, and nothing is made beside it (an image's temporary in /dev).
  expectUsageError(runTexbench({"run", "--suite", "quick", "--out", "/dev/null"}), "--out /dev/null is a character device");
  expectUsageError(runTexbench({"merge", TEXBENCH_RUN_FIXTURE, "--out", path("fifo")}), "--out " + path("fifo") + " is a FIFO");
  // (compile by the release build, as the compile tests do: a sanitizer build refuses the drm-shim
  // targets before it looks at --out.)
  expectUsageError(runBinary(TEXBENCH_COMPILE_BINARY, {"compile", "--targets", "ivb", "--out", path("dangling")}),
                   "symbolic link to nothing");
  expectUsageError(runTexbench({"render", "--technique", "phong", "--size", "16x16", "--out", "/dev/null"}),
                   "/dev/null is a character device");
  for (const auto& e : fs::directory_iterator("/dev"))
    EXPECT_EQ(e.path().filename().string().find(".null.tmp"), std::string::npos) << e.path();
}

TEST_F(HardeningThird, F10AnEmptyCommitIsRefusedAsADashIs) {
  const std::string db = path("h.sqlite");
  expectUsageError(runTexbench({"history", "add", TEXBENCH_RUN_FIXTURE, "--db", db, "--commit", ""}), "--commit");
  EXPECT_FALSE(fs::exists(db));
}

TEST_F(HardeningThird, F11EveryHandEditedColumnIsDamageForEveryReaderAndForAdd) {
  const std::string clean = history();
  struct Edit {
    std::string sql, needle;
  };
  for (const Edit& e : std::vector<Edit>{{"UPDATE points SET frames = -5", "points.frames"},
                                         {"UPDATE points SET busy = 7", "points.busy"},
                                         {"UPDATE points SET fragments = 'x'", "points.fragments"},
                                         {"UPDATE points SET repetitions = 0", "points.repetitions"},
                                         {"UPDATE commits SET time = 'garbage'", "commits.time"},
                                         {"UPDATE commits SET time = 12345", "commits.time"},
                                         {"UPDATE runs SET date = 'not a date'", "runs.date"},
                                         {"UPDATE runs SET commit_given = 2", "runs.commit_given"},
                                         {"UPDATE stacks SET key = 'not json'", "stacks.key"},
                                         {"UPDATE series SET config = '' WHERE id = 1", "series.config"}}) {
    const std::string db = path("edited.sqlite");
    fs::copy_file(clean, db, fs::copy_options::overwrite_existing);
    sql(db, e.sql);
    const auto before = fs::file_size(db);
    for (const std::vector<std::string>& args :
         {std::vector<std::string>{"history", "list", "--db", db}, {"history", "changes", "--db", db},
          {"history", "page", "--db", db, "--out", path("page")},
          {"history", "add", TEXBENCH_RUN_FIXTURE, "--db", db, "--commit", "c2"}}) {
      const CommandResult r = runTexbench(args);
      expectUsageError(r, "is damaged: " + e.needle);
    }
    EXPECT_EQ(fs::file_size(db), before) << e.sql << ": add appended to a damaged history";
    EXPECT_FALSE(fs::exists(path("page"))) << e.sql;
  }
  // The re-probe's variants: references to rows that are not there, a table dropped, tables
  // without a schema number; each damage for list and for add alike.
  for (const auto& [edit, needle] : std::vector<std::pair<std::string, std::string>>{
           {"UPDATE points SET series = 999 WHERE series = 1", "a row of points refers to a row of series"},
           {"UPDATE runs SET commit_id = 'nosuch'", "a row of runs refers to a row of commits"},
           {"DROP TABLE points", "no such table: points"},
           {"PRAGMA user_version = 0", "holds tables but no schema number"}}) {
    const std::string db = path("linked.sqlite");
    fs::copy_file(clean, db, fs::copy_options::overwrite_existing);
    sql(db, edit);
    expectUsageError(runTexbench({"history", "list", "--db", db}), needle);
    expectUsageError(runTexbench({"history", "add", TEXBENCH_RUN_FIXTURE, "--db", db, "--commit", "c2"}), needle);
  }
  expectUsageError(runTexbench({"history", "list", "--db", clean, "--repo", path("no-such-checkout")}), "--repo");
}

TEST_F(HardeningThird, F12AHugeNumberIsShownBounded) {
  const std::string db = history();
  sql(db, "UPDATE points SET ci_low_ms = 1e308 WHERE series = 1");
  const CommandResult r = runTexbench({"history", "list", "--db", db});
  expectUsageError(r, "points.ci_low_ms");
  EXPECT_LT(r.err.size(), 300u) << r.err;
  // A median of 1e308 ms is no frame time (issue 47 bounds every column by what it can be, an
  // hour for a time): refused by every reader, the value shown bounded, never 309 digits.
  sql(db, "UPDATE points SET median_ms = 1e308, ci_low_ms = 1e308, ci_high_ms = 1e308 WHERE series = 1");
  for (const std::string& command : {"list", "changes"}) {
    const CommandResult refused = runTexbench({"history", command, "--db", db});
    expectUsageError(refused, "1.0e+308");
    EXPECT_LT(refused.err.size(), 400u) << refused.err;
  }
}

TEST_F(HardeningThird, F13CompileContentTheReadersTookSilentlyIsRefused) {
  const std::string good = compileRun("good");
  const std::string csv = slurp(good + "/compile.csv");
  const std::string header = csv.substr(0, csv.find('\n') + 1), body = csv.substr(header.size());
  const std::string first = body.substr(0, body.find('\n') + 1);
  struct Case {
    std::string name, text, needle;
  };
  std::string no_instructions = csv;
  {
    // The first ok row with its instructions emptied (its 11th field).
    std::size_t row = no_instructions.find(",ok,");
    row = no_instructions.rfind('\n', row) + 1;
    std::size_t at = row;
    for (int i = 0; i < 10; ++i) at = no_instructions.find(',', at) + 1;
    no_instructions.erase(at, no_instructions.find(',', at) - at);
  }
  std::string unnamed = header + body.substr(body.find(','));
  for (const Case& c : std::vector<Case>{{"twice", header + body + body, "again, first at line 2"},
                                         {"zzz", header + first.substr(0, first.find(",ivb,")) + ",zzz," +
                                                     first.substr(first.find(",ivb,") + 5),
                                          "target 'zzz' is not one texbench compiles for"},
                                         {"notarget", header + first.substr(0, first.find(",ivb,")) + ",," +
                                                          first.substr(first.find(",ivb,") + 5),
                                          "target '' is not one"},
                                         {"noinstr", no_instructions, "an ok row with no instructions"},
                                         {"noname", unnamed, "a row with no config name"}}) {
    const std::string dir = compileRun(c.name);
    write(c.name + "/compile.csv", c.text);
    expectUsageError(runTexbench({"compare", good, dir}), c.needle);
    expectUsageError(runTexbench({"claims", dir}), c.needle);
  }
  for (const auto& [name, from, to, needle] : std::vector<std::tuple<std::string, std::string, std::string, std::string>>{
           {"kind", "\"kind\": \"compile\"", "\"kind\": \"run\"", "not \"compile\""},
           {"running", "\"status\": \"complete\"", "\"status\": \"running\"", "not a finished"}}) {
    const std::string dir = compileRun(name);
    replaceIn(dir + "/meta.json", from, to);
    expectUsageError(runTexbench({"compare", good, dir}), needle);
    expectUsageError(runTexbench({"claims", dir}), needle);
    expectUsageError(runTexbench({"compile", "--targets-from", dir, "--out", path("o")}), needle);
  }
  // The re-probe's variants: no kind, rows of a target meta.json does not name, a form texbench lacks.
  const std::string nokind = compileRun("nokind");
  replaceIn(nokind + "/meta.json", "\"kind\": \"compile\",", "");
  expectUsageError(runTexbench({"claims", nokind}), "says no kind");
  const std::string other = compileRun("other");
  replaceIn(other + "/meta.json", "\"target\": \"ivb\"", "\"target\": \"hsw-not\"");
  expectUsageError(runTexbench({"claims", other}), "is not one texbench compiles for");
  const std::string form = compileRun("form");
  std::string text = slurp(form + "/compile.csv");
  const std::size_t at = text.find(",unrolled,");
  ASSERT_NE(at, std::string::npos);
  write("form/compile.csv", text.replace(at, 10, ",nosuch,"));
  expectUsageError(runTexbench({"compare", good, form}), "form 'nosuch' is not one of texbench's forms");
}

TEST_F(HardeningThird, F17ARootFolderAndATreesBrokenBuiltInAreRefusedAtStart) {
  // TEXBENCH_TECHNIQUES=/ is a folder without technique.toml: refused before a byte is read.
  expectUsageError(runTexbench({"list"}, {{"TEXBENCH_TECHNIQUES", "/"}}), "technique folder '/' has no technique.toml");
  expectUsageError(runTexbench({"list"}, {{"TEXBENCH_TECHNIQUES", ""}}), "TEXBENCH_TECHNIQUES is set but empty");
  // A GLSL error in a --shaders tree's built-in is the user's, found before anything is measured.
  fs::copy(std::string(TEXBENCH_SOURCE_DIR) + "/shaders", path("tree"), fs::copy_options::recursive);
  replaceIn(path("tree/common/shade.frag"), "\nvoid main", "\nthis is not glsl;\nvoid main");
  const CommandResult r = runTexbench({"run", "--shaders", path("tree"), "--suite", "quick", "--filter", "^phong:",
                                       "--size", "16x16", "--min-time", "0.01", "--max-time", "0.02", "--quiet",
                                       "--out", path("o")},
                                      {}, 120);
  expectUsageError(r, path("tree") + "/common/shade.frag:");
  EXPECT_NE(r.err.find("the --shaders tree"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace texbench::testing
