// The pieces every outside input goes through (issue 28): the one file reader, the UTF-8 check,
// the value syntaxes a library used to convert silently, and meta.json's field check.
#include <gtest/gtest.h>

#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include <nlohmann/json.hpp>

#include "core/errors.hpp"
#include "core/input_file.hpp"
#include "core/parse.hpp"
#include "report/json_report.hpp"
#include "report/meta_check.hpp"
#include "support/scratch_dir.hpp"
#include "support/usage_error.hpp"

namespace texbench::testing {
namespace {

class InputFile : public ScratchDir {};

TEST_F(InputFile, ReadsRegularFilesWholeAndRefusesEverythingElseUnread) {
  EXPECT_EQ(readInputFile(write("a.csv", std::string("x\0y\n", 4))), std::string("x\0y\n", 4));
  EXPECT_EQ(readInputFile(write("empty", "")), "");
  // A FIFO: opened without blocking (no writer exists) and refused by what it is.
  ASSERT_EQ(::mkfifo(path("fifo").c_str(), 0644), 0);
  EXPECT_NE(usageError([&] { readInputFile(path("fifo")); }).find("is a FIFO, not a regular file"), std::string::npos);
  // A device behind a link: what is opened is judged, not the link.
  std::filesystem::create_symlink("/dev/zero", path("zero"));
  EXPECT_NE(usageError([&] { readInputFile(path("zero")); }).find("is a character device"), std::string::npos);
  EXPECT_NE(usageError([&] { readInputFile(dir_.string()); }).find("is a directory"), std::string::npos);
  EXPECT_NE(usageError([&] { readInputFile(path("none")); }).find("No such file or directory"), std::string::npos);
  std::filesystem::create_symlink(path("loop"), path("loop"));
  EXPECT_NE(usageError([&] { readInputFile(path("loop")); }).find("Too many levels of symbolic links"), std::string::npos);
  // Bounded by the size before reading: 100 bytes against a limit of 99.
  const std::string big = write("big", std::string(100, 'b'));
  EXPECT_EQ(readInputFile(big, 100).size(), 100u);
  EXPECT_NE(usageError([&] { readInputFile(big, 99); }).find("is 100 bytes, above the 99 bytes texbench reads"),
            std::string::npos);
  EXPECT_NO_THROW(requireRegularInput(big));
  EXPECT_THROW(requireRegularInput(path("fifo")), UsageError);
}

TEST(Utf8, ValidTextPassesAndTheFirstBadByteIsFound) {
  EXPECT_EQ(firstNonUtf8("plain ascii"), std::string_view::npos);
  EXPECT_EQ(firstNonUtf8("caf\xc3\xa9 \xe2\x82\xac \xf0\x9f\x98\x80"), std::string_view::npos);  // é € 😀
  EXPECT_EQ(firstNonUtf8("ab\xff"), 2u);
  EXPECT_EQ(firstNonUtf8("\xc3"), 0u);                  // cut inside a character
  EXPECT_EQ(firstNonUtf8("x\xc0\xaf"), 1u);             // an overlong '/'
  EXPECT_EQ(firstNonUtf8("\xed\xa0\x80"), 0u);          // a UTF-16 surrogate
  EXPECT_EQ(firstNonUtf8("\xf4\x90\x80\x80"), 0u);      // past U+10FFFF
  // Quoted as a message shows them: escaped, the valid characters kept.
  EXPECT_EQ(quoteValue("o8\xff\xc3\xa9"), "'o8\\xff\xc3\xa9'");
}

TEST(Seed, DecimalDigitsInRangeOnly) {
  EXPECT_EQ(parseSeed("--seed", "0"), 0u);
  EXPECT_EQ(parseSeed("--seed", "18446744073709551615"), 18446744073709551615ull);
  for (const char* bad : {"-1", "18446744073709551616", "+1", "1.0", "1e3", " 1", "", "0x10"})
    EXPECT_NE(usageError([&] { parseSeed("--seed", bad); }).find("is not a seed"), std::string::npos) << bad;
}

TEST(SplitArguments, AsAPosixShellSplitsWords) {
  using V = std::vector<std::string>;
  EXPECT_EQ(splitArguments("--a", "--size 64x64  --backend\tosmesa"), (V{"--size", "64x64", "--backend", "osmesa"}));
  EXPECT_EQ(splitArguments("--a", "--size '64x64'"), (V{"--size", "64x64"}));
  EXPECT_EQ(splitArguments("--a", "a' 'b \"c \\\"d\\\\\" e\\ f ''"), (V{"a b", "c \"d\\", "e f", ""}));
  EXPECT_EQ(splitArguments("--a", "'it''s'"), (V{"its"}));
  EXPECT_EQ(splitArguments("--a", ""), V{});
  EXPECT_NE(usageError([] { splitArguments("--base-args", "--size '64x64"); }).find("the ' at character 8 is never closed"),
            std::string::npos);
  EXPECT_NE(usageError([] { splitArguments("--a", "x \"y"); }).find("the \" at character 3 is never closed"), std::string::npos);
  EXPECT_NE(usageError([] { splitArguments("--a", "x\\"); }).find("ends in a backslash"), std::string::npos);
}

TEST(RunMeta, FieldsOfTheWrongTypeOrRangeAreRefusedNamingTheKey) {
  const nlohmann::ordered_json good = {{"width", 64},     {"height", 64},     {"renderer", "llvmpipe"},
                                       {"seed", 18446744073709551615ull}, {"status", "complete"},
                                       {"timing_source", "cpu-wall"},     {"shard", "2/3"},
                                       {"totals", {{"frames", 10}, {"frame_s", 0.5}}}};
  EXPECT_NO_THROW(checkRunMeta(good, "m.json"));
  EXPECT_NO_THROW(checkRunMeta(nlohmann::ordered_json::object(), "m.json"));  // an old run: defaults
  EXPECT_NO_THROW(checkRunMeta({{"a_newer_key", {1, 2}}}, "m.json"));       // keys texbench does not know
  const auto refused = [&](const char* key, nlohmann::ordered_json value) {
    nlohmann::ordered_json m = good;
    m[key] = std::move(value);
    return usageError([&] { checkRunMeta(m, "m.json"); });
  };
  EXPECT_NE(refused("width", "64").find("m.json: \"width\" holds '\"64\"', not a whole number in 1..65536"),
            std::string::npos);
  EXPECT_NE(refused("width", 0).find("\"width\""), std::string::npos);
  EXPECT_NE(refused("width", 64.5).find("\"width\""), std::string::npos);
  EXPECT_NE(refused("seed", -1).find("\"seed\""), std::string::npos);
  EXPECT_NE(refused("renderer", 7).find("not a string"), std::string::npos);
  EXPECT_NE(refused("timing_source", "bogus").find("one of cpu-wall, gpu-query"), std::string::npos);
  EXPECT_NE(refused("status", "done").find("one of running, complete, interrupted"), std::string::npos);
  EXPECT_NE(refused("shard", "3/2").find("a shard I/N"), std::string::npos);
  EXPECT_NE(refused("totals", 5).find("not an object"), std::string::npos);
  EXPECT_NE(refused("totals", {{"frames", -1}}).find("m.json: totals.frames holds '-1'"), std::string::npos);
  EXPECT_NE(refused("totals", {{"frames", 1e300}}).find("totals.frames"), std::string::npos);
  EXPECT_NE(refused("totals", {{"frames", 0.5}}).find("not a whole number"), std::string::npos);
  EXPECT_NE(refused("totals", {{"setup_s", "1"}}).find("totals.setup_s"), std::string::npos);
}

TEST(RunTotals, ReadBackAsWrittenAndAbsentAsZero) {
  RunTotals t;
  t.setup_s = 1.5;
  t.frames = 9007199254740992ull;  // 2^53: the largest count read back exactly
  t.launches = 3;
  t.launch_s = 0.25;
  const RunTotals back = totalsFromJson(totalsJson(t));
  EXPECT_EQ(back.frames, t.frames);
  EXPECT_EQ(back.launches, 3);
  EXPECT_DOUBLE_EQ(back.setup_s, 1.5);
  EXPECT_EQ(totalsFromJson(nlohmann::ordered_json()).frames, 0u);
  EXPECT_THROW(totalsFromJson({{"launches", 2147483648.0}}), UsageError);
}

}  // namespace
}  // namespace texbench::testing
