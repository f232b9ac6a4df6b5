#include "textures/noise.hpp"

#include <cmath>

namespace texbench {

std::uint32_t hash3(std::int32_t x, std::int32_t y, std::uint32_t seed) {
  // Murmur3-style finaliser over the packed inputs.
  std::uint32_t h = seed ^ 0x9E3779B9u;
  h ^= static_cast<std::uint32_t>(x) * 0x85EBCA6Bu;
  h = (h << 13) | (h >> 19);
  h ^= static_cast<std::uint32_t>(y) * 0xC2B2AE35u;
  h ^= h >> 16;
  h *= 0x85EBCA6Bu;
  h ^= h >> 13;
  h *= 0xC2B2AE35u;
  h ^= h >> 16;
  return h;
}

namespace {
float lattice(int x, int y, int period, std::uint32_t seed) {
  const int px = ((x % period) + period) % period;
  const int py = ((y % period) + period) % period;
  return static_cast<float>(hash3(px, py, seed) >> 8) * (1.0f / 16777215.0f);
}
float quintic(float t) {
  return t * t * t * (t * (t * 6.0f - 15.0f) + 10.0f);
}
}  // namespace

float valueNoise(float x, float y, int period, std::uint32_t seed) {
  const float fx = std::floor(x), fy = std::floor(y);
  const int ix = static_cast<int>(fx), iy = static_cast<int>(fy);
  const float tx = quintic(x - fx), ty = quintic(y - fy);
  const float a = lattice(ix, iy, period, seed), b = lattice(ix + 1, iy, period, seed);
  const float c = lattice(ix, iy + 1, period, seed), d = lattice(ix + 1, iy + 1, period, seed);
  const float top = a + (b - a) * tx;
  const float bottom = c + (d - c) * tx;
  return top + (bottom - top) * ty;
}

float fbm(float x, float y, int base_period, int octaves, float gain, std::uint32_t seed) {
  float sum = 0, amplitude = 1, total = 0, frequency = 1;
  int period = base_period;
  for (int o = 0; o < octaves; ++o) {
    sum += amplitude *
           valueNoise(x * frequency, y * frequency, period, seed + static_cast<std::uint32_t>(o) * 7919u);
    total += amplitude;
    amplitude *= gain;
    frequency *= 2;
    period *= 2;
  }
  return sum / total;
}

}  // namespace texbench
