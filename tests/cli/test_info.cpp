#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "run_command.hpp"

namespace texbench::testing {
namespace {

class InfoJson : public ::testing::TestWithParam<std::string> {};

}  // namespace

TEST_P(InfoJson, ParsesAndHoldsEveryField) {
  const CommandResult r = runTexbench({"info", "--backend", GetParam(), "--json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(r.err.empty()) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);  // throws, failing the test, on garbage
  ASSERT_TRUE(j.is_object());
  for (const char* key :
       {"schema_version", "texbench_version", "backend", "device", "devices", "vendor", "renderer", "version",
        "glsl_version", "context_version", "profile", "max_texture_size", "max_samples",
        "tessellation_shaders", "timer_query_bits", "timer_query", "timing_source", "limitations", "notes"}) {
    EXPECT_TRUE(j.contains(key)) << "missing key " << key;
  }
  EXPECT_EQ(j["backend"], GetParam());
  EXPECT_EQ(j["schema_version"], 1);
  EXPECT_NE(j["renderer"].get<std::string>().find("llvmpipe"), std::string::npos);
  EXPECT_EQ(j["context_version"], "4.5");
  EXPECT_EQ(j["tessellation_shaders"], true);
  EXPECT_EQ(j["timer_query_bits"], 64);
  for (const char* key : {"index", "name", "hardware", "kind"}) EXPECT_TRUE(j["device"].contains(key)) << key;
  EXPECT_EQ(j["device"]["hardware"], false);
  const auto& t = j["timer_query"];
  for (const char* key :
       {"trusted", "gpu_median_ms", "wall_median_ms", "ratio", "frames", "workload", "reason"}) {
    EXPECT_TRUE(t.contains(key)) << "timer_query lacks " << key;
  }
  EXPECT_EQ(t["trusted"], false);  // llvmpipe: the queries miss the rasteriser threads
  EXPECT_EQ(j["timing_source"], "cpu-wall");
  EXPECT_GT(t["wall_median_ms"].get<double>(), 0.0);
  EXPECT_GE(t["frames"].get<int>(), 3);
}

TEST_P(InfoJson, TextFormSaysTheTimingSource) {
  const CommandResult r = runTexbench({"info", "--backend", GetParam()});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("renderer          llvmpipe"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("timing source     cpu-wall"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("backend           " + GetParam()), std::string::npos) << r.out;
}

INSTANTIATE_TEST_SUITE_P(Backends, InfoJson, ::testing::Values("egl", "osmesa"));

TEST(Info, DefaultBackendIsEgl) {
  const CommandResult r = runTexbench({"info", "--json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(nlohmann::json::parse(r.out)["backend"], "egl");
}

TEST(Info, LowerGlVersionIsAcceptedAndReported) {
  // Mesa caps its contexts at the override, so the 4.5..4.0 requests are refused.
  const CommandResult r = runTexbench({"info", "--json"}, {{"MESA_GL_VERSION_OVERRIDE", "3.3"}});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["context_version"], "3.3");
  ASSERT_FALSE(j["notes"].empty());
  EXPECT_NE(j["notes"][0].get<std::string>().find("4.5 core refused"), std::string::npos);
}

}  // namespace texbench::testing
