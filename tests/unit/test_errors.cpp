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
  // The cap is what a reader sees: the note that says so fits inside it (issue 28: 653 shown).
  EXPECT_EQ(shown.size(), kMaxMessage);
  EXPECT_NE(shown.find("... (message cut: 5000002 characters)"), std::string::npos) << shown.substr(500);
  EXPECT_EQ(printableMessage(huge, 100).size(), 100u);
  // Never half a UTF-8 character at the cut: "é" is two bytes, the cut falls between them.
  // (The note is 33 characters, so 67 bytes of the text fit: the é at bytes 67 and 68 does not,
  // the one that ends at byte 66 does, and an escape is never cut either.)
  const std::string accents = std::string(66, 'a') + "\xc3\xa9\xc3\xa9" + std::string(200, 'b');
  EXPECT_EQ(printableMessage(accents, 100), std::string(66, 'a') + "... (message cut: 270 characters)");
  const std::string whole = std::string(65, 'a') + "\xc3\xa9\xc3\xa9" + std::string(200, 'b');
  EXPECT_EQ(printableMessage(whole, 100), std::string(65, 'a') + "\xc3\xa9... (message cut: 269 characters)");
  // 65 + 4 for the first \x01 is past the 68 the 32-character note leaves: no half escape.
  const std::string escapes = std::string(65, 'a') + std::string(10, '\x01');
  EXPECT_EQ(printableMessage(escapes, 100), std::string(65, 'a') + "... (message cut: 75 characters)");

  EXPECT_EQ(printableMessage(std::string("cut\0here", 8)), "cut\\x00here");
}

TEST(ExitCodes, MatchTheDocumentedContract) {
  EXPECT_EQ(static_cast<int>(ExitCode::ok), 0);
  EXPECT_EQ(static_cast<int>(ExitCode::failure), 1);
  EXPECT_EQ(static_cast<int>(ExitCode::bad_input), 2);
}

}  // namespace texbench
