// core/atomic_file.hpp's FileSet: files readers take as one are replaced together or not at all
// (issue 47: a full disk mid-rewrite left a frontier dir of the new frontier.csv beside the old
// frontier.json), and a killed writer's temporaries are removed by the next one.
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "core/atomic_file.hpp"
#include "core/errors.hpp"

namespace texbench {
namespace {

namespace fs = std::filesystem;

class FileSetTest : public ::testing::Test {
 protected:
  std::string dir = ::testing::TempDir() + "/file_set_" + std::to_string(::getpid());
  void SetUp() override { fs::create_directories(dir); }
  void TearDown() override { fs::remove_all(dir); }
  static std::string read(const std::string& path) {
    std::ifstream in(path);
    return std::string(std::istreambuf_iterator<char>(in), {});
  }
  std::size_t files() const { return static_cast<std::size_t>(std::distance(fs::directory_iterator(dir), {})); }
};

TEST_F(FileSetTest, CommitReplacesEveryFileAndLeavesNoTemporary) {
  writeFileAtomically(dir + "/a.csv", "old a");
  writeFileAtomically(dir + "/a.json", "old json");
  {
    FileSet set;
    set.stage(dir + "/a.csv", "new a");
    set.stage(dir + "/a.json", "new json");
    EXPECT_EQ(read(dir + "/a.csv"), "old a") << "nothing replaced before commit";
    set.commit();
  }
  EXPECT_EQ(read(dir + "/a.csv"), "new a");
  EXPECT_EQ(read(dir + "/a.json"), "new json");
  EXPECT_EQ(files(), 2u);
}

TEST_F(FileSetTest, AFileThatCannotBeWrittenLeavesTheOldSetWhole) {
  writeFileAtomically(dir + "/a.csv", "old a");
  {
    FileSet set;
    set.stage(dir + "/a.csv", "new a");
    // The second cannot be written (its directory is not there), as a full disk would refuse it.
    EXPECT_THROW(set.stage(dir + "/gone/a.json", "new json"), WriteError);
  }
  EXPECT_EQ(read(dir + "/a.csv"), "old a");
  EXPECT_EQ(files(), 1u) << "the staged temporary removed";
}

TEST_F(FileSetTest, StaleTemporariesOfTheNamesGivenAreRemovedOthersKept) {
  for (const char* name : {"frontier.csv.tmp123", "frontier.json.tmp9", "frontier.csv.tmpx", "mine.tmp1", "frontier.csv"})
    std::ofstream(dir + "/" + name) << "x";
  removeStaleTemporaries(dir, {"frontier.csv", "frontier.json"});
  EXPECT_FALSE(fs::exists(dir + "/frontier.csv.tmp123"));
  EXPECT_FALSE(fs::exists(dir + "/frontier.json.tmp9"));
  EXPECT_TRUE(fs::exists(dir + "/frontier.csv.tmpx")) << "not a writer's temporary (no PID)";
  EXPECT_TRUE(fs::exists(dir + "/mine.tmp1")) << "another file's";
  EXPECT_TRUE(fs::exists(dir + "/frontier.csv"));
}

}  // namespace
}  // namespace texbench
