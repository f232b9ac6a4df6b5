#include <gtest/gtest.h>

#include <algorithm>

#include "gl/capabilities.hpp"

namespace texbench {
namespace {

GlCapabilities full45() {
  GlCapabilities c;
  c.context_version = {4, 5};
  c.max_vertex_texture_units = 16;
  c.timer_query_bits = 64;
  c.tessellation_shaders = true;
  c.khr_debug = true;
  c.program_binary_length = true;
  c.pipeline_statistics = true;
  return c;
}

bool mentions(const std::vector<Limitation>& limits, const std::string& technique) {
  return std::any_of(limits.begin(), limits.end(),
                     [&](const Limitation& l) { return l.affects.find(technique) != std::string::npos; });
}

}  // namespace

TEST(Limitations, NoneOnAFullDriver) {
  EXPECT_TRUE(limitations(full45()).empty());
}

TEST(Limitations, NoTessellationRulesOutTessDisplacementOnly) {
  GlCapabilities c = full45();
  c.tessellation_shaders = false;
  const auto limits = limitations(c);
  ASSERT_EQ(limits.size(), 1u);
  EXPECT_EQ(limits[0].feature, "tessellation shaders");
  EXPECT_TRUE(mentions(limits, "tess-displacement"));
}

TEST(Limitations, LlvmpipesTessellatedVertexLimitIsSaidWithThePatchesADraw) {
  GlCapabilities c = full45();
  c.renderer = "llvmpipe (LLVM 15.0.6, 256 bits)";
  c.max_tess_gen_level = 64;
  c.tess_vertices_per_draw = 65536;
  const auto limits = limitations(c);
  ASSERT_EQ(limits.size(), 1u);
  EXPECT_EQ(limits[0].feature, "tessellated vertices per draw");
  EXPECT_NE(limits[0].needs.find("65535"), std::string::npos) << limits[0].needs;
  EXPECT_NE(limits[0].affects.find("tess-displacement: patches counted in draws of 15, then drawn about 4096"),
            std::string::npos)
      << limits[0].affects;
  c.tessellation_shaders = false;  // softpipe: the limit, and no tessellation to meet it
  const auto soft = limitations(c);
  ASSERT_EQ(soft.size(), 1u);
  EXPECT_EQ(soft[0].feature, "tessellation shaders");
}

TEST(Limitations, EachMissingFeatureIsReported) {
  GlCapabilities c;  // nothing at all
  const auto limits = limitations(c);
  EXPECT_EQ(limits.size(), 6u);
  EXPECT_TRUE(mentions(limits, "displacement"));
  EXPECT_TRUE(mentions(limits, "vertices_shaded"));
  EXPECT_TRUE(mentions(limits, "program_bytes"));
  EXPECT_TRUE(mentions(limits, "gpu_ms"));
  for (const Limitation& l : limits) {
    EXPECT_FALSE(l.needs.empty()) << l.feature;
  }
}

}  // namespace texbench
