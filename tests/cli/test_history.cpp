// The history of frame times end to end, as a CI user has it: real runs filed under commits,
// `history changes` finding the commit that slowed pom (and nothing else, and nothing in an
// A/A history), its exit status judging the window, the page written; and the database's
// reliability: an add killed at random points leaves it as it was, two adds at once both land,
// merges know duplicates, and every bad input is one line, exit 2, the file untouched.
#include <gtest/gtest.h>

#include <signal.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <thread>

#include "run_command.hpp"
#include "support/raw_sql.hpp"
#include "support/scratch_dir.hpp"

namespace texbench::testing {
namespace {

namespace fs = std::filesystem;

const std::string kFixture = std::string(TEXBENCH_SOURCE_DIR) + "/tests/data/runs/fixture";

class History : public ScratchDir {
 protected:
  std::string db() const { return path("h.sqlite"); }

  // A tiny real run (the given configs at 48x48), into `out`, by the release build where the
  // tests run under sanitizers (the history commands are what is tested here, and `run` is
  // measured apart; a Debug build's own costs per frame were most of each frame, and noisy),
  // kept to CPU 0 with llvmpipe drawing in its calling thread: the placement docs/ci gives a
  // shared runner, so a test running beside this one moves its numbers less.
  void measure(const std::string& filter, const std::string& out, const std::vector<std::string>& more = {}) {
    const CommandResult r = runBinary(TEXBENCH_COMPILE_BINARY,
                                      with({"run", "--suite", "quick", "--filter", filter, "--size", "48x48",
                                            "--min-time", "0.03", "--max-time", "0.06", "--cpus", "0",
                                            "--lp-threads", "0", "--quiet", "--out", out},
                                           more),
                                      {}, 180);
    ASSERT_EQ(r.exit_code, 0) << r.err;
  }
  void add(const std::vector<std::string>& runs, const std::string& commit) {
    const CommandResult r = runTexbench(with(with({"history", "add", "--db", db(), "--commit", commit}, runs), {}));
    ASSERT_EQ(r.exit_code, 0) << r.err;
  }
  nlohmann::json changes(const std::vector<std::string>& more = {}) {
    const CommandResult r =
        runTexbench(with({"history", "changes", "--db", db(), "--include-busy", "--format", "json"}, more));
    EXPECT_TRUE(r.exit_code == 0 || r.exit_code == 1) << r.err;
    return nlohmann::json::parse(r.out);
  }
  nlohmann::json list(const std::string& file) {
    const CommandResult r = runTexbench({"history", "list", "--db", file, "--format", "json"});
    EXPECT_EQ(r.exit_code, 0) << r.err;
    return r.exit_code == 0 ? nlohmann::json::parse(r.out) : nlohmann::json();
  }
  // A copy of the recorded fixture run with an id of its own: a run that was not measured here,
  // for the tests that need many runs and not their numbers.
  std::string copyFixture(const std::string& name) {
    const fs::path dst = dir_ / name;
    fs::copy(kFixture, dst, fs::copy_options::recursive);
    nlohmann::json meta = readJson((dst / "meta.json").string());
    meta["run_id"] = name;
    std::ofstream((dst / "meta.json").string()) << meta.dump(2);
    return dst.string();
  }
};

// A shaders/ tree like texbench's own with pom slowed: the fragment stage pom shares with steep
// gets the test hook's extra multiply-adds where OCCLUSION (pom's define, no one else's) is set:
// the GLSL a -DTEXBENCH_TEST_EXTRA_ALU=pom:N build compiles, without a second build. N = 1000:
// at this test's 48x48 pom:160 moves pom by 3 to 10%, inside the scatter of runs this short;
// 1000 makes it 2.3 to 2.6 times (measured here).
std::string slowPomShaders(const fs::path& dir) {
  fs::copy(std::string(TEXBENCH_SOURCE_DIR) + "/shaders", dir, fs::copy_options::recursive);
  const std::string file = (dir / "common/steep.frag").string();
  std::string text = slurp(file);
  const std::size_t eol = text.find('\n');
  text.insert(eol + 1, "#ifdef OCCLUSION\n#define TEXBENCH_EXTRA_ALU 1000\n#endif\n");
  std::ofstream(file) << text;
  return dir.string();
}

}  // namespace

TEST_F(History, TwentyCommitsOneSlowedPomFoundThereForPomAloneAndTheAAConfigsFlagNothing) {
  // Twenty commits c01..c20, c11 onwards measured with pom slowed: pom's four configs have a
  // change at c11; phong's and normal's series, whose GLSL never changed, are 20-point A/A
  // histories and must flag nothing. The A/A configs are measured in runs of their own, with the
  // same shaders every time: measured in the same process as a slowed pom, phong drew 7% faster
  // (3.16 against 3.41 ms, six runs each, alternating; normal did not move), a real change of its
  // level that a clean-clone CI run found (phong "improved" at c09), so those runs were no A/A.
  const std::string slow = slowPomShaders(dir_ / "slow-shaders");
  auto name = [](int i) { return std::string(i < 10 ? "c0" : "c") + std::to_string(i); };
  // Measured in a shuffled order (fixed, so every run of the test is alike): the machine's speed
  // changing during the test (a neighbour's load coming and going) lands on commits scattered
  // over both halves instead of standing as a step in commit order. Each commit is measured
  // twice, in two passes, its second run ten places after its first in the order (about 15 s
  // apart): a clean-clone CI run, this test alone on the machine, drew every config 10% slower
  // for the two runs of c20, the newest commit, which a single run a commit makes a change of
  // every series there; two runs a commit pool into one level whose error holds how far apart
  // they landed, so a moment of a slower machine is no longer a commit's level.
  const std::vector<int> order = {7, 14, 3, 19, 11, 1, 16, 9, 20, 5, 12, 2, 18, 8, 15, 4, 13, 10, 17, 6};
  auto run = [&](int i, const std::string& part, int pass) { return path(name(i) + part + "-" + std::to_string(pass)); };
  for (int pass = 0; pass < 2; ++pass) {
    for (std::size_t k = 0; k < order.size(); ++k) {
      const int i = order[(k + 10 * pass) % order.size()];
      measure("^pom:", run(i, "-pom", pass),
              i > 10 ? std::vector<std::string>{"--shaders", slow} : std::vector<std::string>{});
      measure("^(phong|normal):", run(i, "-aa", pass));
    }
  }
  // Filed in one `history add`, each under its own commit: the runs' meta.json say the commit
  // that built them (here named c01..c20, clean), as twenty builds' runs would (one add, not
  // eighty processes: 40 s less under the sanitizers). `--commit` is ARunFiledAsBuilt's and the
  // refusals' to test.
  std::vector<std::string> runs;
  for (int i = 1; i <= 20; ++i) {
    for (int pass = 0; pass < 2; ++pass) {
      for (const std::string part : {"-pom", "-aa"}) {
        const std::string dir = run(i, part, pass);
        nlohmann::json meta = readJson(dir + "/meta.json");
        meta["git_commit"] = name(i);
        meta["git_dirty"] = false;
        meta["git_commit_time"] = "2026-12-" + std::string(i < 10 ? "0" : "") + std::to_string(i) + "T10:00:00Z";
        std::ofstream(dir + "/meta.json") << meta.dump(2);
        runs.push_back(dir);
      }
    }
  }
  const CommandResult filed = runTexbench(with({"history", "add", "--db", db()}, runs));
  ASSERT_EQ(filed.exit_code, 0) << filed.err;

  // Judged at a 15% floor: an A/A config's level moves by up to about 10% between runs of a
  // clean-clone CI machine, this test alone on it (phong 8% faster in both runs of c17..c20,
  // 3.18 against 3.46 ms, those eight runs scattered over the test's minute; every config of
  // c20 10% slower in its one run before each commit was measured twice), a real move of those
  // processes' levels that the default 2% floor rightly reports; pom's change is 2.3 to 2.6
  // times. (The floor's own rule is unit-tested on hand-made series: test_change_points.cpp.)
  const std::vector<std::string> floor = {"--min-change", "0.15"};
  const nlohmann::json j = changes(with({"--since", "c01"}, floor));
  EXPECT_EQ(j["series"], 6);
  EXPECT_EQ(j["points"], 240);
  std::set<std::string> moved;
  for (const auto& c : j["changes"]) {
    EXPECT_EQ(c["technique"], "pom") << c.dump();
    EXPECT_EQ(c["after_commit"], "c11") << c.dump();
    EXPECT_EQ(c["before_commit"], "c10") << c.dump();
    EXPECT_EQ(c["direction"], "regression") << c.dump();
    EXPECT_GT(c["ratio_low"].get<double>(), 1.2) << c.dump();
    EXPECT_LT(c["p_value"].get<double>(), 0.001);
    EXPECT_EQ(c["series_at_commit"], j["changes"].size());
    moved.insert(c["config"].get<std::string>());
  }
  EXPECT_EQ(moved, (std::set<std::string>{"pom:form=unrolled:view=45", "pom:form=dynamic:view=45",
                                          "pom:form=uniform:view=45", "pom:form=const:view=45"}))
      << j.dump(1);
  // The window: the newest commit alone by default (nothing started there); c11 onwards exit 1.
  EXPECT_EQ(runTexbench(with({"history", "changes", "--db", db(), "--include-busy"}, floor)).exit_code, 0);
  const CommandResult since =
      runTexbench(with({"history", "changes", "--db", db(), "--include-busy", "--since", "c11"}, floor));
  EXPECT_EQ(since.exit_code, 1) << since.err;
  EXPECT_NE(since.err.find("4 series regressed"), std::string::npos) << since.err;
  const CommandResult md =
      runTexbench(with({"history", "changes", "--db", db(), "--include-busy", "--since", "c05", "--format", "markdown"}, floor));
  EXPECT_EQ(md.exit_code, 1);
  EXPECT_NE(md.out.find("| c11 | c10 | pom:form=const:view=45 | llvmpipe"), std::string::npos) << md.out;
  EXPECT_EQ(
      runTexbench(with({"history", "changes", "--db", db(), "--include-busy", "--since", "c11", "--config", "^phong"}, floor))
          .exit_code,
      0);

  const nlohmann::json l = list(db());
  EXPECT_EQ(l["runs"].size(), 80u);  // four a commit
  EXPECT_EQ(l["commits"].size(), 20u);
  const CommandResult page = runTexbench({"history", "page", "--db", db(), "--include-busy", "--out", path("page")});
  ASSERT_EQ(page.exit_code, 0) << page.err;
  const std::string html = slurp(path("page/index.html"));
  EXPECT_NE(html.find("\"after_commit\":\"c11\""), std::string::npos);
  EXPECT_NE(html.find("id=\"history-data\""), std::string::npos);
}

TEST_F(History, ARunFiledAsBuiltKeepsItsOwnCommitAndAgainIsADuplicate) {
  // The build under test knows its commit (or says unknown, or modified, outside a clean checkout).
  const std::string run = copyFixture("as-built");
  nlohmann::json meta = readJson(run + "/meta.json");
  meta["git_commit"] = "0123456789ab";
  meta["git_dirty"] = false;
  meta["git_commit_time"] = "2026-12-01T10:00:00+01:00";
  std::ofstream(run + "/meta.json") << meta.dump(2);
  const CommandResult r = runTexbench({"history", "add", run, "--db", db()});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("under 0123456789ab"), std::string::npos) << r.out;
  const CommandResult again = runTexbench({"history", "add", run, "--db", db()});
  EXPECT_EQ(again.exit_code, 0) << again.err;
  EXPECT_NE(again.out.find("is there already"), std::string::npos) << again.out;
  const nlohmann::json l = list(db());
  ASSERT_EQ(l["commits"].size(), 1u);
  EXPECT_EQ(l["commits"][0]["time"], "2026-12-01T10:00:00+01:00");
  EXPECT_EQ(l["points"], 32);
}

TEST_F(History, EveryBadInputIsOneLineExit2AndTheFileUntouched) {
  add({copyFixture("good")}, "c1");
  const std::string before = slurp(db());
  auto edited = [&](const std::string& name, const std::function<void(nlohmann::json&)>& edit) {
    const std::string run = copyFixture(name);
    nlohmann::json meta = readJson(run + "/meta.json");
    edit(meta);
    std::ofstream(run + "/meta.json") << meta.dump(2);
    return run;
  };
  const std::string interrupted = edited("interrupted", [](nlohmann::json& m) { m["status"] = "interrupted"; });
  const std::string running = edited("running", [](nlohmann::json& m) { m["status"] = "running"; });
  const std::string dirty = edited("dirty", [](nlohmann::json& m) {
    m["git_commit"] = "0123456789ab";
    m["git_dirty"] = true;
  });
  const std::string unknown = edited("unknown", [](nlohmann::json& m) { m["git_commit"] = "unknown"; });
  const std::string test_build = edited("test-build", [](nlohmann::json& m) { m["test_extra_alu"] = {{"technique", "pom"}}; });
  const std::string good = copyFixture("good2");
  // A bad run among good ones: nothing of the call is filed.
  expectUsageError(runTexbench({"history", "add", good, interrupted, "--db", db(), "--commit", "c2"}), "not complete");
  expectUsageError(runTexbench({"history", "add", running, "--db", db(), "--commit", "c2"}), "never finished");
  expectUsageError(runTexbench({"history", "add", dirty, "--db", db()}), "modified tree");
  expectUsageError(runTexbench({"history", "add", unknown, "--db", db()}), "give --commit COMMIT");
  expectUsageError(runTexbench({"history", "add", test_build, "--db", db()}), "test-only build");
  expectUsageError(runTexbench({"history", "add", good, "--db", db(), "--commit", "bad name"}), "is not a commit name");
  expectUsageError(runTexbench({"history", "add", path("nothing"), "--db", db(), "--commit", "c2"}), "nothing");
  expectUsageError(runTexbench({"history", "add", good, "--db", path("no/such/dir/h.sqlite"), "--commit", "c2"}), "h.sqlite");
  expectUsageError(runTexbench({"history", "add", good, "--db", dir_.string(), "--commit", "c2"}), "is a directory");
  expectUsageError(runTexbench({"history", "changes", "--db", db(), "--since", "nope"}), "neither a commit of the history nor a date");
  expectUsageError(runTexbench({"history", "changes", "--db", db(), "--config", "("}), "--config");
  expectUsageError(runTexbench({"history", "changes", "--db", db(), "--min-change", "1.5"}), "--min-change");
  expectUsageError(runTexbench({"history", "changes", "--db", db(), "--p-value", "0"}), "--p-value");
  expectUsageError(runTexbench({"history", "changes", "--db", db(), "--format", "xml"}), "--format");
  expectUsageError(runTexbench({"history", "list", "--db", path("absent.sqlite")}), "no history at");
  expectUsageError(runTexbench({"history", "merge", db(), "--db", db()}), "is --db itself");
  EXPECT_EQ(slurp(db()), before);

  // Damage and another schema, by the file's own bytes: a header that is not SQLite's, and
  // user_version (bytes 60..63, big-endian) of a future texbench.
  const std::string garbage = path("garbage.sqlite");
  std::ofstream(garbage) << std::string(8192, 'x');
  expectUsageError(runTexbench({"history", "add", good, "--db", garbage, "--commit", "c2"}), "not a texbench history or is damaged");
  const std::string newer = path("newer.sqlite");
  fs::copy_file(db(), newer);
  {
    std::fstream f(newer, std::ios::in | std::ios::out | std::ios::binary);
    f.seekp(60);
    f.write("\0\0\0\x63", 4);
  }
  expectUsageError(runTexbench({"history", "changes", "--db", newer}), "schema 99; this texbench reads schema 3");
  expectUsageError(runTexbench({"history", "add", good, "--db", newer, "--commit", "c2"}), "use a newer texbench");
}

TEST_F(History, AnAddKilledAtRandomPointsLeavesTheDatabaseAsItWas) {
  add({copyFixture("first")}, "c0");
  std::vector<std::string> runs;
  for (int i = 0; i < 40; ++i) runs.push_back(copyFixture("run" + std::to_string(i)));
  const std::vector<std::string> cmd = with({"history", "add", "--db", db(), "--commit", "c1"}, runs);
  // How long a whole add of the 40 runs takes here, on a copy: the kills land across it.
  fs::copy_file(db(), path("timing.sqlite"));
  const auto t0 = std::chrono::steady_clock::now();
  ASSERT_EQ(runTexbench(with({"history", "add", "--db", path("timing.sqlite"), "--commit", "c1"}, runs)).exit_code, 0);
  const double whole_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  std::uint64_t state = 12345;
  int landed = 0, untouched = 0;
  for (int trial = 0; trial < 8 && landed == 0; ++trial) {
    state = state * 6364136223846793005ull + 1442695040888963407ull;
    const double delay_ms = whole_ms * 0.3 + whole_ms * 0.7 * static_cast<double>(state >> 11) / 9007199254740992.0;
    const int pid = spawnTexbench(cmd);
    std::this_thread::sleep_for(std::chrono::duration<double, std::milli>(delay_ms));
    kill(pid, SIGKILL);
    const int status = waitTexbench(pid, 60);
    const nlohmann::json l = list(db());
    ASSERT_TRUE(l.is_object());
    const std::size_t n = l["runs"].size();
    EXPECT_TRUE(n == 1 || n == 41) << "after a kill at " << delay_ms << " ms: " << n << " runs";
    EXPECT_EQ(l["points"].get<std::size_t>(), n * 32);
    (n == 1 ? untouched : landed) += 1;
    if (status == 0) ++landed;  // it finished before the kill
  }
  EXPECT_GT(untouched, 0) << "every kill came after the add had finished: none tested a half-done add";
}

TEST_F(History, TwoAddsAtOnceBothLandAndAMergeKnowsDuplicates) {
  std::vector<std::string> a, b;
  for (int i = 0; i < 20; ++i) {
    a.push_back(copyFixture("a" + std::to_string(i)));
    b.push_back(copyFixture("b" + std::to_string(i)));
  }
  const int first = spawnTexbench(with({"history", "add", "--db", db(), "--commit", "c1"}, a));
  const int second = spawnTexbench(with({"history", "add", "--db", db(), "--commit", "c2"}, b));
  EXPECT_EQ(waitTexbench(first, 120), 0);
  EXPECT_EQ(waitTexbench(second, 120), 0);
  EXPECT_EQ(list(db())["runs"].size(), 40u);

  // A runner's own file with one run of its own and one already in the main one.
  const std::string runner = path("runner.sqlite");
  ASSERT_EQ(runTexbench({"history", "add", a[0], copyFixture("own"), "--db", runner, "--commit", "c3"}).exit_code, 0);
  const CommandResult m = runTexbench({"history", "merge", runner, "--db", db()});
  ASSERT_EQ(m.exit_code, 0) << m.err;
  EXPECT_NE(m.out.find("merged 1 run"), std::string::npos) << m.out;
  EXPECT_NE(m.out.find("1 were there already"), std::string::npos) << m.out;
  EXPECT_EQ(list(db())["runs"].size(), 41u);
}

TEST_F(History, NothingJudgedInTheWindowIsExitThreeSayingWhy) {
  // Issue 40: a window history changes could judge nothing in is exit 3, never a pass, with the
  // reason: too few commits yet, every point busy, no series measured there.
  add({copyFixture("r1")}, "c1");
  CommandResult r = runTexbench({"history", "changes", "--db", db()});
  EXPECT_EQ(r.exit_code, 3) << r.err;
  EXPECT_NE(r.err.find("nothing was judged in the window (the newest commit, c1): every series measured there "
                       "has fewer than 3 commits"),
            std::string::npos)
      << r.err;
  EXPECT_NE(r.out.find("nothing was judged in the window"), std::string::npos) << "the report says it too: " << r.out;
  add({copyFixture("r2")}, "c2");
  add({copyFixture("r3")}, "c3");
  EXPECT_EQ(runTexbench({"history", "changes", "--db", db()}).exit_code, 0) << "three commits: judged, no change";
  // The newest commit's points all measured busy: left out, so nothing there to judge.
  add({copyFixture("r4")}, "c4");
  rawSql(db(), "UPDATE points SET busy = 1 WHERE run = (SELECT id FROM runs WHERE commit_id = 'c4')");
  r = runTexbench({"history", "changes", "--db", db()});
  EXPECT_EQ(r.exit_code, 3) << r.err;
  EXPECT_NE(r.err.find("every point there (32) was measured busy on its own CPUs"), std::string::npos) << r.err;
  EXPECT_EQ(runTexbench({"history", "changes", "--db", db(), "--include-busy"}).exit_code, 0) << "taken: judged";
  const nlohmann::json j = changes();
  EXPECT_TRUE(j["judged"].get<bool>());
  // A --config that selects no series measured there.
  r = runTexbench({"history", "changes", "--db", db(), "--config", "^nothing-like-it$", "--since", "c1"});
  EXPECT_EQ(r.exit_code, 3) << r.err;
  EXPECT_NE(r.err.find("no series was measured at those commits"), std::string::npos) << r.err;
  const CommandResult busy_json = runTexbench({"history", "changes", "--db", db(), "--format", "json"});
  EXPECT_EQ(busy_json.exit_code, 3);
  const nlohmann::json b = nlohmann::json::parse(busy_json.out);
  EXPECT_FALSE(b["judged"].get<bool>());
  EXPECT_EQ(b["window_busy_left_out"], 32);  // the fixture's 32 configs
  EXPECT_NE(b["unjudged_reason"].get<std::string>().find("measured busy"), std::string::npos);
}

TEST_F(History, AValueBeyondWhatItCanBeIsRefusedByEveryReaderNamingItsRowAndColumn) {
  // Issue 47, finding 20: other_cpu_own 1e308 was read as a load (`changes` exit 3, `page` exit
  // 0). Every command that reads the file refuses it with one line naming the file, the column
  // and the row, exit 2; and the file is left as it was.
  add({copyFixture("r1")}, "c1");
  const std::string good = path("good.sqlite");
  fs::copy_file(db(), good);
  auto damaged = [&](const std::string& name, const std::string& sql) {
    const std::string file = path(name + ".sqlite");
    fs::copy_file(good, file);
    rawSql(file, sql);
    return file;
  };
  const std::string far = damaged("far", "UPDATE points SET other_cpu_own = 1e308");
  const std::string before = slurp(far);
  const std::string row = "points.other_cpu_own of config ";
  expectUsageError(runTexbench({"history", "changes", "--db", far}), row);
  expectUsageError(runTexbench({"history", "page", "--db", far, "--out", path("page")}), row);
  expectUsageError(runTexbench({"history", "list", "--db", far}), row);
  expectUsageError(runTexbench({"history", "check", "--db", far}), row);
  expectUsageError(runTexbench({"history", "merge", far, "--db", path("into.sqlite")}), row);
  expectUsageError(runTexbench({"history", "add", copyFixture("r2"), "--db", far, "--commit", "c2"}), row);
  EXPECT_EQ(slurp(far), before);
  EXPECT_FALSE(fs::exists(path("page/index.html")));
  const CommandResult r = runTexbench({"history", "changes", "--db", far});
  EXPECT_NE(r.err.find(far + " is damaged: points.other_cpu_own of config "), std::string::npos) << r.err;
  EXPECT_NE(r.err.find(" of run r1 holds '1.0e+308' where a load of -1 (unknown) or 0 to twice its stack's cores belongs"),
            std::string::npos)
      << r.err;

  // The fixture's machine has 2 cores: up to 4 is a load it can record, 4.5 is not (nor on a
  // stack whose cores are unknown: 2^20 bounds it then, and 1e7 is past it).
  EXPECT_EQ(runTexbench({"history", "check", "--db", damaged("four", "UPDATE points SET other_cpu = 4, other_cpu_own = 4")})
                .exit_code,
            0);
  expectUsageError(runTexbench({"history", "changes", "--db", damaged("over", "UPDATE points SET other_cpu = 4.5")}),
                   "points.other_cpu of config");
  expectUsageError(
      runTexbench({"history", "changes", "--db",
                   damaged("nocores", "UPDATE stacks SET key = json_remove(key, '$.cores'); UPDATE points SET other_cpu_own = 1e7")}),
      "points.other_cpu_own of config");
  // The same class, column by column: negative, non-finite, beyond an int, beyond what it can be.
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"UPDATE points SET load_avg = 1e300", "points.load_avg of config"},
      {"UPDATE points SET other_cpu = -5", "points.other_cpu of config"},
      {"UPDATE points SET median_ms = 1e308, ci_high_ms = 1e308", "points.median_ms of config"},
      {"UPDATE points SET ci_high_ms = 1e999", "points.ci_high_ms of config"},
      {"UPDATE points SET repetitions = 4294967297", "points.repetitions of config"},
      {"UPDATE points SET frames = -3", "points.frames of config"},
      {"UPDATE points SET compile_ms = 1e308", "points.compile_ms of config"},
      {"UPDATE points SET fragments = 2.5", "points.fragments of config"},
      {"UPDATE points SET steps_linear_mean = 1e300", "points.steps_linear_mean of config"},
      {"UPDATE runs SET configs = 4294967328", "runs.configs of run r1"},
      {"UPDATE stacks SET key = json_set(key, '$.cores', 'x')", "stacks.key of stack 1"},
  };
  for (std::size_t i = 0; i < cases.size(); ++i) {
    const std::string file = damaged("case" + std::to_string(i), cases[i].first);
    expectUsageError(runTexbench({"history", "changes", "--db", file}), cases[i].second);
    expectUsageError(runTexbench({"history", "page", "--db", file, "--out", path("page")}), cases[i].second);
  }

  // history add files nothing a reader would refuse: a run whose results.csv says a compile of
  // 1e308 ms is refused by the run reader itself (its bounds are the history's), and nothing of
  // it is filed (the recorded fixture predates the load columns; compile_ms is read the same way).
  const std::string run = copyFixture("loaded");
  {
    std::vector<std::vector<std::string>> rows = readCsv(run + "/results.csv");
    const std::size_t c = col(rows[0], "compile_ms");
    std::ofstream out(run + "/results.csv");
    for (std::size_t i = 0; i < rows.size(); ++i) {
      if (i > 0 && !rows[i][c].empty()) rows[i][c] = "1e308";
      for (std::size_t k = 0; k < rows[i].size(); ++k) {
        const std::string& v = rows[i][k];
        const bool quote = v.find_first_of(",\"") != std::string::npos;
        std::string q;
        for (char ch : v) q += ch == '"' ? std::string("\"\"") : std::string(1, ch);
        out << (k ? "," : "") << (quote ? "\"" + q + "\"" : v);
      }
      out << '\n';
    }
  }
  const std::string kept = slurp(good);
  expectUsageError(runTexbench({"history", "add", run, "--db", good, "--commit", "c2"}),
                   "column 'compile_ms' holds '1e308', not a compile time");
  EXPECT_EQ(slurp(good), kept);
  EXPECT_EQ(list(good)["runs"].size(), 1u);
}

TEST_F(History, CheckReadsTheFileWholeWithoutWritingIt) {
  // Issue 47, finding 16's check: what the gate asks before it builds or measures.
  add({copyFixture("r1")}, "c1");
  const CommandResult ok = runTexbench({"history", "check", "--db", db()});
  EXPECT_EQ(ok.exit_code, 0) << ok.err;
  EXPECT_EQ(lines(ok.out), std::vector<std::string>{"history: " + db() +
                                                    " is a texbench history of schema 3: 1 run, 32 points, every value "
                                                    "as texbench writes it"});
  const std::string garbage = path("garbage.sqlite");
  std::ofstream(garbage) << std::string(8192, 'x');
  expectUsageError(runTexbench({"history", "check", "--db", garbage}), "not a texbench history or is damaged");
  const std::string newer = path("newer.sqlite");
  fs::copy_file(db(), newer);
  rawSql(newer, "PRAGMA user_version = 4");
  expectUsageError(runTexbench({"history", "check", "--db", newer}), "is a history of schema 4; this texbench reads schema 3 and older");
  expectUsageError(runTexbench({"history", "check", "--db", path("absent.sqlite")}), "no history at");
  // An older schema is taken (the next write brings it forward) and left as it is.
  const std::string older = path("older.sqlite");
  fs::copy_file(db(), older);
  rawSql(older, "ALTER TABLE points DROP COLUMN other_cpu_own; PRAGMA user_version = 2");
  const std::string before = slurp(older);
  const CommandResult old = runTexbench({"history", "check", "--db", older});
  EXPECT_EQ(old.exit_code, 0) << old.err;
  EXPECT_NE(old.out.find("schema 2 (the next write brings it forward to 3)"), std::string::npos) << old.out;
  EXPECT_EQ(slurp(older), before);
  const std::string empty = path("empty.sqlite");
  std::ofstream(empty).close();
  const CommandResult e = runTexbench({"history", "check", "--db", empty});
  EXPECT_EQ(e.exit_code, 0) << e.err;
  EXPECT_NE(e.out.find("an empty file"), std::string::npos) << e.out;
  EXPECT_EQ(fs::file_size(empty), 0u);
}

TEST_F(History, TheDocsQuoteTheSchemaThisTexbenchReads) {
  // Issue 47, finding 19: docs/commands/history.md said schema "2 today" and quoted "reads schema
  // 2 and older" while the binary reads 3. The schema it names is the binary's, and the refusal
  // it quotes is the binary's own line for a file of the next schema.
  // Markdown wraps its lines: every run of white space read as one space.
  std::string doc;
  for (const char c : slurp(std::string(TEXBENCH_SOURCE_DIR) + "/docs/commands/history.md")) {
    const bool space = c == ' ' || c == '\n';
    if (!space || doc.empty() || doc.back() != ' ') doc += space ? ' ' : c;
  }
  add({copyFixture("r1")}, "c1");
  const std::string newer = path("newer.sqlite");
  fs::copy_file(db(), newer);
  rawSql(newer, "PRAGMA user_version = 4");
  const CommandResult r = runTexbench({"history", "list", "--db", newer});
  expectUsageError(r, "is a history of schema 4; this texbench reads schema 3 and older: use a newer texbench");
  EXPECT_NE(doc.find("is a history of schema 4; this texbench reads schema 3 and older: use a newer texbench"),
            std::string::npos);
  EXPECT_NE(doc.find("is the schema (3 today)"), std::string::npos);
  EXPECT_EQ(doc.find("2 today"), std::string::npos);
  EXPECT_EQ(doc.find("reads schema 2 and older"), std::string::npos);
}

}  // namespace texbench::testing
