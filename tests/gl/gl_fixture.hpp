#pragma once
// GL tests run once per backend on whatever device the backend prefers (llvmpipe in CI).
#include <gtest/gtest.h>

#include <filesystem>
#include <memory>
#include <ostream>
#include <string>

#include "gl/capabilities.hpp"
#include "gl/context.hpp"
#include "textures/image_io.hpp"

namespace texbench::testing {

class GlTest : public ::testing::TestWithParam<Backend> {
 protected:
  void SetUp() override {
    ContextRequest request;
    request.backend = GetParam();
    request.debug = true;  // every GL test also runs with KHR_debug errors raised
    context_ = createContext(request);
    caps_ = queryCapabilities(*context_);
  }
  void TearDown() override {
    if (context_ && !HasFailure()) context_->check("test teardown");
  }

  // Writes an image a failed comparison produced, so it can be looked at; returns its path.
  static std::string keepImage(const Image& image, const std::string& what) {
    std::filesystem::create_directories(TEXBENCH_TEST_OUTPUT_DIR);
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    std::string name = std::string(info->test_suite_name()) + "." + info->name() + "." + what + ".png";
    for (char& c : name)
      if (c == '/') c = '_';
    std::string path = std::string(TEXBENCH_TEST_OUTPUT_DIR) + "/" + name;
    writeImage(image, path);
    return path;
  }

  std::unique_ptr<Context> context_;
  GlCapabilities caps_;
};

}  // namespace texbench::testing

namespace texbench {
// Names the parameter in gtest's output instead of printing its bytes.
inline void PrintTo(Backend backend, std::ostream* os) {
  *os << backendName(backend);
}
}  // namespace texbench

namespace texbench::testing {

inline std::string backendParamName(const ::testing::TestParamInfo<Backend>& info) {
  return std::string(backendName(info.param));
}

#define TEXBENCH_GL_TEST_SUITE(Suite)                                                         \
  INSTANTIATE_TEST_SUITE_P(Backends, Suite, ::testing::Values(Backend::egl, Backend::osmesa), \
                           ::texbench::testing::backendParamName)

}  // namespace texbench::testing
