#include <gtest/gtest.h>

#include "core/errors.hpp"
#include "gl/gl.hpp"
#include "gl_fixture.hpp"

namespace texbench::testing {

using ContextTest = GlTest;

TEST_P(ContextTest, MakesACoreContextOf45OnLlvmpipe) {
  const ContextInfo& info = context_->info();
  EXPECT_EQ(info.backend, GetParam());
  EXPECT_GE(info.version, (GlVersion{4, 5}));
  EXPECT_EQ(caps_.context_version, info.version);
  EXPECT_NE(caps_.renderer.find("llvmpipe"), std::string::npos) << caps_.renderer;
  EXPECT_FALSE(info.device.hardware);
  ASSERT_FALSE(info.devices.empty());
  EXPECT_TRUE(context_->debugEnabled());
  GLint profile = 0;
  glGetIntegerv(GL_CONTEXT_PROFILE_MASK, &profile);
  EXPECT_TRUE(profile & GL_CONTEXT_CORE_PROFILE_BIT);
  EXPECT_TRUE(caps_.tessellation_shaders);
  EXPECT_GT(caps_.max_texture_size, 0);
}

TEST_P(ContextTest, GlErrorsBecomeGlErrorAtTheNextCheck) {
  EXPECT_NO_THROW(context_->check("a clean start"));
  glBindBuffer(0xDEAD, 0);  // an invalid target: GL_INVALID_ENUM, a high-severity debug message
  try {
    context_->check("the bad bind");
    FAIL() << "expected GlError";
  } catch (const GlError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("the bad bind"), std::string::npos) << what;
    EXPECT_NE(what.find("GL_INVALID_ENUM"), std::string::npos) << what;
    EXPECT_NE(what.find("KHR_debug"), std::string::npos) << what;
  }
  EXPECT_NO_THROW(context_->check("after the error was taken"));
}

TEST_P(ContextTest, DeviceOutOfRangeIsAUsageErrorListingTheDevices) {
  context_.reset();  // one context at a time
  ContextRequest request;
  request.backend = GetParam();
  request.device = 42;
  try {
    createContext(request);
    FAIL() << "expected UsageError";
  } catch (const UsageError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("--device 42"), std::string::npos) << what;
    EXPECT_NE(what.find("0: "), std::string::npos) << what;
  }
}

TEST_P(ContextTest, ExplicitDeviceZeroIsTheSoftwareDevice) {
  context_.reset();
  ContextRequest request;
  request.backend = GetParam();
  request.device = 0;
  const auto context = createContext(request);
  EXPECT_EQ(context->info().device.index, 0);
  EXPECT_EQ(listDevices(GetParam()).size(), context->info().devices.size());
}

TEXBENCH_GL_TEST_SUITE(ContextTest);

}  // namespace texbench::testing
