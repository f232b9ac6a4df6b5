#include "textures/procedural.hpp"

#include <algorithm>
#include <cmath>

#include "textures/noise.hpp"

namespace texbench {
namespace {

constexpr ProceduralInfo kProcedurals[] = {
    {Procedural::bricks, "bricks",
     "running-bond bricks, 4 courses of 2, bevelled, recessed mortar; brick albedo"},
    {Procedural::four_shapes, "four-shapes",
     "sphere, cone, torus and pyramid raised from a flat ground, one per quadrant"},
    {Procedural::rock, "rock", "fBm value noise, 4 cells across and up to 7 octaves; stone albedo"},
};

void setAlbedo(Image& img, int x, int y, float r, float g, float b) {
  std::uint8_t* p = img.pixel(x, y);
  p[0] = toUnorm8(r);
  p[1] = toUnorm8(g);
  p[2] = toUnorm8(b);
  p[3] = 255;
}

HeightTexture blank(int size) {
  return {FloatImage(size, size, 1), Image::blank(size, size)};
}

float smoothstep(float e0, float e1, float x) {
  const float t = std::clamp((x - e0) / (e1 - e0), 0.0f, 1.0f);
  return t * t * (3 - 2 * t);
}

HeightTexture bricks(int size) {
  HeightTexture t = blank(size);
  constexpr int kCourses = 4, kPerCourse = 2;
  constexpr float kMortar = 0.06f, kBevel = 0.10f;  // fractions of a course's height
  for (int y = 0; y < size; ++y) {
    for (int x = 0; x < size; ++x) {
      const float u = (static_cast<float>(x) + 0.5f) / static_cast<float>(size);
      const float v = (static_cast<float>(y) + 0.5f) / static_cast<float>(size);
      const float cy = v * kCourses;
      const int course = static_cast<int>(cy);
      const float cx = u * kPerCourse + (course % 2 == 1 ? 0.5f : 0.0f);  // running bond
      const int brick = static_cast<int>(std::floor(cx));
      const float fx = cx - std::floor(cx), fy = cy - std::floor(cy);
      // Distance to the nearest joint in course heights; a brick is kCourses/kPerCourse of them long.
      const float along =
          std::min(fx, 1 - fx) * static_cast<float>(kCourses) / static_cast<float>(kPerCourse);
      const float edge = std::min({fy, 1 - fy, along});
      const float body = smoothstep(kMortar / 2, kMortar / 2 + kBevel, edge);
      const std::uint32_t id = hash3(brick % kPerCourse, course, 17u);
      const float grain = fbm(u * 16, v * 16, 16, 4, 0.5f, 5u);
      const float h = body * (0.85f + 0.15f * grain);
      t.height.at(x, y) = h;
      const float tint = static_cast<float>(id & 0xFF) / 255.0f;
      if (body > 0.5f) {
        setAlbedo(t.albedo, x, y, 0.55f + 0.15f * tint + 0.1f * grain, 0.22f + 0.06f * tint,
                  0.16f + 0.05f * grain);
      } else {
        setAlbedo(t.albedo, x, y, 0.68f + 0.1f * grain, 0.66f + 0.1f * grain, 0.62f + 0.1f * grain);
      }
    }
  }
  return t;
}

// Heights of the four shapes in a quadrant, (x, y) in [-1, 1] from its centre.
float shapeHeight(int quadrant, float x, float y) {
  constexpr float kRadius = 0.8f;
  const float r = std::sqrt(x * x + y * y) / kRadius;
  switch (quadrant) {
    case 0:
      return r < 1 ? std::sqrt(1 - r * r) : 0.0f;  // hemisphere
    case 1:
      return std::max(0.0f, 1 - r);  // cone
    case 2: {                        // torus: tube radius 0.3 around 0.65
      const float d = (r - 0.65f) / 0.3f;
      return std::abs(d) < 1 ? std::sqrt(1 - d * d) : 0.0f;
    }
    default:
      return std::max(0.0f, 1 - std::max(std::abs(x), std::abs(y)) / kRadius);  // pyramid
  }
}

HeightTexture fourShapes(int size) {
  HeightTexture t = blank(size);
  const float tints[4][3] = {
      {0.80f, 0.72f, 0.62f}, {0.62f, 0.74f, 0.80f}, {0.72f, 0.80f, 0.62f}, {0.80f, 0.66f, 0.72f}};
  for (int y = 0; y < size; ++y) {
    for (int x = 0; x < size; ++x) {
      const float u = (static_cast<float>(x) + 0.5f) / static_cast<float>(size) * 2;
      const float v = (static_cast<float>(y) + 0.5f) / static_cast<float>(size) * 2;
      const int q = (u >= 1 ? 1 : 0) + (v >= 1 ? 2 : 0);
      const float h = shapeHeight(q, (u - std::floor(u)) * 2 - 1, (v - std::floor(v)) * 2 - 1);
      t.height.at(x, y) = h;
      const float* c = tints[q];
      const float shade = h > 0 ? 1.0f : 0.85f;
      setAlbedo(t.albedo, x, y, c[0] * shade, c[1] * shade, c[2] * shade);
    }
  }
  return t;
}

HeightTexture rock(int size) {
  HeightTexture t = blank(size);
  constexpr int kCells = 4;
  // Octaves down to cells of two texels, at most seven.
  int octaves = 1;
  while (octaves < 7 && size / (kCells << octaves) >= 2) ++octaves;
  float lo = 1, hi = 0;
  for (int y = 0; y < size; ++y) {
    for (int x = 0; x < size; ++x) {
      const float u = (static_cast<float>(x) + 0.5f) / static_cast<float>(size) * kCells;
      const float v = (static_cast<float>(y) + 0.5f) / static_cast<float>(size) * kCells;
      const float h = fbm(u, v, kCells, octaves, 0.5f, 1234u);
      t.height.at(x, y) = h;
      lo = std::min(lo, h);
      hi = std::max(hi, h);
    }
  }
  const float span = hi > lo ? hi - lo : 1.0f;
  for (int y = 0; y < size; ++y) {
    for (int x = 0; x < size; ++x) {
      float& h = t.height.at(x, y);
      h = (h - lo) / span;  // stretch to the full [0, 1]
      const float speck = static_cast<float>(hash3(x, y, 99u) & 0xFF) / 255.0f * 0.06f;
      setAlbedo(t.albedo, x, y, 0.35f + 0.35f * h + speck, 0.32f + 0.30f * h + speck,
                0.28f + 0.26f * h + speck);
    }
  }
  return t;
}

}  // namespace

std::span<const ProceduralInfo> procedurals() {
  return kProcedurals;
}

HeightTexture generateProcedural(Procedural kind, int size) {
  switch (kind) {
    case Procedural::bricks:
      return bricks(size);
    case Procedural::four_shapes:
      return fourShapes(size);
    case Procedural::rock:
      return rock(size);
  }
  return blank(size);
}

}  // namespace texbench
