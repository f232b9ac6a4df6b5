// A full disk mid-run: texbench ends with one line and exit 1 (the run itself failed), and no
// file it leaves passes for whole. The disk is a tmpfs of 64 KiB mounted for the test (root
// only: CI runs as root; elsewhere the tests say why they skip), pre-filled so that the run
// fills it.
#include <gtest/gtest.h>

#include <sys/mount.h>
#include <unistd.h>

#include <algorithm>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "run_command.hpp"
#include "support/scratch_dir.hpp"

namespace texbench::testing {
namespace {

class DiskFull : public ScratchDir {
 protected:
  void SetUp() override {
    ScratchDir::SetUp();
    disk_ = path("disk");
    std::filesystem::create_directories(disk_);
    if (::mount("tmpfs", disk_.c_str(), "tmpfs", 0, "size=64k") != 0)
      GTEST_SKIP() << "cannot mount a tmpfs here (needs root): " << std::strerror(errno);
    mounted_ = true;
  }
  void TearDown() override {
    if (mounted_) ::umount2(disk_.c_str(), MNT_DETACH);
    ScratchDir::TearDown();
  }
  // Fills the disk but for `left` bytes (tmpfs counts whole 4 KiB pages).
  void fillAllBut(std::size_t left) {
    std::ofstream f(disk_ + "/filler", std::ios::binary);
    const std::string page(4096, 'x');
    const auto room = std::filesystem::space(disk_).available;
    for (std::uintmax_t n = 0; n + left + page.size() <= room; n += page.size()) f << page;
  }
  static std::string read(const std::string& p) {
    std::ifstream in(p);
    return std::string(std::istreambuf_iterator<char>(in), {});
  }
  std::string disk_;
  bool mounted_ = false;
};

}  // namespace

TEST_F(DiskFull, ARunEndsWithOneLineExitOneAndWholeRowsOnly) {
  // Enough frames that samples.csv outgrows the room left (about 40 bytes a frame).
  const std::string suite = write("s.suite", "null:view=45\nphong:view=45\ntexture:view=45\nbump:view=45\n");
  fillAllBut(12 * 1024);
  const std::string out = disk_ + "/run";
  const CommandResult r = runTexbench(
      {"run", "--suite", suite, "--out", out, "--size", "32x32", "--min-time", "0.4", "--max-time", "0.5", "--quiet"},
      {}, 120);
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_NE(r.err.find("texbench: cannot write"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("disk full"), std::string::npos) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << "one line: " << r.err;
  // What is left: samples.csv ends at a whole row of six fields; results.json is either the
  // last whole document or absent, never empty; meta.json does not say the run completed.
  const std::string samples = read(out + "/samples.csv");
  ASSERT_FALSE(samples.empty());
  EXPECT_EQ(samples.back(), '\n') << "a row cut in half";
  std::istringstream lines(samples);
  for (std::string line; std::getline(lines, line);)
    EXPECT_EQ(std::count(line.begin(), line.end(), ','), 5) << line;
  if (std::filesystem::exists(out + "/results.json")) {
    EXPECT_GT(std::filesystem::file_size(out + "/results.json"), 0u);
    EXPECT_NO_THROW({
      const auto doc = nlohmann::json::parse(read(out + "/results.json"));
      EXPECT_TRUE(doc.contains("benchmarks"));
    });
  }
  EXPECT_EQ(read(out + "/meta.json").find("\"complete\""), std::string::npos);
  // And a reader refuses it rather than taking it for a finished run.
  const CommandResult c = runTexbench({"compare", out, out});
  EXPECT_EQ(c.exit_code, 2) << c.out << c.err;
}

TEST_F(DiskFull, RenderLeavesNoImageItCouldNotWriteWhole) {
  fillAllBut(0);
  const std::string png = disk_ + "/frame.png";
  const CommandResult r = runTexbench({"render", "--technique", "phong", "--size", "256x256", "--out", png});
  EXPECT_EQ(r.exit_code, 1) << r.out << r.err;
  EXPECT_NE(r.err.find("cannot write image"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(png)) << "a 0-byte or cut PNG took the name";
  for (const auto& e : std::filesystem::directory_iterator(disk_))
    EXPECT_EQ(e.path().filename(), "filler") << "a temporary was left: " << e.path();
}

TEST_F(DiskFull, AReadOnlyOutIsRefusedUpFrontWithOneLine) {
  std::filesystem::create_directories(disk_ + "/empty");
  ASSERT_EQ(::mount(nullptr, disk_.c_str(), nullptr, MS_REMOUNT | MS_RDONLY, nullptr), 0) << std::strerror(errno);
  const std::string suite = write("s.suite", "phong:view=45\n");
  for (const std::string out : {disk_ + "/empty", disk_ + "/new"}) {
    const CommandResult r = runTexbench({"run", "--suite", suite, "--out", out, "--quiet"});
    EXPECT_EQ(r.exit_code, 2) << r.err;
    EXPECT_NE(r.err.find("Read-only file system"), std::string::npos) << r.err;
    EXPECT_EQ(r.err.find("another texbench run"), std::string::npos) << "not a lock: " << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  }
}

}  // namespace texbench::testing
