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

TEST(Quoted, CapsLongValuesAndShowsControlCharacters) {
  EXPECT_EQ(quoteValue("plane"), "'plane'");
  EXPECT_EQ(quoteValue(std::string(100, '9')), "'" + std::string(40, '9') + "'... (100 characters)");
  EXPECT_EQ(quoteValue(std::string("a\0b", 3)), "'a\\x00b'");  // a NUL would end the line a terminal shows
  EXPECT_EQ(quoteValue("tab\there"), "'tab\\x09here'");
}

TEST(PrintableMessage, IsOneLineOfReadableLength) {
  EXPECT_EQ(printableMessage("a\nb"), "a; b");
  const std::string huge = "x " + std::string(5000000, '7');
  const std::string shown = printableMessage(huge);
  EXPECT_LT(shown.size(), kMaxMessage + 80);
  EXPECT_NE(shown.find("(message cut at 600 of 5000002 characters)"), std::string::npos) << shown.substr(600);
  EXPECT_EQ(printableMessage(std::string("cut\0here", 8)), "cut\\x00here");
}

TEST(ExitCodes, MatchTheDocumentedContract) {
  EXPECT_EQ(static_cast<int>(ExitCode::ok), 0);
  EXPECT_EQ(static_cast<int>(ExitCode::failure), 1);
  EXPECT_EQ(static_cast<int>(ExitCode::bad_input), 2);
}

}  // namespace texbench
