#include <gtest/gtest.h>

#include "core/errors.hpp"
#include "gl/backend.hpp"

namespace texbench {

TEST(Backend, ParsesBothNamesAndRoundTrips) {
  EXPECT_EQ(parseBackend("egl"), Backend::egl);
  EXPECT_EQ(parseBackend("osmesa"), Backend::osmesa);
  EXPECT_EQ(backendName(parseBackend("egl")), "egl");
  EXPECT_EQ(backendName(parseBackend("osmesa")), "osmesa");
}

TEST(Backend, UnknownNameIsAUsageErrorNamingTheValueAndTheChoices) {
  try {
    parseBackend("vulkan");
    FAIL() << "expected UsageError";
  } catch (const UsageError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("'vulkan'"), std::string::npos) << what;
    EXPECT_NE(what.find("egl"), std::string::npos) << what;
    EXPECT_NE(what.find("osmesa"), std::string::npos) << what;
  }
  EXPECT_THROW(parseBackend("EGL"), UsageError);  // names are exact, as the docs spell them
  EXPECT_THROW(parseBackend(""), UsageError);
}

}  // namespace texbench
