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

namespace texbench {

TEST(GalliumDriver, ParsesTheDriversOsmesaTakes) {
  EXPECT_EQ(parseDriver("llvmpipe", Backend::osmesa), GalliumDriver::llvmpipe);
  EXPECT_EQ(parseDriver("softpipe", Backend::osmesa), GalliumDriver::softpipe);
  for (GalliumDriver d : galliumDrivers()) EXPECT_EQ(parseDriver(driverName(d), Backend::osmesa), d);
  EXPECT_EQ(galliumDrivers().size(), 2u);
}

TEST(GalliumDriver, UnknownDriverIsRefusedWithTheList) {
  try {
    parseDriver("swr", Backend::osmesa);
    FAIL() << "expected UsageError";
  } catch (const UsageError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("'swr'"), std::string::npos) << what;
    EXPECT_NE(what.find("llvmpipe, softpipe"), std::string::npos) << what;
  }
  EXPECT_THROW(parseDriver("Softpipe", Backend::osmesa), UsageError);
  EXPECT_THROW(parseDriver("", Backend::osmesa), UsageError);
}

TEST(GalliumDriver, EglTakesNoDriver) {
  // EGL's device platform chooses the driver by device; GALLIUM_DRIVER there could silently
  // swap the renderer under a run that names a device.
  try {
    parseDriver("softpipe", Backend::egl);
    FAIL() << "expected UsageError";
  } catch (const UsageError& e) {
    EXPECT_NE(std::string(e.what()).find("needs --backend osmesa"), std::string::npos) << e.what();
  }
}

TEST(GlApi, ParsesItsTwoNamesAndRefusesOthers) {
  EXPECT_EQ(parseApi("gl"), GlApi::gl);
  EXPECT_EQ(parseApi("gles"), GlApi::gles);
  EXPECT_EQ(apiName(GlApi::gles), "gles");
  try {
    parseApi("gles2");
    FAIL() << "gles2 accepted";
  } catch (const UsageError& e) {
    EXPECT_NE(std::string(e.what()).find("use --api gl"), std::string::npos) << e.what();
  }
}

TEST(StackFlags, NameOnlyWhatPicksTheStack) {
  EXPECT_EQ(stackFlags({Backend::egl, 1, std::nullopt, GlApi::gl, ""}), "--backend egl --device 1");
  EXPECT_EQ(stackFlags({Backend::osmesa, std::nullopt, GalliumDriver::softpipe, GlApi::gl, ""}),
            "--backend osmesa --driver softpipe");
  EXPECT_EQ(stackFlags({Backend::osmesa, std::nullopt, std::nullopt, GlApi::gl, ""}), "--backend osmesa");
  EXPECT_EQ(stackFlags({Backend::egl, std::nullopt, std::nullopt, GlApi::gl, "tgl"}), "--target tgl");  // a compile-only stack
  EXPECT_EQ(stackFlags({Backend::egl, 0, std::nullopt, GlApi::gles, ""}), "--backend egl --device 0 --api gles");
}

}  // namespace texbench
