#include <gtest/gtest.h>

#include <unistd.h>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>

#include <glm/glm.hpp>

#include "core/errors.hpp"
#include "support/scratch_dir.hpp"
#include "textures/cone_map.hpp"
#include "textures/cone_map_cache.hpp"
#include "textures/derived_maps.hpp"
#include "textures/image_io.hpp"
#include "textures/noise.hpp"
#include "textures/procedural.hpp"
#include "textures/texture_source.hpp"

namespace texbench {
namespace {

// FNV-1a over the heights quantised to 16 bits and the albedo bytes.
std::uint64_t fingerprint(const HeightTexture& t) {
  std::uint64_t h = 1469598103934665603ull;
  const auto mix = [&h](std::uint8_t b) { h = (h ^ b) * 1099511628211ull; };
  for (float v : t.height.data) {
    const auto q = static_cast<std::uint16_t>(std::lround(v * 65535.0f));
    mix(static_cast<std::uint8_t>(q & 0xFF));
    mix(static_cast<std::uint8_t>(q >> 8));
  }
  for (std::uint8_t b : t.albedo.rgba) mix(b);
  return h;
}

FloatImage field(int size, float (*f)(float, float)) {
  FloatImage img(size, size, 1);
  for (int y = 0; y < size; ++y)
    for (int x = 0; x < size; ++x)
      img.at(x, y) = f((static_cast<float>(x) + 0.5f) / static_cast<float>(size),
                       1.0f - (static_cast<float>(y) + 0.5f) / static_cast<float>(size));  // v runs up
  return img;
}

constexpr float kTwoPi = 6.28318530717958647692f;

using TempDir = testing::ScratchDir;

}  // namespace

TEST(Procedural, SameBytesOnEveryRun) {
  // Recorded once; a change here means every texture-dependent result changes too.
  const std::uint64_t expected[] = {6904561075213010664ull, 8243953731885375275ull, 2132785357745389741ull};
  int i = 0;
  for (const ProceduralInfo& p : procedurals()) {
    const HeightTexture a = generateProcedural(p.kind, 64);
    const HeightTexture b = generateProcedural(p.kind, 64);
    EXPECT_EQ(a.height.data, b.height.data) << p.name;
    EXPECT_EQ(a.albedo.rgba, b.albedo.rgba) << p.name;
    EXPECT_EQ(fingerprint(a), expected[i++]) << p.name << " fingerprint " << fingerprint(a);
  }
}

TEST(Procedural, HeightsSpanTheUnitRangeAndTileSeamlessly) {
  for (const ProceduralInfo& p : procedurals()) {
    const HeightTexture t = generateProcedural(p.kind, 128);
    const auto [lo, hi] = std::minmax_element(t.height.data.begin(), t.height.data.end());
    EXPECT_GE(*lo, 0.0f) << p.name;
    EXPECT_LE(*hi, 1.0f) << p.name;
    EXPECT_GT(*hi - *lo, 0.5f) << p.name << " has too little relief";
    // The jump across the wrap is no larger than the largest one inside the texture.
    float inner = 0, across = 0;
    for (int y = 0; y < 128; ++y) {
      for (int x = 0; x + 1 < 128; ++x)
        inner = std::max(inner, std::abs(t.height.at(x + 1, y) - t.height.at(x, y)));
      across = std::max(across, std::abs(t.height.at(0, y) - t.height.at(127, y)));
    }
    EXPECT_LE(across, inner + 1e-6f) << p.name;
  }
}

TEST(Noise, IsTileableAndInRange) {
  for (float y : {0.3f, 1.7f}) {
    EXPECT_NEAR(valueNoise(0.25f, y, 4, 7), valueNoise(4.25f, y, 4, 7), 1e-6f);
    EXPECT_NEAR(fbm(0.1f, y, 4, 5, 0.5f, 7), fbm(4.1f, y, 4, 5, 0.5f, 7), 1e-6f);
  }
  for (int i = 0; i < 1000; ++i) {
    const float v = fbm(static_cast<float>(i) * 0.37f, static_cast<float>(i) * 0.11f, 8, 6, 0.5f, 3);
    EXPECT_GE(v, 0.0f);
    EXPECT_LE(v, 1.0f);
  }
}

TEST(NormalMap, MatchesTheAnalyticNormalsOfASmoothField) {
  // h = 0.5 + 0.25 sin(2 pi u) sin(2 pi v); the exact tangent-space normal is
  // normalize(-s dh/du, -s dh/dv, 1). Central differences at 256 texels are accurate to
  // O((2 pi / 256)^2 / 6), about 1e-4 relative: a tolerance of 0.05 degrees.
  constexpr float s = 0.05f;
  const FloatImage h =
      field(256, [](float u, float v) { return 0.5f + 0.25f * std::sin(kTwoPi * u) * std::sin(kTwoPi * v); });
  const FloatImage n = normalsFromHeight(h, s);
  float worst = 0;
  for (int y = 0; y < 256; ++y) {
    for (int x = 0; x < 256; ++x) {
      const float u = (static_cast<float>(x) + 0.5f) / 256, v = 1 - (static_cast<float>(y) + 0.5f) / 256;
      const float du = 0.25f * kTwoPi * std::cos(kTwoPi * u) * std::sin(kTwoPi * v);
      const float dv = 0.25f * kTwoPi * std::sin(kTwoPi * u) * std::cos(kTwoPi * v);
      const glm::vec3 exact = glm::normalize(glm::vec3(-s * du, -s * dv, 1));
      const glm::vec3 got(n.at(x, y, 0), n.at(x, y, 1), n.at(x, y, 2));
      worst = std::max(worst, std::acos(std::min(1.0f, glm::dot(exact, got))) * 180.0f / 3.14159265f);
      ASSERT_NEAR(glm::length(got), 1.0f, 1e-5f);
    }
  }
  EXPECT_LT(worst, 0.05f) << "worst angular error in degrees";
}

TEST(NormalMap, FlatFieldEncodesAsThePlainNormal) {
  FloatImage h(16, 16, 1);
  std::fill(h.data.begin(), h.data.end(), 0.4f);
  const Image img = encodeNormalMap(normalsFromHeight(h, 0.1f), h);
  for (int y = 0; y < 16; ++y)
    for (int x = 0; x < 16; ++x) EXPECT_EQ(img.at(x, y), (Rgba8{128, 128, 255, 102}));
}

TEST(NormalMap, LeansAwayFromUphill) {
  // Height rising with u (to the right): the normal tilts towards -u.
  const FloatImage h = field(64, [](float u, float) { return 0.5f + 0.1f * std::sin(kTwoPi * u); });
  const FloatImage n = normalsFromHeight(h, 0.1f);
  EXPECT_LT(n.at(1, 10, 0), 0.0f);   // u near 0: rising
  EXPECT_GT(n.at(32, 10, 0), 0.0f);  // u near 0.5: falling
  EXPECT_NEAR(n.at(10, 10, 1), 0.0f, 1e-6f);
}

TEST(Emboss, PairSumsToHalf) {
  const HeightTexture t = generateProcedural(Procedural::rock, 32);
  const FloatImage e = embossPair(t.height);
  for (int y = 0; y < 32; ++y)
    for (int x = 0; x < 32; ++x) {
      EXPECT_NEAR(e.at(x, y, 0) + e.at(x, y, 1), 0.5f, 1e-6f);
      EXPECT_NEAR(e.at(x, y, 0), t.height.at(x, y) / 2, 1e-6f);
    }
}

TEST(ConeMap, FlatFieldHasFullCones) {
  FloatImage h(32, 32, 1);
  std::fill(h.data.begin(), h.data.end(), 0.3f);
  const FloatImage c = relaxedConeMap(h);
  for (int y = 0; y < 32; ++y)
    for (int x = 0; x < 32; ++x) {
      EXPECT_NEAR(c.at(x, y, 0), 0.7f, 1e-6f);  // depth
      EXPECT_EQ(c.at(x, y, 1), 1.0f);
    }
}

TEST(ConeMap, FastSearchEqualsTheExhaustiveOneAndIsNeverWider) {
  for (const ProceduralInfo& p : procedurals()) {
    const HeightTexture t = generateProcedural(p.kind, 64);
    const FloatImage fast = relaxedConeMap(t.height, 2);
    const FloatImage exact = relaxedConeMapBruteForce(t.height);
    double deficit = 0;
    for (int y = 0; y < 64; ++y)
      for (int x = 0; x < 64; ++x) {
        const float f = fast.at(x, y, 1), e = exact.at(x, y, 1);
        ASSERT_LE(f, e + 1e-6f) << p.name << " at " << x << "," << y << ": a wider cone could skip a surface";
        deficit += e - f;
      }
    EXPECT_LT(deficit / (64 * 64), 0.01) << p.name << ": mean narrowing";
  }
}

TEST(ConeMap, RelaxedConesContainTheConservativeOnes) {
  // Conservative cone stepping's cone may hold no surface point above the apex at all; the
  // relaxed cone only excludes exits, so it is at least as wide (that is the point of it).
  const HeightTexture t = generateProcedural(Procedural::four_shapes, 32);
  const FloatImage relaxed = relaxedConeMap(t.height);
  int wider = 0;
  for (int py = 0; py < 32; ++py)
    for (int px = 0; px < 32; ++px) {
      const float dp = 1 - t.height.at(px, py);
      float conservative = 1;
      for (int qy = 0; qy < 32; ++qy)
        for (int qx = 0; qx < 32; ++qx) {
          const float dq = 1 - t.height.at(qx, qy);
          if (dq >= dp) continue;
          auto wrap = [](int d) {
            return static_cast<float>(d < -16 ? d + 32 : d >= 16 ? d - 32 : d) / 32.0f;
          };
          const float ox = wrap(qx - px), oy = wrap(qy - py);
          conservative = std::min(conservative, std::sqrt(ox * ox + oy * oy) / (dp - dq));
        }
      EXPECT_GE(relaxed.at(px, py, 1), conservative - 1e-6f);
      wider += relaxed.at(px, py, 1) > conservative + 1e-3f ? 1 : 0;
    }
  EXPECT_GT(wider, 32 * 32 / 10) << "relaxation should widen a good share of the cones";
}

TEST_F(TempDir, ConeMapsAreStoredOnceAndReadBack) {
  const HeightTexture t = generateProcedural(Procedural::four_shapes, 32);
  const std::string dir = path("inputs");  // made by the first store
  const FloatImage first = cachedConeMap(t.height, dir);
  EXPECT_EQ(first.data, relaxedConeMap(t.height).data);
  const std::string file = coneMapCachePath(t.height, dir);
  ASSERT_TRUE(std::filesystem::exists(file));
  // The header line and 32 x 32 texels of two floats.
  const auto header_bytes = std::filesystem::file_size(file) - 32 * 32 * 2 * sizeof(float);
  EXPECT_EQ(header_bytes, std::string("texbench-cone-map 1 32 32 2\n").size());

  // A later process reads the file instead of deriving the map: a stored value it could not have
  // computed comes back.
  std::string bytes;
  {
    std::ifstream in(file, std::ios::binary);
    bytes.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  }
  const float marker = 0.125f;
  std::memcpy(bytes.data() + header_bytes + sizeof(float), &marker, sizeof marker);  // texel 0's cone
  std::ofstream(file, std::ios::binary) << bytes;
  EXPECT_EQ(cachedConeMap(t.height, dir).at(0, 0, 1), 0.125f);

  // Another height field has a file of its own.
  const HeightTexture other = generateProcedural(Procedural::bricks, 32);
  EXPECT_NE(coneMapCachePath(other.height, dir), file);
  EXPECT_EQ(cachedConeMap(other.height, dir).data, relaxedConeMap(other.height).data);
}

TEST_F(TempDir, ABrokenConeMapFileIsDerivedAgainAndReplaced) {
  const HeightTexture t = generateProcedural(Procedural::four_shapes, 32);
  const std::string dir = path("inputs");
  const FloatImage map = cachedConeMap(t.height, dir);
  const std::string file = coneMapCachePath(t.height, dir);
  const auto size = std::filesystem::file_size(file);
  for (const std::string& broken : {std::string("texbench-cone-map 1 32 32 2\n0123"),  // cut short
                                    std::string(size, 'x')}) {                         // another format
    std::ofstream(file, std::ios::binary) << broken;
    EXPECT_EQ(cachedConeMap(t.height, dir).data, map.data);
    EXPECT_EQ(std::filesystem::file_size(file), size);  // replaced whole
  }
}

TEST_F(TempDir, AConeMapThatCannotBeStoredIsAnErrorNamingTheFile) {
  const HeightTexture t = generateProcedural(Procedural::four_shapes, 16);
  const std::string not_a_dir = write("file", "x");  // a folder cannot be made under a file
  try {
    cachedConeMap(t.height, not_a_dir + "/inputs");
    FAIL() << "expected a WriteError";
  } catch (const WriteError& e) {
    EXPECT_NE(std::string(e.what()).find(not_a_dir + "/inputs/cone-"), std::string::npos) << e.what();
  }
}

TEST_F(TempDir, ImagesRoundTripThroughEveryFormat) {
  const HeightTexture t = generateProcedural(Procedural::bricks, 32);
  writeImage(t.albedo, path("a.png"));
  EXPECT_EQ(readImage(path("a.png")).rgba, t.albedo.rgba);
  writeImage(t.albedo, path("a.tga"));
  EXPECT_EQ(readImage(path("a.tga")).rgba, t.albedo.rgba);
  // JPEG is lossy: a smooth picture comes back within a few levels.
  const Image smooth = generateProcedural(Procedural::four_shapes, 32).albedo;
  writeImage(smooth, path("a.jpg"));
  const Image jpg = readImage(path("a.jpg"));
  ASSERT_EQ(jpg.width, 32);
  double err = 0;
  for (std::size_t i = 0; i < jpg.rgba.size(); ++i) err += std::abs(jpg.rgba[i] - smooth.rgba[i]);
  EXPECT_LT(err / static_cast<double>(jpg.rgba.size()), 4.0);
  writeImage(t.height, path("h.png"));  // 16-bit
  writeImage(t.height, path("h.exr"));  // half floats
  const FloatImage png = readFloatImage(path("h.png")), exr = readFloatImage(path("h.exr"));
  ASSERT_EQ(png.channels, 1);
  ASSERT_EQ(exr.channels, 1);
  for (std::size_t i = 0; i < t.height.data.size(); ++i) {
    EXPECT_NEAR(png.data[i], t.height.data[i], 1.0f / 65535 + 1e-7f);
    EXPECT_NEAR(exr.data[i], t.height.data[i], 1e-3f);
  }
  EXPECT_FALSE(std::filesystem::exists(path(".a.tmp" + std::to_string(::getpid()) + ".png")));
}

TEST_F(TempDir, BadImagesAreUsageErrorsNamingTheFile) {
  const auto error = [](const std::string& p) {
    try {
      readFloatImage(p);
    } catch (const UsageError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(error(path("none.png")).find("does not exist"), std::string::npos);
  std::ofstream(path("text.png")) << "this is not a png";
  EXPECT_NE(error(path("text.png")).find("cannot read image '" + path("text.png") + "'"), std::string::npos);
  // A real PNG cut short: the header reads, the pixels do not.
  writeImage(generateProcedural(Procedural::rock, 64).albedo, path("full.png"));
  std::filesystem::copy_file(path("full.png"), path("cut.png"));
  std::filesystem::resize_file(path("cut.png"), std::filesystem::file_size(path("full.png")) / 2);
  EXPECT_NE(error(path("cut.png")).find("cannot read image"), std::string::npos) << error(path("cut.png"));
  EXPECT_THROW(writeImage(Image{4, 4, std::vector<std::uint8_t>(64)}, path("no/such/dir/x.png")), UsageError);
}

TEST_F(TempDir, ImageFilesBecomeHeightMapsByLuminance) {
  Image img{2, 1, {255, 255, 255, 255, 0, 0, 255, 255}};  // white, blue
  writeImage(img, path("two.png"));
  TextureSpec spec = parseTextureSpec(path("two.png"));
  const HeightTexture t = loadTexture(spec);
  EXPECT_NEAR(t.height.at(0, 0), 1.0f, 1e-6f);
  EXPECT_NEAR(t.height.at(1, 0), 0.0722f, 1e-4f);  // Rec. 709 weight of blue
  EXPECT_EQ(t.albedo.at(1, 0), (Rgba8{0, 0, 255, 255}));
  // Over budget: refused from the header, before the pixels are read.
  EXPECT_THROW(loadTexture(spec, MemoryBudget{8}), UsageError);
}

TEST_F(TempDir, AnImagesChannelsCountInItsBudget) {
  // 64x64 texels of 256 channels: 4 MiB decoded, where the maps made from it take 112 KiB; a
  // 2 MiB budget refuses it from the header, naming the channels.
  FloatImage many(64, 64, 256);
  writeImage(many, path("many.exr"));
  ASSERT_EQ(readFloatImage(path("many.exr")).channels, 256);
  try {
    loadTexture(parseTextureSpec(path("many.exr")), MemoryBudget{2u << 20});
    FAIL() << "a 4 MiB decode passed a 2 MiB budget";
  } catch (const UsageError& e) {
    EXPECT_NE(std::string(e.what()).find("256 channels"), std::string::npos) << e.what();
  }
  EXPECT_NO_THROW(loadTexture(parseTextureSpec(path("many.exr")), MemoryBudget{8u << 20}));
}

TEST(TextureSource, NamesSizesAndBudgets) {
  EXPECT_EQ(parseTextureSpec("four-shapes").name(), "four-shapes");
  EXPECT_THROW(parseTextureSpec("marble"), UsageError);
  for (int bad : {0, 4, 100, 16384, -8}) EXPECT_THROW(validateTextureSize(bad), UsageError) << bad;
  EXPECT_NO_THROW(validateTextureSize(8));
  EXPECT_NO_THROW(validateTextureSize(8192));
  TextureSpec spec = parseTextureSpec("rock");
  spec.size = 4096;
  try {
    loadTexture(spec, MemoryBudget{1 << 20});
    FAIL();
  } catch (const UsageError& e) {
    EXPECT_NE(std::string(e.what()).find("needs 448.0 MiB"), std::string::npos) << e.what();
  }
}

}  // namespace texbench
