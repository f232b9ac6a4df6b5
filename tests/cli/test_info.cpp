#include <gtest/gtest.h>

#include <cstdlib>

#include <nlohmann/json.hpp>

#include <map>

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
  // In the sanitizer build, LeakSanitizer's exit-time tracer takes a SIGSEGV in this one
  // invocation ("Tracer caught signal 11": the tracer itself, not a leak report) since issue 46's
  // build changed the binary's layout; `info --json --backend egl` and every other info test keep
  // the leak check, so it is switched off here alone (a release build ignores the variable).
  const char* asan = std::getenv("ASAN_OPTIONS");
  const CommandResult r =
      runTexbench({"info", "--json"}, {{"ASAN_OPTIONS", std::string(asan ? asan : "") + ":detect_leaks=0"}});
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

TEST(InfoAll, ListsEveryStackWithItsTimerVerdict) {
  // This machine's stacks: llvmpipe through EGL's device platform, llvmpipe and softpipe through
  // OSMesa. Only softpipe's queries measure the rendering.
  const CommandResult r = runTexbench({"info", "--all", "--json"}, {}, 180);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  ASSERT_TRUE(j["stacks"].is_array());
  std::map<std::string, nlohmann::json> by_flags;
  // The drawing stacks; the compile-only ones (Intel's compilers on the drm-shim, where it is
  // built) have their own test (test_compile.cpp).
  for (const auto& s : j["stacks"])
    if (!s.value("compile_only", false)) by_flags[s["flags"].get<std::string>()] = s;
  ASSERT_TRUE(by_flags.count("--backend egl --device 0")) << r.out;
  ASSERT_TRUE(by_flags.count("--backend osmesa --driver llvmpipe")) << r.out;
  ASSERT_TRUE(by_flags.count("--backend osmesa --driver softpipe")) << r.out;
  for (const auto& [flags, s] : by_flags) {
    ASSERT_EQ(s["available"], true) << flags << ": " << s["reason"];
    for (const char* key : {"label", "backend", "driver", "renderer", "version", "context_version", "timer_query",
                            "timing_source", "limitations"})
      EXPECT_TRUE(s.contains(key)) << flags << " lacks " << key;
  }
  const auto& soft = by_flags["--backend osmesa --driver softpipe"];
  EXPECT_EQ(soft["renderer"], "softpipe");
  EXPECT_EQ(soft["label"], "softpipe (osmesa)");
  EXPECT_EQ(soft["timer_query"]["trusted"], true);
  EXPECT_EQ(soft["timing_source"], "gpu-query");
  ASSERT_EQ(soft["limitations"].size(), 1u);
  EXPECT_NE(soft["limitations"][0]["affects"].get<std::string>().find("tess-displacement"), std::string::npos);
  const auto& egl = by_flags["--backend egl --device 0"];
  EXPECT_EQ(egl["label"], "llvmpipe (egl)");
  EXPECT_EQ(egl["timer_query"]["trusted"], false);
  EXPECT_EQ(by_flags["--backend osmesa --driver llvmpipe"]["timing_source"], "cpu-wall");
}

TEST(InfoAll, AStackThatCannotMakeAContextIsListedWithItsReason) {
  // Below the 3.3 floor every stack refuses; the listing still completes, naming why.
  const CommandResult r = runTexbench({"info", "--all", "--json"}, {{"MESA_GL_VERSION_OVERRIDE", "3.1"}}, 180);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  ASSERT_GE(j["stacks"].size(), 3u);
  bool es = false;
  for (const auto& s : j["stacks"]) {
    if (s.value("compile_only", false)) continue;  // test_compile.cpp
    // Mesa's override caps desktop GL only: the GL ES stack still answers, as GL ES 3.2.
    if (s.value("flags", "").find("--api gles") != std::string::npos) {
      EXPECT_EQ(s["available"], true) << s.dump();
      EXPECT_EQ(s["label"], "llvmpipe (egl, gles)") << s.dump();
      es = true;
      continue;
    }
    EXPECT_EQ(s["available"], false) << s.dump();
    EXPECT_NE(s["reason"].get<std::string>().find("3.3 core"), std::string::npos) << s.dump();
  }
  EXPECT_TRUE(es) << "no GL ES stack listed";
  // One `info --all` (JSON) only: the text form prints the same probe's reason on its
  // "unavailable" line, and a second run cost 30 s under the sanitizers.
}

}  // namespace texbench::testing
