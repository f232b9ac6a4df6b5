#include <gtest/gtest.h>

#include "core/embedded_files.hpp"
#include "core/errors.hpp"

namespace texbench {

TEST(EmbeddedFiles, HoldTheShadersTreeVerbatim) {
  const std::string_view text = embeddedShader("calibration/alu_loop.frag");
  EXPECT_EQ(text.substr(0, 17), "#version 330 core");
  EXPECT_NE(text.find("u_iterations"), std::string_view::npos);
  for (const EmbeddedFile& f : embeddedShaderFiles()) {
    EXPECT_FALSE(f.text.empty()) << f.path;
    EXPECT_EQ(f.path.find('\\'), std::string_view::npos) << f.path;
  }
}

TEST(EmbeddedFiles, UnknownPathIsAUsageErrorNamingIt) {
  try {
    embeddedShader("nope/missing.frag");
    FAIL();
  } catch (const UsageError& e) {
    EXPECT_NE(std::string(e.what()).find("shaders/nope/missing.frag"), std::string::npos);
  }
}

}  // namespace texbench
