// Issue 28's fifteen findings of an independent probe, each as it was found: every one of these
// crashed, hung, took damaged input for good, or answered with a library's text on the code
// before the issue. Each test names its finding's number.
#include <gtest/gtest.h>

#include <sys/mount.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "run_command.hpp"
#include "support/scratch_dir.hpp"

namespace texbench::testing {
namespace {

namespace fs = std::filesystem;

const std::string kFirst = "phong:mesh=plane:tess=8:view=45";  // the fixture's first config, unquoted

class Hardening : public ScratchDir {
 protected:
  std::string copy(const std::string& name) {
    fs::copy(TEXBENCH_RUN_FIXTURE, path(name), fs::copy_options::recursive);
    return path(name);
  }
  static void spit(const std::string& p, const std::string& text) { std::ofstream(p, std::ios::binary) << text; }
  // Replaces the first `from` in a run's file by `to` (the fixture's files are texbench's own).
  static void edit(const std::string& file, const std::string& from, const std::string& to) {
    std::string text = slurp(file);
    const std::size_t at = text.find(from);
    ASSERT_NE(at, std::string::npos) << from << " in " << file;
    text.replace(at, from.size(), to);
    spit(file, text);
  }
  // The config made failed (or skipped), as a run writes one: no frames, no figures.
  static void failConfig(const std::string& dir, const std::string& config, const std::string& status = "failed") {
    std::stringstream in(slurp(dir + "/results.csv"));
    std::string header, line, out;
    std::getline(in, header);
    std::vector<std::string> columns;
    std::stringstream hs(header);
    for (std::string x; std::getline(hs, x, ',');) columns.push_back(x);
    out = header + "\n";
    while (std::getline(in, line)) {
      if (line.rfind(config + ",", 0) == 0) {
        std::vector<std::string> f;
        std::stringstream ls(line);
        for (std::string x; std::getline(ls, x, ',');) f.push_back(x);
        f.resize(columns.size());
        for (std::size_t i = 0; i < columns.size(); ++i) {
          const std::string& c = columns[i];
          if (c == "status") f[i] = status;
          if (c == "error") f[i] = status == "failed" ? "shader did not link" : "needs tessellation shaders";
          if (c == "frames") f[i] = "0";
          if (c.ends_with("_ms") && c != "compile_ms") f[i] = "";
          if (c == "cv" || c == "timing_source" || c == "image_hash") f[i] = "";
        }
        line.clear();
        for (std::size_t i = 0; i < f.size(); ++i) line += (i ? "," : "") + f[i];
      }
      out += line + "\n";
    }
    spit(dir + "/results.csv", out);
    std::stringstream sin(slurp(dir + "/samples.csv"));
    std::string samples;
    while (std::getline(sin, line))
      if (line.rfind(config + ",", 0) != 0) samples += line + "\n";
    spit(dir + "/samples.csv", samples);
  }
  // A run stopped before any config finished: the headers alone, status interrupted.
  std::string emptyRun(const std::string& name) {
    const std::string dir = copy(name);
    const std::string results = slurp(dir + "/results.csv"), samples = slurp(dir + "/samples.csv");
    spit(dir + "/results.csv", results.substr(0, results.find('\n') + 1));
    spit(dir + "/samples.csv", samples.substr(0, samples.find('\n') + 1));
    edit(dir + "/meta.json", "\"status\": \"complete\"", "\"status\": \"interrupted\"");
    edit(dir + "/meta.json", "\"configs_done\": 32", "\"configs_done\": 0");
    return dir;
  }
  static std::string longest(const std::string& err) {
    std::string best;
    for (const std::string& l : lines(err)) best = l.size() > best.size() ? l : best;
    return best;
  }
};

// 1: std::regex compiled 30,000 nested groups by recursion and overflowed the stack.
TEST_F(Hardening, F01FilterOfDeeplyNestedGroupsIsMatchedWithoutCrashing) {
  const std::string deep = std::string(30000, '(') + "parallax" + std::string(30000, ')');
  const CommandResult r = runTexbench({"run", "--list", "--filter", deep});
  EXPECT_EQ(r.signal, 0) << r.err.substr(0, 400);
  EXPECT_EQ(r.exit_code, 0) << r.err.substr(0, 400);
  EXPECT_NE(r.out.find("parallax:"), std::string::npos) << r.out;
  // A pattern RE2 cannot take is one line naming the flag.
  expectUsageError(runTexbench({"run", "--list", "--filter", "(unclosed"}), "--filter '(unclosed' is not a regular expression");
  expectUsageError(runTexbench({"run", "--list", "--filter", "a{1000}{1000}"}), "is not a regular expression");
}

// 2: std::regex matched `(a|b)*` by recursing per character of a 100,000-character name.
TEST_F(Hardening, F02FilterOverAHundredThousandCharacterNameIsLinear) {
  const std::string suite = write("long.suite", "phong:mesh=" + std::string(100000, 'a') + ".obj\n");
  const CommandResult none = runTexbench({"run", "--list", "--suite", suite, "--filter", "(a|b)*z"});
  EXPECT_EQ(none.signal, 0);
  expectUsageError(none, "no configs left");
  const CommandResult some = runTexbench({"run", "--list", "--suite", suite, "--filter", "^phong:mesh=(a|b)*\\.obj"});
  EXPECT_EQ(some.exit_code, 0) << some.err.substr(0, 400);
  EXPECT_EQ(lines(some.out).size(), 1u);
}

// 3: a shard's totals.frames of -1 was cast to size_t (undefined behaviour, UBSan's report).
TEST_F(Hardening, F03MergeRefusesTotalsThatAreNoCount) {
  for (const std::string bad : {"-1", "1e300", "0.5", "\"6259\""}) {
    const std::string dir = copy("shard" + std::to_string(std::hash<std::string>{}(bad) % 1000));
    edit(dir + "/meta.json", "\"frames\": 6259", "\"frames\": " + bad);
    expectUsageError(runTexbench({"merge", dir, "--out", path("merged")}), "totals.frames");
    EXPECT_FALSE(fs::exists(path("merged")));
  }
  // Every reader meets the same check, not merge alone.
  const std::string dir = copy("compared");
  edit(dir + "/meta.json", "\"frames\": 6259", "\"frames\": -1");
  expectUsageError(runTexbench({"compare", TEXBENCH_RUN_FIXTURE, dir}), "totals.frames");
}

// 4: opening a FIFO blocked for ever (no writer), so compare never answered.
TEST_F(Hardening, F04AFifoInARunDirectoryIsNamedNotWaitedOn) {
  for (const std::string file : {"results.csv", "meta.json", "samples.csv"}) {
    const std::string dir = copy("fifo-" + file);
    fs::remove(dir + "/" + file);
    ASSERT_EQ(::mkfifo((dir + "/" + file).c_str(), 0644), 0) << std::strerror(errno);
    const CommandResult r = runTexbench({"compare", TEXBENCH_RUN_FIXTURE, dir}, {}, 20);
    expectUsageError(r, file + "' is a FIFO, not a regular file");
  }
}

// 5: --min-time 1e300 --max-time 1e300 was taken, and the run would never end.
TEST_F(Hardening, F05EveryTimeFlagIsBounded) {
  expectUsageError(runTexbench({"run", "--list", "--min-time", "1e300", "--max-time", "1e300"}),
                   "--max-time 1e+300 is above 3600 seconds");
  expectUsageError(runTexbench({"run", "--list", "--max-time", "inf"}), "--max-time");
  expectUsageError(runTexbench({"run", "--list", "--config-timeout", "1e9"}), "--config-timeout 1e+09 is above 86400");
  expectUsageError(runTexbench({"ab", "--base-exe", TEXBENCH_BINARY, "--out", path("ab"), "--max-time", "1e300"}),
                   "--max-time");
}

// 6: samples.csv linked to /dev/zero was read until memory ran out (std::bad_alloc after 14 s).
TEST_F(Hardening, F06ADeviceBehindALinkIsRefusedUnread) {
  const std::string dir = copy("zero");
  fs::remove(dir + "/samples.csv");
  fs::create_symlink("/dev/zero", dir + "/samples.csv");
  expectUsageError(runTexbench({"compare", TEXBENCH_RUN_FIXTURE, dir}, {}, 20), "samples.csv' is a character device");
  // And a suite file, an image or a mesh given as one.
  expectUsageError(runTexbench({"run", "--list", "--suite", "/dev/zero"}), "'/dev/zero' is a character device");
  fs::create_symlink("/dev/zero", path("zero.png"));
  expectUsageError(runTexbench({"render", "--technique", "texture", "--texture", path("zero.png")}),
                   "zero.png' is a character device");
  fs::create_symlink("/dev/zero", path("zero.obj"));
  expectUsageError(runTexbench({"render", "--technique", "phong", "--mesh", path("zero.obj")}), "zero.obj");
}

// 7: a symbolic-link loop, a FIFO or a dangling link in a shard's images/ or logs/ failed the
// merge half-way with "filesystem error: cannot copy", exit 1.
TEST_F(Hardening, F07DamagedShardFilesAreNamedExitTwoAndNothingIsMerged) {
  struct Damage {
    std::string sub, name;
    int kind;  // 0 loop, 1 FIFO, 2 dangling link
  };
  for (const Damage& d : {Damage{"logs", "loop", 0}, Damage{"logs", "pipe", 1}, Damage{"images", "gone.png", 2}}) {
    const std::string dir = copy("shard-" + d.name);
    fs::create_directories(dir + "/" + d.sub);
    const std::string file = dir + "/" + d.sub + "/" + d.name;
    if (d.kind == 0) fs::create_symlink(file, file);
    if (d.kind == 1) ASSERT_EQ(::mkfifo(file.c_str(), 0644), 0);
    if (d.kind == 2) fs::create_symlink(dir + "/nowhere.png", file);
    const std::string out = path("merged-" + d.name);
    expectUsageError(runTexbench({"merge", dir, "--out", out}, {}, 20), "shard file '" + file + "'");
    EXPECT_FALSE(fs::exists(out));
    for (const auto& e : fs::directory_iterator(dir_))
      EXPECT_EQ(e.path().filename().string().find(".merging-"), std::string::npos) << e.path();
  }
  // A whole shard still merges, its images with it.
  const CommandResult ok = runTexbench({"merge", copy("whole"), "--out", path("merged"), "--quiet"});
  EXPECT_EQ(ok.exit_code, 0) << ok.err;
  EXPECT_TRUE(fs::exists(path("merged/images")));
}

// 8: a non-UTF-8 --out failed in the JSON writer ("[json.exception.type_error.316]"), exit 1,
// its claim file left behind.
TEST_F(Hardening, F08ANonUtf8ArgumentIsRefusedBeforeAnythingIsWritten) {
  const std::string out = path("run-\xff");
  const CommandResult r = runTexbench({"run", "--suite", "quick", "--filter", "^phong:view", "--out", out});
  expectUsageError(r, "is not UTF-8 text");
  EXPECT_EQ(r.err.find("json.exception"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("run-\\xff"), std::string::npos) << "the byte is shown escaped: " << r.err;
  EXPECT_FALSE(fs::exists(out));
  // A suite line with such a byte names its line.
  const std::string suite = write("bad.suite", "phong:view=45\nphong:mesh=m\xe9sh.obj\n");
  expectUsageError(runTexbench({"run", "--list", "--suite", suite}), suite + ":2: byte 13 of the line is not UTF-8");
}

// 9: render --out naming a directory failed after the frame, exit 1.
TEST_F(Hardening, F09RenderIntoADirectoryIsABadArgument) {
  fs::create_directories(path("x.png"));
  expectUsageError(runTexbench({"render", "--technique", "phong", "--size", "32x32", "--out", path("x.png")}),
                   "is a directory; give the image file's name");
}

// 10: shaders --out on a full file system exited 2 and left the files before the failing one
// empty. Needs root for the tmpfs (CI runs as root).
TEST_F(Hardening, F10ShadersOnAFullDiskLeaveOnlyWholeFilesAndExitOne) {
  const std::string disk = path("disk");
  fs::create_directories(disk);
  if (::mount("tmpfs", disk.c_str(), "tmpfs", 0, "size=48k") != 0)
    GTEST_SKIP() << "cannot mount a tmpfs here (needs root): " << std::strerror(errno);
  const CommandResult r = runTexbench({"shaders", "--out", disk + "/s"});
  std::vector<std::string> empty;
  std::size_t files = 0;
  for (const auto& e : fs::directory_iterator(disk + "/s")) {
    ++files;
    if (fs::file_size(e.path()) == 0) empty.push_back(e.path().filename().string());
    EXPECT_EQ(e.path().filename().string().find(".tmp"), std::string::npos) << "a temporary left: " << e.path();
  }
  ::umount2(disk.c_str(), MNT_DETACH);
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_EQ(lines(r.err).size(), 1u) << r.err;
  EXPECT_NE(r.err.find("cannot write"), std::string::npos) << r.err;
  EXPECT_GT(files, 0u) << "the disk held some files before it filled";
  EXPECT_TRUE(empty.empty()) << empty.size() << " empty files, the first " << empty.front();
}

// 11: values a library converted into something else, silently.
TEST_F(Hardening, F11SeedsDevicesAndSideArgumentsAreTakenAsWritten) {
  expectUsageError(runTexbench({"run", "--list", "--seed", "-1"}), "'-1' is not a seed");
  expectUsageError(runTexbench({"run", "--list", "--seed", "18446744073709551616"}), "is not a seed");
  expectUsageError(runTexbench({"compare", TEXBENCH_RUN_FIXTURE, TEXBENCH_RUN_FIXTURE, "--seed", "-1"}), "not a seed");
  expectUsageError(runTexbench({"matrix", TEXBENCH_RUN_FIXTURE, TEXBENCH_RUN_FIXTURE, "--seed", "1.5"}), "not a seed");
  const CommandResult top = runTexbench({"run", "--list", "--seed", "18446744073709551615"});
  EXPECT_EQ(top.exit_code, 0) << top.err;
  expectUsageError(runTexbench({"info", "--device", "-1"}), "--device -1 is negative");
  // (Split before anything is launched: no measurement starts.)
  expectUsageError(runTexbench({"ab", "--base-exe", TEXBENCH_BINARY, "--out", path("ab"), "--base-args", "--size '64x64"}),
                   "--base-args '--size '64x64': the ' at character 8 is never closed");
  expectUsageError(
      runTexbench({"ab", "--base-exe", TEXBENCH_BINARY, "--out", path("ab"), "--current-args", "--size 64x64\\"}),
      "ends in a backslash");
  EXPECT_FALSE(fs::exists(path("ab")));
}

// 12: 2^44 MiB and more wrapped to a limit of 0 B.
TEST_F(Hardening, F12MemoryLimitIsCheckedBeforeItIsScaled) {
  for (const std::string v : {"17592186044416", "9223372036854775807", "0"})
    expectUsageError(runTexbench({"inspect", "--memory-limit", v}), "--memory-limit " + v + " is not in 1..1048576");
}

// 13: the cap on a message's length left out the note that said it was cut: 653 characters.
TEST_F(Hardening, F13NoMessageIsLongerThanSixHundredCharacters) {
  std::string cpus;
  for (int i = 0; i < 2500; ++i) cpus += "0,";
  const std::string suite = write("huge.suite", "phong:mesh=plane:view=" + std::string(1000000, '4') + "x\n");
  const std::vector<CommandResult> results{
      runTexbench({"run", "--list", "--cpus", cpus}),
      runTexbench({"run", "--suite", "quick", "--filter", "^phong:view", "--out", path(std::string(5000, 'o') + "/x")}),
      runTexbench({"run", "--list", "--suite", suite}),
      runTexbench({"run", "--list", "--filter", std::string(5000, '(')})};
  for (const CommandResult& r : results) {
    EXPECT_EQ(r.exit_code, 2) << r.err.substr(0, 300);
    EXPECT_LE(longest(r.err).size(), 600u) << longest(r.err).substr(0, 200);
    EXPECT_EQ(lines(r.err).size(), 1u);
  }
}

// 14: damaged run directories compare and merge took with exit 0.
TEST_F(Hardening, F14EveryFieldReadIsChecked) {
  const std::string bogus = copy("bogus");
  edit(bogus + "/results.csv", ",cpu-wall,", ",bogus,");
  expectUsageError(runTexbench({"compare", TEXBENCH_RUN_FIXTURE, bogus}), "column 'timing_source' holds 'bogus'");
  // Cut inside its last row: the last field lost digits and still parsed.
  const std::string cut = copy("cut");
  std::string results = slurp(cut + "/results.csv");
  results.resize(results.size() - 3);
  spit(cut + "/results.csv", results);
  expectUsageError(runTexbench({"compare", TEXBENCH_RUN_FIXTURE, cut}), "the last row has no line end");
  const std::string width = copy("width");
  edit(width + "/meta.json", "\"width\": 64", "\"width\": \"64\"");
  expectUsageError(runTexbench({"compare", TEXBENCH_RUN_FIXTURE, width}), "\"width\" holds '\"64\"', not a whole number");
  // A frame time below the 1e-6 ms samples.csv is written at: merge would write it as 0.
  const std::string tiny = copy("tiny");
  std::string samples = slurp(tiny + "/samples.csv");
  const std::size_t row = samples.find('\n') + 1;
  const std::size_t third = samples.find(',', samples.find(',', row) + 1) + 1;
  samples.replace(third, samples.find(',', third) - third, "1e-320");
  spit(tiny + "/samples.csv", samples);
  expectUsageError(runTexbench({"merge", tiny, "--out", path("merged")}), "column 'cpu_ms' holds '1e-320'");
  EXPECT_FALSE(fs::exists(path("merged")));
}

// 15: nothing to compare passed as exit 0; a config failed on both sides was called new.
TEST_F(Hardening, F15NothingToCompareIsExitTwoAndFailedTwiceIsFailed) {
  expectUsageError(runTexbench({"compare", emptyRun("a"), emptyRun("b")}), "nothing to compare");
  const std::string base = copy("base"), current = copy("current");
  failConfig(base, kFirst);
  failConfig(current, kFirst);
  const CommandResult r = runTexbench({"compare", base, current, "--format", "json"}, {}, 120);
  EXPECT_EQ(r.exit_code, 1) << "a broken config fails the gate: " << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  bool seen = false;
  for (const auto& c : j["configs"]) {
    if (c["name"] != kFirst) continue;
    seen = true;
    EXPECT_EQ(c["verdict"], "failed") << c.dump();
    EXPECT_NE(c.dump().find("in both runs"), std::string::npos) << c.dump();
  }
  EXPECT_TRUE(seen) << r.out.substr(0, 400);
  // Skipped on both sides (softpipe has no tessellation) is said as such and fails nothing.
  const std::string base2 = copy("base2"), current2 = copy("current2");
  failConfig(base2, kFirst, "skipped");
  failConfig(current2, kFirst, "skipped");
  const CommandResult s = runTexbench({"compare", base2, current2, "--format", "json"}, {}, 120);
  EXPECT_EQ(s.exit_code, 0) << s.err;
  const nlohmann::json k = nlohmann::json::parse(s.out);
  for (const auto& c : k["configs"])
    if (c["name"] == kFirst) EXPECT_EQ(c["verdict"], "skipped") << c.dump();
}

}  // namespace
}  // namespace texbench::testing
