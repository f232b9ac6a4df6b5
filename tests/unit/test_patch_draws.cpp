// Patches drawn a few at a time under a driver's vertex limit (render/patch_draws.hpp): which
// renderers have one, the bound per patch, probes that cover the mesh's indices exactly once,
// and the probes joined into draws up to the aim.
#include <gtest/gtest.h>

#include <utility>
#include <vector>

#include "render/patch_draws.hpp"

namespace texbench {
namespace {

std::vector<std::pair<std::size_t, std::size_t>> draws(std::size_t indices, std::size_t per_draw) {
  std::vector<std::pair<std::size_t, std::size_t>> out;
  forEachPatchDraw(indices, 3, per_draw, [&](std::size_t first, std::size_t count) { out.emplace_back(first, count); });
  return out;
}

}  // namespace

TEST(PatchDraws, MesasSoftwareRasterisersHaveTheDrawModulesLimitAndGpusNone) {
  EXPECT_EQ(tessVerticesPerDraw("llvmpipe (LLVM 15.0.6, 256 bits)"), 65536);
  EXPECT_EQ(tessVerticesPerDraw("softpipe"), 65536);
  EXPECT_EQ(tessVerticesPerDraw("NVIDIA H100 80GB HBM3/PCIe/SSE2"), 0);
  EXPECT_EQ(tessVerticesPerDraw("Mesa Intel(R) Xe Graphics (TGL GT2)"), 0);
  EXPECT_EQ(tessVerticesPerDraw("AMD Radeon RX 6800 (navi21, LLVM 15.0.6, DRM 3.49, 6.1.0)"), 0);
  EXPECT_EQ(tessVerticesPerDraw(""), 0);
}

TEST(PatchDraws, APatchAtTheTopLevelIsBoundedByAQuadsGrid) {
  // A quad patch with every level L has (L + 1)^2 vertices; a triangle's at 64 has 3169.
  EXPECT_EQ(maxVerticesPerPatch(64), 4225);
  EXPECT_EQ(maxVerticesPerPatch(1), 4);
  EXPECT_EQ(maxVerticesPerPatch(0), 4);  // no level known: one segment
}

TEST(PatchDraws, PatchesPerDrawKeepEveryDrawUnderTheLimit) {
  // 15 x 4225 = 63375 <= 65536 < 16 x 4225 = 67600.
  EXPECT_EQ(patchesPerDraw(65536, 64), 15u);
  EXPECT_EQ(patchesPerDraw(0, 64), 0u);      // no limit: one draw
  EXPECT_EQ(patchesPerDraw(100, 64), 1u);    // a patch past the limit alone still draws
  EXPECT_EQ(patchesPerDraw(65536, 1), 16384u);
}

TEST(PatchDraws, TheDrawsCoverTheIndicesOnceInOrderInWholePatches) {
  // The plane at tess 16: 512 triangles, 1536 indices; 15 patches (45 indices) a draw.
  const auto d = draws(1536, 15);
  ASSERT_EQ(d.size(), 35u);  // ceil(512 / 15)
  std::size_t next = 0;
  for (const auto& [first, count] : d) {
    EXPECT_EQ(first, next);
    EXPECT_EQ(count % 3, 0u);
    EXPECT_LE(count, 45u);
    next = first + count;
  }
  EXPECT_EQ(next, 1536u);
  EXPECT_EQ(d.back().second, 1536u - 34u * 45u);  // the rest, 6 indices
  EXPECT_EQ(draws(1536, 0), (std::vector<std::pair<std::size_t, std::size_t>>{{0, 1536}}));
  EXPECT_EQ(draws(1536, 512), (std::vector<std::pair<std::size_t, std::size_t>>{{0, 1536}}));
  EXPECT_TRUE(draws(0, 15).empty());
  EXPECT_TRUE(draws(0, 0).empty());
}

TEST(PatchDraws, ProbesAreJoinedUpToTheAimAndOneOverItStaysAlone) {
  // 10 patches (30 indices) probed 3 at a time: probes of 3, 3, 3 and 1 patches.
  const std::vector<long> v = {1000, 1000, 3000, 200};
  // 1000 + 1000 fill a draw of 2000; the 3000 probe is past it, alone; 200 beside it would be too.
  EXPECT_EQ(joinPatchDraws(v, 30, 3, 3, 2000), (std::vector<IndexRange>{{0, 18}, {18, 9}, {27, 3}}));
  EXPECT_EQ(joinPatchDraws(v, 30, 3, 3, 3200), (std::vector<IndexRange>{{0, 18}, {18, 12}}));
  EXPECT_EQ(joinPatchDraws(v, 30, 3, 3, 100000), (std::vector<IndexRange>{{0, 30}}));
  EXPECT_EQ(joinPatchDraws(v, 30, 3, 3, 10), (std::vector<IndexRange>{{0, 9}, {9, 9}, {18, 9}, {27, 3}}));
  // Not counted (no pipeline statistics): every probe is a draw.
  EXPECT_EQ(joinPatchDraws({}, 30, 3, 3, 100000), (std::vector<IndexRange>{{0, 9}, {9, 9}, {18, 9}, {27, 3}}));
  EXPECT_TRUE(joinPatchDraws({}, 0, 3, 3, 4096).empty());
}

TEST(PatchDraws, TheDefaultPlanesLevelFourIsThreeDrawsAndLevelSixtyFourAProbeADraw) {
  // The tess-64 plane: 8192 patches; probes of 15 (worst case at level 64), 19 vertices a
  // level-4 patch: 285 a probe, 14 probes a draw of 3990 (<= 4096).
  const std::size_t probes = (8192 + 14) / 15;
  const auto draws = joinPatchDraws(std::vector<long>(probes, 15 * 19), 8192 * 3, 3, 15, kTessVerticesPerDrawAim);
  EXPECT_EQ(draws.size(), (probes + 13) / 14);
  EXPECT_EQ(draws.front(), (IndexRange{0, 14 * 45}));
  // Level 64 on the tess-16 plane: 3169 vertices a patch, 47,535 a probe, past the aim: alone.
  EXPECT_EQ(joinPatchDraws(std::vector<long>(35, 47535), 1536, 3, 15, kTessVerticesPerDrawAim).size(), 35u);
}

}  // namespace texbench
