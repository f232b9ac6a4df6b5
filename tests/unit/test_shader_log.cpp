#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "gl/shader_log.hpp"

namespace texbench {
namespace {
const std::vector<std::string> kFiles = {"shaders/relief.frag", "shaders/common/lighting.glsl"};
}

TEST(ShaderLog, MesaFormatGetsFileLineAndColumn) {
  EXPECT_EQ(annotateShaderLog("0:12(5): error: `x' undeclared\n", kFiles),
            "shaders/relief.frag:12:5: error: `x' undeclared");
  EXPECT_EQ(annotateShaderLog("1:3(10): warning: unused", kFiles),
            "shaders/common/lighting.glsl:3:10: warning: unused");
}

TEST(ShaderLog, NvidiaFormat) {
  EXPECT_EQ(annotateShaderLog("1(40) : error C1008: undefined variable \"n\"", kFiles),
            "shaders/common/lighting.glsl:40: error C1008: undefined variable \"n\"");
}

TEST(ShaderLog, AmdAndIntelFormat) {
  EXPECT_EQ(annotateShaderLog("ERROR: 0:7: 'foo' : undeclared identifier", kFiles),
            "shaders/relief.frag:7: error: 'foo' : undeclared identifier");
}

TEST(ShaderLog, StridedLineNumbersNameTheirFileWhateverTheSourceNumber) {
  // Mesa 22 reports some errors under source 0 although a #line said file 1.
  EXPECT_EQ(annotateShaderLog("0:100002(25): error: `v' undeclared", kFiles),
            "shaders/common/lighting.glsl:2:25: error: `v' undeclared");
  EXPECT_EQ(annotateShaderLog("1(100040) : error C1008: x", kFiles),
            "shaders/common/lighting.glsl:40: error C1008: x");
}

TEST(ShaderLog, LineDirectiveKeepsFileZeroPlainAndStridesTheOthers) {
  EXPECT_EQ(lineDirective(0, 3), "#line 3 0");
  EXPECT_EQ(lineDirective(1, 1), "#line 100001 1");
  EXPECT_EQ(lineDirective(2, 17), "#line 200017 2");
}

TEST(ShaderLog, UnknownSourceNumberIsNamedNotDropped) {
  EXPECT_EQ(annotateShaderLog("9:1(1): error: x", kFiles), "source string 9:1:1: error: x");
}

TEST(ShaderLog, OtherLinesPassThroughAndBlankOnesGo) {
  EXPECT_EQ(annotateShaderLog("error: linking failed\n\n0:2(1): error: y\r\n", kFiles),
            "error: linking failed\nshaders/relief.frag:2:1: error: y");
  EXPECT_EQ(annotateShaderLog("", kFiles), "");
}

}  // namespace texbench
