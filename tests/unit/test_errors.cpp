#include <gtest/gtest.h>

#include "core/errors.hpp"

namespace texbench {

TEST(OneLine, JoinsLinesAndDropsBlankOnes) {
  EXPECT_EQ(oneLine("a\nb"), "a; b");
  EXPECT_EQ(oneLine("a\r\n\nb\n"), "a; b");
  EXPECT_EQ(oneLine("\nlead"), "lead");
  EXPECT_EQ(oneLine("plain"), "plain");
  EXPECT_EQ(oneLine(""), "");
}

TEST(ExitCodes, MatchTheDocumentedContract) {
  EXPECT_EQ(static_cast<int>(ExitCode::ok), 0);
  EXPECT_EQ(static_cast<int>(ExitCode::failure), 1);
  EXPECT_EQ(static_cast<int>(ExitCode::bad_input), 2);
}

}  // namespace texbench
