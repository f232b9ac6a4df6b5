// `texbench ab`: both sides launched in pairs taking turns into DIR/base and DIR/current, one
// side's flags changed alone, a baseline with another suite caught, and the bad inputs; then
// `texbench compare` judging the two as pairs.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <signal.h>
#include <sys/stat.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include "run_command.hpp"
#include "support/scratch_dir.hpp"

namespace texbench::testing {
namespace {

namespace fs = std::filesystem;

const std::vector<std::string> kAbFast = {"--size", "48x48", "--min-time", "0.05", "--max-time", "0.15"};

class Ab : public ScratchDir {
 protected:
  CommandResult ab(std::vector<std::string> args, bool quiet = true) {
    args.insert(args.begin(), {"ab", "--base-exe", TEXBENCH_BINARY});
    args.insert(args.end(), kAbFast.begin(), kAbFast.end());
    if (quiet) args.push_back("--quiet");
    return runTexbench(args, {}, 300);
  }
  // ab of `suite` with another baseline (a wrapper standing in for another build), two pairs
  // exactly, each config sampled `min_time` to `max_time` seconds a launch.
  CommandResult abWithBase(const std::string& base_exe, const std::string& suite, const std::string& min_time,
                           const std::string& max_time, bool quiet = true) {
    std::vector<std::string> args{"ab", "--base-exe", base_exe, "--suite", suite, "--out", path("ab"),
                                  "--repetitions", "2", "--max-repetitions", "2", "--size", "48x48",
                                  "--min-time", min_time, "--max-time", max_time};
    if (quiet) args.push_back("--quiet");
    return runTexbench(args, {}, 180);
  }
  // A wrapper around this texbench standing in for another build: its `ab --help` lacks
  // `hidden` (the flag a feature came with, as in a build older than it; "" hides nothing), and
  // with `args_log` it appends every invocation's arguments there, a line each.
  std::string wrappedTexbench(const std::string& name, const std::string& hidden, const std::string& args_log = "") {
    std::string script = "#!/bin/sh\n";
    if (!hidden.empty())
      script += std::string("if [ \"$1 $2\" = \"ab --help\" ]; then ") + TEXBENCH_BINARY + " ab --help | grep -v -- '" +
                hidden + "'; exit 0; fi\n";
    if (!args_log.empty()) script += "echo \"$@\" >> " + args_log + "\n";
    const std::string w = write(name, script + "exec " + TEXBENCH_BINARY + " \"$@\"\n");
    chmod(w.c_str(), 0755);
    return w;
  }
};

}  // namespace

TEST_F(Ab, PairsOfLaunchesAlternateAndCompareJudgesThemAsPairs) {
  const std::string suite = write("s.suite", "phong:view=45\nrelief:steps=8,3:form=uniform|unrolled:view=30\n");
  const CommandResult r = ab({"--suite", suite, "--out", path("ab"), "--repetitions", "2", "--max-repetitions", "3"},
                             false);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("phong:view=45 (repetition 1/3)"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("phong:view=45 (repetition 2/3)"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("texbench compare " + path("ab") + "/base " + path("ab") + "/current"), std::string::npos);

  const nlohmann::json mb = readJson(path("ab/base/meta.json")), mc = readJson(path("ab/current/meta.json"));
  EXPECT_EQ(mb["status"], "complete");
  EXPECT_EQ(mb["ab"]["pair_id"], mc["ab"]["pair_id"]);
  EXPECT_EQ(mb["ab"]["side"], "base");
  EXPECT_EQ(mc["ab"]["side"], "current");
  EXPECT_EQ(mb["executable"], TEXBENCH_BINARY);
  EXPECT_NE(mb["ab"]["order"].get<std::string>().find("turns"), std::string::npos);
  const auto base = readCsv(path("ab/base/results.csv")), current = readCsv(path("ab/current/results.csv"));
  ASSERT_EQ(base.size(), 4u);
  ASSERT_EQ(current.size(), 4u);
  for (std::size_t i = 1; i < base.size(); ++i) {
    EXPECT_EQ(base[i][col(base[0], "status")], "ok") << base[i][col(base[0], "error")];
    EXPECT_EQ(base[i][col(base[0], "name")], current[i][col(current[0], "name")]);
    const int reps = std::stoi(base[i][col(base[0], "repetitions")]);
    EXPECT_GE(reps, 2);
    EXPECT_LE(reps, 3);
    EXPECT_EQ(current[i][col(current[0], "repetitions")], base[i][col(base[0], "repetitions")]) << "pairs";
  }
  EXPECT_FALSE(fs::exists(path("ab/.launches")));
  // The sides took turns a round each: both have every frame's round, from 0 in each launch,
  // unless a round another process took part of was dropped and measured again (its frames are
  // not in samples.csv: a clean-clone CI run, another test on the second core, began at round 1).
  for (const std::string side : {"base", "current"}) {
    const auto samples = readCsv(path("ab/" + side + "/samples.csv"));
    const auto results = side == "base" ? base : current;
    int dropped = 0;
    for (std::size_t i = 1; i < results.size(); ++i) {
      const std::string d = results[i][col(results[0], "rounds_dropped")];
      dropped += d.empty() ? 0 : std::stoi(d);
    }
    ASSERT_GT(samples.size(), 10u);
    EXPECT_LE(std::stoi(samples[1][col(samples[0], "round")]), dropped) << side;
    for (std::size_t i = 1; i < samples.size(); ++i) EXPECT_FALSE(samples[i][col(samples[0], "round")].empty());
  }

  const CommandResult c = runTexbench({"compare", path("ab/base"), path("ab/current"), "--format", "json"}, {}, 60);
  ASSERT_TRUE(c.exit_code == 0 || c.exit_code == 1) << c.err;
  const nlohmann::json j = nlohmann::json::parse(c.out);
  EXPECT_EQ(j["unit"], "pairs");
  ASSERT_EQ(j["configs"].size(), 3u);
  for (const auto& e : j["configs"]) EXPECT_GE(e["pairs"].get<int>(), 2) << e.dump();
  const CommandResult text = runTexbench({"compare", path("ab/base"), path("ab/current")}, {}, 60);
  EXPECT_NE(text.out.find("t interval over pairs of launches"), std::string::npos) << text.out;
}

TEST_F(Ab, OneSideTakesItsOwnFlags) {
  const std::string suite = write("s.suite", "phong:view=45\n");
  const CommandResult r = ab({"--suite", suite, "--out", path("ab"), "--repetitions", "2", "--max-repetitions", "2",
                              "--current-args", "--size 48x96"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(readJson(path("ab/base/meta.json"))["height"], 48);
  EXPECT_EQ(readJson(path("ab/current/meta.json"))["height"], 96) << "the side's child says what it measured";
  const CommandResult refused = runTexbench({"compare", path("ab/base"), path("ab/current")}, {}, 60);
  expectUsageError(refused, "height");
  const CommandResult allowed = runTexbench({"compare", path("ab/base"), path("ab/current"), "--allow-mismatch"}, {}, 60);
  EXPECT_TRUE(allowed.exit_code == 0 || allowed.exit_code == 1) << allowed.err;
  EXPECT_NE(allowed.out.find("mismatch allowed: height"), std::string::npos) << allowed.out;
}

TEST_F(Ab, ABaselineWithAnotherSuiteIsCaught) {
  // An older texbench's built-in suite would list other configs at the same positions: a
  // wrapper that hands the base side another suite file stands in for it.
  const std::string ours = write("ours.suite", "phong:view=45\n");
  const std::string theirs = write("theirs.suite", "gouraud:view=45\n");
  const std::string wrapper = write("old-texbench", "#!/bin/sh\nfor a; do\n  shift\n  if [ \"$a\" = \"" + ours +
                                                         "\" ]; then a=\"" + theirs + "\"; fi\n  set -- \"$@\" \"$a\"\n"
                                                         "done\nexec " TEXBENCH_BINARY " \"$@\"\n");
  chmod(wrapper.c_str(), 0755);
  const CommandResult r = abWithBase(wrapper, ours, "0.05", "0.1");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto base = readCsv(path("ab/base/results.csv"));
  ASSERT_EQ(base.size(), 2u);
  EXPECT_EQ(base[1][col(base[0], "status")], "failed");
  EXPECT_NE(base[1][col(base[0], "error")].find("suites differ"), std::string::npos) << base[1][col(base[0], "error")];
  EXPECT_EQ(readCsv(path("ab/current/results.csv"))[1][col(base[0], "status")], "ok");
}

TEST_F(Ab, OneLaunchAPairMeasuresEveryUnitAndTheSidesStartEachUnitTogether) {
  const std::string suite =
      write("s.suite", "phong:view=45\nnormal:view=45\nrelief:steps=8,3:form=uniform|unrolled:view=30\n");
  const CommandResult r = ab({"--suite", suite, "--out", path("ab"), "--repetitions", "3", "--max-repetitions", "3"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json mb = readJson(path("ab/base/meta.json"));
  EXPECT_EQ(mb["ab"]["launches"], "per-repetition");
  EXPECT_EQ(mb["totals"]["launches"], 3) << "one launch a repetition, not one a unit and repetition (9)";
  const auto base = readCsv(path("ab/base/results.csv")), current = readCsv(path("ab/current/results.csv"));
  ASSERT_EQ(base.size(), 5u);
  const std::vector<std::string> order{"phong:view=45", "normal:view=45", "relief:steps=8,3:form=uniform:view=30",
                                       "relief:steps=8,3:form=unrolled:view=30"};
  for (std::size_t i = 1; i < base.size(); ++i) {
    EXPECT_EQ(base[i][col(base[0], "name")], order[i - 1]) << "suite order";
    EXPECT_EQ(base[i][col(base[0], "status")], "ok") << base[i][col(base[0], "error")];
    EXPECT_EQ(base[i][col(base[0], "repetitions")], "3");
    EXPECT_EQ(current[i][col(current[0], "repetitions")], "3");
  }
  // Both sides start every unit together, so each unit's rounds pair up from 0 on both sides.
  const CommandResult c = runTexbench({"compare", path("ab/base"), path("ab/current"), "--format", "json"}, {}, 60);
  ASSERT_TRUE(c.exit_code == 0 || c.exit_code == 1) << c.err;
  const nlohmann::json j = nlohmann::json::parse(c.out);
  EXPECT_EQ(j["unit"], "pairs");
  for (const auto& e : j["configs"]) EXPECT_EQ(e["pairs"].get<int>(), 3) << e.dump();
}

TEST_F(Ab, ABaselineThatPredatesBatchedLaunchesIsLaunchedAUnitAtATime) {
  // An older texbench's `ab --help` lacks --launch-per-unit: a wrapper that hides it stands in.
  const std::string wrapper = wrappedTexbench("old-texbench", "--launch-per-unit");
  const std::string suite = write("s.suite", "phong:view=45\nnormal:view=45\n");
  const CommandResult r = abWithBase(wrapper, suite, "0.05", "0.1", false);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("--base-exe predates launches of several units"), std::string::npos) << r.err;
  const nlohmann::json mb = readJson(path("ab/base/meta.json"));
  EXPECT_EQ(mb["ab"]["launches"], "per-unit");
  EXPECT_EQ(mb["totals"]["launches"], 4);
  const auto base = readCsv(path("ab/base/results.csv"));
  ASSERT_EQ(base.size(), 3u);
  for (std::size_t i = 1; i < base.size(); ++i) EXPECT_EQ(base[i][col(base[0], "status")], "ok");
}

TEST_F(Ab, ASidesLaunchesShareOneFolderOfConeMapsUnlessItsExecutablePredatesIt) {
  // Wrappers that log every child's arguments: the base stands in for a build whose `ab --help`
  // lacks --no-input-cache (it would refuse --worker-input-cache), the current for this one.
  const std::string old_log = path("old.args"), new_log = path("new.args");
  const std::string old_exe = wrappedTexbench("old-texbench", "--no-input-cache", old_log);
  const std::string new_exe = wrappedTexbench("new-texbench", "", new_log);
  const std::string suite = write("s.suite", "cone:view=45:texture-size=64\n");
  const auto abOfCone = [&](const std::string& base_exe, const std::vector<std::string>& extra) {
    std::vector<std::string> args{"ab", "--base-exe", base_exe, "--current-exe", new_exe, "--suite", suite,
                                  "--out", path("ab"), "--repetitions", "2", "--max-repetitions", "2",
                                  "--size", "48x48", "--min-time", "0.05", "--max-time", "0.1", "--quiet"};
    args.insert(args.end(), extra.begin(), extra.end());
    return runTexbench(args, {}, 180);
  };
  const CommandResult r = abOfCone(old_exe, {});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(readJson(path("ab/base/meta.json"))["ab"]["input_cache"], false);
  EXPECT_EQ(readJson(path("ab/current/meta.json"))["ab"]["input_cache"], true);
  const auto launches = [](const std::string& log) {
    std::vector<std::string> runs;
    std::istringstream in(slurp(log));
    for (std::string line; std::getline(in, line);)
      if (line.rfind("run ", 0) == 0) runs.push_back(line);
    return runs;
  };
  const std::vector<std::string> old_runs = launches(old_log), new_runs = launches(new_log);
  ASSERT_EQ(old_runs.size(), 2u);
  ASSERT_EQ(new_runs.size(), 2u);
  for (const std::string& a : old_runs) EXPECT_EQ(a.find("--worker-input-cache"), std::string::npos) << a;
  const std::string folder = "--worker-input-cache " + path("ab") + "/.launches/inputs-current ";
  for (const std::string& a : new_runs) EXPECT_NE(a.find(folder), std::string::npos) << a;
  for (const char* side : {"base", "current"}) {
    const auto rows = readCsv(path("ab/") + side + "/results.csv");
    EXPECT_EQ(rows[1][col(rows[0], "status")], "ok") << side;
  }
  EXPECT_FALSE(fs::exists(path("ab/.launches"))) << "the shared maps go with the scratch";

  // --no-input-cache: every launch derives its own.
  fs::remove_all(path("ab"));
  fs::remove(new_log);
  const CommandResult fresh = abOfCone(new_exe, {"--no-input-cache"});
  ASSERT_EQ(fresh.exit_code, 0) << fresh.err;
  EXPECT_EQ(readJson(path("ab/current/meta.json"))["ab"]["input_cache"], false);
  for (const std::string& a : launches(new_log)) EXPECT_EQ(a.find("--worker-input-cache"), std::string::npos) << a;
}

TEST_F(Ab, ALaunchThatCrashesCostsTheUnitItWasMeasuringAndTheRestAreMeasuredAgain) {
  // The base's first launch is killed (SIGSEGV) once it has reported its first unit.
  const std::string wrapper = write(
      "crashing-texbench",
      "#!/bin/sh\nout=; prev=\nfor a; do [ \"$prev\" = --out ] && out=$a; prev=$a; done\n"
      "case \"$out\" in\n*base-r0-a0)\n  " TEXBENCH_BINARY " \"$@\" &\n  pid=$!\n"
      "  while [ \"$(cat \"$out/results.csv\" 2>/dev/null | wc -l)\" -lt 2 ] && kill -0 $pid 2>/dev/null; do\n"
      "    sleep 0.01\n  done\n  kill -SEGV $pid; wait $pid; exit $? ;;\n*) exec " TEXBENCH_BINARY " \"$@\" ;;\nesac\n");
  chmod(wrapper.c_str(), 0755);
  const std::string suite = write("s.suite", "phong:view=45\nnormal:view=45\ngouraud:view=45\n");
  const CommandResult r = abWithBase(wrapper, suite, "0.3", "0.4");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto base = readCsv(path("ab/base/results.csv")), current = readCsv(path("ab/current/results.csv"));
  ASSERT_EQ(base.size(), 4u);
  EXPECT_EQ(base[1][col(base[0], "status")], "ok") << "reported before the crash: " << base[1][col(base[0], "error")];
  EXPECT_EQ(base[2][col(base[0], "status")], "failed");
  EXPECT_NE(base[2][col(base[0], "error")].find("measuring process exited with status 139"), std::string::npos)
      << base[2][col(base[0], "error")];
  EXPECT_EQ(base[3][col(base[0], "status")], "ok") << "measured again: " << base[3][col(base[0], "error")];
  EXPECT_EQ(base[3][col(base[0], "repetitions")], "2");
  for (std::size_t i = 1; i < current.size(); ++i) EXPECT_EQ(current[i][col(current[0], "status")], "ok");
  EXPECT_TRUE(fs::exists(path("ab/base/logs/base-r0-a0.log"))) << "the failed launch's output is kept";
  EXPECT_EQ(readJson(path("ab/base/meta.json"))["totals"]["launches"], 3) << "r0 twice (the rest again), r1 once";
}

TEST_F(Ab, SigintMidRepetitionReportsTheUnitsWithTheirLeastPairsOnBothSides) {
  const std::string suite = write("long.suite", "phong:view=15|30|45|60|75\nnormal:view=15|30|45|60|75\n");
  // Never precise enough: after the least 2 pairs it goes on to 6, and is stopped in the third.
  const int pid = spawnTexbench({"ab", "--base-exe", TEXBENCH_BINARY, "--suite", suite, "--out", path("ab"), "--size",
                                 "48x48", "--min-time", "0.05", "--max-time", "0.1", "--repetitions", "2",
                                 "--max-repetitions", "6", "--target-ratio-ci", "0.000001", "--quiet"});
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
  while (std::chrono::steady_clock::now() < deadline && !fs::exists(path("ab/.launches/current-r2-a0.log")))
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  kill(pid, SIGINT);
  EXPECT_EQ(waitTexbench(pid), 130);
  const auto base = readCsv(path("ab/base/results.csv")), current = readCsv(path("ab/current/results.csv"));
  ASSERT_EQ(current.size(), 11u) << "every unit had its least pairs";
  ASSERT_EQ(base.size(), current.size());
  for (std::size_t i = 1; i < current.size(); ++i) {
    EXPECT_EQ(current[i][col(current[0], "repetitions")], "2") << "the third repetition, stopped, is dropped";
    EXPECT_EQ(base[i][col(base[0], "repetitions")], "2");
  }
  for (const std::string side : {"base", "current"})
    EXPECT_EQ(readJson(path("ab/" + side + "/meta.json"))["status"], "interrupted");
  EXPECT_FALSE(fs::exists(path("ab/.launches")));
}

TEST_F(Ab, SigintStopsBothSidesAndLeavesTheirFilesWhole) {
  // A launch a unit (--launch-per-unit): a unit is reported on both sides or on neither.
  const std::string suite = write("long.suite", "phong:view=15|30|45|60|75\nnormal:view=15|30|45|60|75\n");
  const int pid = spawnTexbench({"ab", "--base-exe", TEXBENCH_BINARY, "--suite", suite, "--out", path("ab"), "--size",
                                 "48x48", "--min-time", "0.1", "--max-time", "0.2", "--repetitions", "2",
                                 "--max-repetitions", "2", "--launch-per-unit", "--quiet"});
  // Wait for the first unit finished on both sides, then interrupt.
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (std::chrono::steady_clock::now() < deadline &&
         (!fs::exists(path("ab/current/results.csv")) || readCsv(path("ab/current/results.csv")).size() < 2))
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  kill(pid, SIGINT);
  EXPECT_EQ(waitTexbench(pid), 130);
  const auto base = readCsv(path("ab/base/results.csv")), current = readCsv(path("ab/current/results.csv"));
  EXPECT_GE(current.size(), 2u);
  EXPECT_LT(current.size(), 11u) << "it stopped early";
  EXPECT_EQ(base.size(), current.size()) << "a unit is reported on both sides or on neither";
  for (const std::string side : {"base", "current"}) {
    EXPECT_EQ(readJson(path("ab/" + side + "/meta.json"))["status"], "interrupted");
    std::size_t medians = 0;  // one median aggregate per config measured in repetitions
    const nlohmann::json results = readJson(path("ab/" + side + "/results.json"));
    for (const auto& e : results["benchmarks"])
      medians += e.value("aggregate_name", std::string()) == "median" ? 1 : 0;
    EXPECT_EQ(medians, current.size() - 1);
  }
  EXPECT_FALSE(fs::exists(path("ab/.launches"))) << "the children's scratch is removed";
}

// --cpus auto under ab: one look before either side starts, the same CPUs for both sides, and
// every launch told them (never "auto", never a look of its own; a baseline that predates
// "auto" takes a list).
TEST_F(Ab, BusyAtTheStartBothSidesKeepToTheSameCpus) {
  if (usableCpus() < 2) GTEST_SKIP() << "one CPU: nothing to keep clear of";
  const std::string suite = write("one.suite", "phong:mesh=sphere:tess=8:view=45\n");
  const std::string log = path("args.log");
  const std::string base = wrappedTexbench("base", "", log);
  SpinningCore spinner;
  ASSERT_TRUE(spinner.started());
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  const CommandResult r = abWithBase(base, suite, "0.05", "0.1");
  spinner.stop();
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("texbench: ab: other processes took "), std::string::npos) << r.err;
  const nlohmann::json b = readJson(path("ab/base/meta.json")), c = readJson(path("ab/current/meta.json"));
  EXPECT_EQ(b["settings"]["cpus"].size(), usableCpus() - 1) << b["settings"].dump();
  EXPECT_EQ(b["settings"]["cpus"], c["settings"]["cpus"]) << "a pair shares its placement";
  EXPECT_EQ(b["settings"]["lp_threads"], c["settings"]["lp_threads"]);
  EXPECT_EQ(b["child_settings"]["cpus"], b["settings"]["cpus"]) << "the launches kept to it";
  int launches = 0;
  for (const std::string& line : lines(slurp(log))) {
    if (line.rfind("run ", 0) != 0) continue;
    ++launches;
    EXPECT_NE(line.find("--cpus " + std::to_string(b["settings"]["cpus"][0].get<int>())), std::string::npos) << line;
    EXPECT_EQ(line.find("--cpus auto"), std::string::npos) << line;
  }
  EXPECT_EQ(launches, 2) << "two pairs, the base side's two launches";
}

TEST_F(Ab, BadInputsAreRefusedBeforeAnythingIsWritten) {
  const std::string suite = write("s.suite", "phong:view=45\n");
  const std::string out = path("ab");
  expectUsageError(runTexbench({"ab", "--suite", suite, "--out", out}), "--base-exe");
  expectUsageError(runTexbench({"ab", "--base-exe", path("nope"), "--suite", suite, "--out", out}),
                   "is not an executable file");
  expectUsageError(runTexbench({"ab", "--base-exe", "/bin/true", "--suite", suite, "--out", out}),
                   "is not a texbench that has `ab`");
  expectUsageError(ab({"--suite", suite, "--out", out, "--repetitions", "1"}), "at least 2 pairs");
  expectUsageError(ab({"--suite", suite, "--out", out, "--repetitions", "5", "--max-repetitions", "3"}),
                   "--max-repetitions 3");
  expectUsageError(ab({"--suite", suite, "--out", out, "--target-ratio-ci", "2"}), "--target-ratio-ci");
  expectUsageError(ab({"--suite", suite, "--out", out, "--current-args", "--suite quick"}), "--current-args");
  expectUsageError(ab({"--suite", suite, "--out", out, "--base-args", "--size 0x0"}), "--size");
  expectUsageError(ab({"--suite", suite, "--out", out, "--base-args", "--backend vulkan"}), "vulkan");
  expectUsageError(ab({"--suite", suite, "--out", out, "--duet", "--lp-threads", "2"}), "--duet draws in each side's calling thread");
  expectUsageError(ab({"--suite", suite, "--out", out, "--budget", "soon"}), "--budget 'soon'");
  expectUsageError(ab({"--suite", suite, "--out", out, "--budget", "-3m"}), "--budget");
  expectUsageError(ab({"--suite", suite, "--out", out, "--threshold", "0"}), "--threshold");
  EXPECT_FALSE(fs::exists(out)) << "nothing half-written";
}

// Run alone (RUN_SERIAL in tests/CMakeLists.txt): the duet needs two CPUs nothing else takes.
TEST_F(Ab, DuetDrawsBothSidesAtOnceOnACpuEachSwappedPairByPair) {
  if (usableCpus() < 2) GTEST_SKIP() << "one CPU: no duet";
  const std::string suite = write("s.suite", "phong:view=45\nrelief:steps=8,3:form=uniform|unrolled:view=30\n");
  const std::string base_log = path("base-args.log"), current_log = path("current-args.log");
  const std::string base = wrappedTexbench("base", "", base_log), current = wrappedTexbench("current", "", current_log);
  const CommandResult r = runTexbench({"ab", "--base-exe", base, "--current-exe", current, "--suite", suite, "--out",
                                       path("ab"), "--duet", "--repetitions", "4", "--max-repetitions", "4", "--size",
                                       "48x48", "--min-time", "0.05", "--max-time", "0.15", "--quiet"},
                                      {}, 300);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json mb = readJson(path("ab/base/meta.json")), mc = readJson(path("ab/current/meta.json"));
  if (r.err.find("--duet: other processes took") != std::string::npos) {
    // Something else ran on the CPUs as ab looked: it said so and took turns, as it must.
    EXPECT_EQ(mb["ab"]["schedule"]["mode"], "turns") << r.err;
    EXPECT_NE(mb["ab"]["schedule"]["duet_refused"].get<std::string>().find("other processes took"), std::string::npos);
    GTEST_SKIP() << "the machine was busy: " << r.err;
  }
  ASSERT_EQ(mb["ab"]["schedule"]["mode"], "duet") << mb["ab"].dump() << r.err;
  EXPECT_EQ(mc["ab"]["schedule"], mb["ab"]["schedule"]);
  const std::vector<int> cpus = mb["ab"]["schedule"]["cpus"].get<std::vector<int>>();
  ASSERT_EQ(cpus.size(), 2u);
  EXPECT_NE(cpus[0], cpus[1]);
  EXPECT_EQ(mb["ab"]["stopping"]["rule"], "verdict");
  EXPECT_EQ(mb["ab"]["stopping"]["looks"], nlohmann::json::array({4}));
  // Launch r of the base drew on cpus[r % 2], the current's on the other, both in the calling
  // thread: every pair has each side on its own CPU, and the CPUs swap pair by pair.
  const auto launches = [&](const std::string& log) {
    std::vector<std::string> runs;
    for (const std::string& line : lines(slurp(log)))
      if (line.rfind("run ", 0) == 0) runs.push_back(line);
    return runs;
  };
  const std::vector<std::string> b = launches(base_log), c = launches(current_log);
  ASSERT_EQ(b.size(), 4u);
  ASSERT_EQ(c.size(), 4u);
  for (std::size_t k = 0; k < 4; ++k) {
    EXPECT_NE(b[k].find("--worker-repetition " + std::to_string(k)), std::string::npos) << b[k];
    EXPECT_NE(b[k].find("--cpus " + std::to_string(cpus[k % 2]) + " "), std::string::npos) << b[k];
    EXPECT_NE(c[k].find("--cpus " + std::to_string(cpus[(k + 1) % 2]) + " "), std::string::npos) << c[k];
    for (const std::string* line : {&b[k], &c[k]}) EXPECT_NE(line->find("--lp-threads 0"), std::string::npos) << *line;
  }
  const CommandResult j = runTexbench({"compare", path("ab/base"), path("ab/current"), "--format", "json"}, {}, 60);
  ASSERT_TRUE(j.exit_code == 0 || j.exit_code == 1) << j.err;
  const nlohmann::json cmp = nlohmann::json::parse(j.out);
  EXPECT_EQ(cmp["unit"], "pairs");
  EXPECT_EQ(cmp["duet"], true);
  EXPECT_EQ(cmp["looks"], 1);
  EXPECT_DOUBLE_EQ(cmp["threshold"].get<double>(), 0.01) << "the threshold ab spent its pairs on";
  for (const auto& e : cmp["configs"]) {
    EXPECT_EQ(e["pairs"], 4) << e.dump();
    EXPECT_NE(e["verdict"], "regressed") << "one executable on both sides: " << e.dump();
  }
  const CommandResult text = runTexbench({"compare", path("ab/base"), path("ab/current")}, {}, 60);
  EXPECT_NE(text.out.find("at the same time on a CPU each"), std::string::npos) << text.out;
}

TEST_F(Ab, DuetFallsBackToTurnsWhereItCannotHoldAndSaysWhy) {
  // One CPU given: no duet. ab says why in one line and takes turns, as without --duet.
  const std::string suite = write("s.suite", "phong:view=45\n");
  const CommandResult r = ab({"--suite", suite, "--out", path("ab"), "--duet", "--cpus", "0", "--repetitions", "2",
                              "--max-repetitions", "2"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("texbench: ab: --duet: it needs two CPUs and this process may use one (CPU 0); the sides take "
                       "turns instead"),
            std::string::npos)
      << r.err;
  const nlohmann::json mb = readJson(path("ab/base/meta.json"));
  EXPECT_EQ(mb["ab"]["schedule"]["mode"], "turns");
  EXPECT_NE(mb["ab"]["schedule"]["duet_refused"].get<std::string>().find("needs two CPUs"), std::string::npos);
  EXPECT_NE(mb["ab"]["order"].get<std::string>().find("taking turns"), std::string::npos);
  // --no-duet after --duet (the gate's --duet, then a user's --ab-args) takes turns without a word.
  const CommandResult n = ab({"--suite", suite, "--out", path("ab2"), "--duet", "--no-duet", "--repetitions", "2",
                              "--max-repetitions", "2"});
  ASSERT_EQ(n.exit_code, 0) << n.err;
  EXPECT_EQ(n.err.find("--duet"), std::string::npos) << n.err;
  EXPECT_EQ(readJson(path("ab2/base/meta.json"))["ab"]["schedule"]["mode"], "turns");
  EXPECT_FALSE(readJson(path("ab2/base/meta.json"))["ab"]["schedule"].contains("duet_refused"));
}

}  // namespace texbench::testing
