// `texbench list` and `texbench inspect` end to end, bad inputs included.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>

#include "run_command.hpp"
#include "support/scratch_dir.hpp"

namespace texbench::testing {
namespace {

using Scratch = ScratchDir;

}  // namespace

TEST(List, ShowsEveryMeshTextureAndMapping) {
  const CommandResult r = runTexbench({"list"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const char* word : {"plane", "box", "sphere", "cylinder", "torus", "bunny", "bricks", "four-shapes",
                           "rock", "planar-x", "cylindrical", "spherical", "69666 triangles"}) {
    EXPECT_NE(r.out.find(word), std::string::npos) << word;
  }
  EXPECT_NE(r.out.find("128 / 8192 / 131072 / 2097152"), std::string::npos)
      << r.out;  // plane at 8, 64, 256, 1024
}

TEST(List, JsonHoldsRangesCountsAndDefaults) {
  const CommandResult r = runTexbench({"list", "--meshes", "--json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j["meshes"].size(), 6u);
  EXPECT_FALSE(j.contains("textures"));
  const auto& sphere = j["meshes"][2];
  EXPECT_EQ(sphere["name"], "sphere");
  EXPECT_EQ(sphere["default_mapping"], "spherical");
  EXPECT_EQ(sphere["min_tess"], 3);
  EXPECT_EQ(sphere["triangles"]["64"], 3968);
  EXPECT_EQ(j["meshes"][5]["default_triangles"], 69666);
}

TEST_F(Scratch, InspectBuildsUploadsAndSavesTheMaps) {
  const std::string maps = (dir_ / "maps").string();
  const CommandResult r =
      runTexbench({"inspect", "--mesh", "torus", "--tess", "12", "--texture", "four-shapes", "--texture-size",
                   "32", "--cone", "--save-maps", maps, "--json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["mesh"]["triangles"], 2 * 12 * 6);
  EXPECT_EQ(j["mesh"]["mapping"], "param");
  EXPECT_EQ(j["texture"]["width"], 32);
  EXPECT_TRUE(j["texture"]["cone_map_ms"].is_number());
  for (const char* f : {"height.png", "albedo.png", "normal.png", "emboss.png", "cone.exr"}) {
    EXPECT_TRUE(std::filesystem::exists(dir_ / "maps" / f)) << f;
    EXPECT_GT(std::filesystem::file_size(dir_ / "maps" / f), 0u) << f;
  }
  // The maps feed a later run as an image texture.
  const CommandResult again = runTexbench({"inspect", "--texture", maps + "/height.png", "--json"});
  ASSERT_EQ(again.exit_code, 0) << again.err;
  EXPECT_EQ(nlohmann::json::parse(again.out)["texture"]["width"], 32);
}

TEST_F(Scratch, InspectRefusesEveryBadInputWithOneLine) {
  expectUsageError(runTexbench({"inspect", "--mesh", "teapot"}), "unknown mesh 'teapot'");
  expectUsageError(runTexbench({"inspect", "--tess", "0"}), "outside plane's range 1..16384");
  expectUsageError(runTexbench({"inspect", "--tess", "16384"}), "needs 18.0 GiB");
  expectUsageError(runTexbench({"inspect", "--mesh", "bunny", "--tess", "8"}), "fixed model");
  expectUsageError(runTexbench({"inspect", "--mapping", "cubic"}), "unknown mapping 'cubic'");
  expectUsageError(runTexbench({"inspect", "--texture", "marble"}), "unknown texture 'marble'");
  expectUsageError(runTexbench({"inspect", "--texture-size", "100"}), "not a power of two");
  expectUsageError(runTexbench({"inspect", "--mesh", (dir_ / "absent.obj").string()}), "does not exist");
  expectUsageError(
      runTexbench({"inspect", "--mesh", write("nan.obj", "v 0 0 0\nv nan 0 0\nv 0 1 0\nf 1 2 3\n")}),
      "nan.obj:2: coordinate 'nan' is not finite");
  expectUsageError(runTexbench({"inspect", "--mesh", write("syntax.obj", "v 0 0 0\nvx 1 0 0\n")}),
                   "syntax.obj:2: unknown statement 'vx'");
  expectUsageError(runTexbench({"inspect", "--texture", (dir_ / "none.png").string()}), "does not exist");
  expectUsageError(runTexbench({"inspect", "--texture", write("corrupt.png", "\x89PNG\r\n\x1a\nnot really")}),
                   "cannot read image");
  expectUsageError(runTexbench({"inspect", "--normal-scale", "-1"}), "--normal-scale");
  expectUsageError(runTexbench({"inspect", "--tess", "1024", "--memory-limit", "16"}),
                   "above the 16.0 MiB limit");
  expectUsageError(runTexbench({"inspect", "--memory-limit", "0"}), "--memory-limit");
}

TEST_F(Scratch, InspectMeshWithoutNormalsComputesThem) {
  const std::string tet =
      write("tet.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\nf 1 2 2\n");
  const CommandResult r = runTexbench({"inspect", "--mesh", tet, "--json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["mesh"]["triangles"], 4);
  EXPECT_EQ(j["mesh"]["dropped_degenerate"], 1);
  EXPECT_EQ(j["mesh"]["mapping"], "box");
}

}  // namespace texbench::testing
