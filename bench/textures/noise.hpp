#pragma once
// Deterministic, tileable noise for the procedural textures: integer hashing only (no
// std::random distributions, whose output differs between standard libraries), so a texture
// is the same bytes on every machine and every run.
#include <cstdint>

namespace texbench {

// A well-mixed 32-bit hash of a lattice point and a seed.
std::uint32_t hash3(std::int32_t x, std::int32_t y, std::uint32_t seed);

// Value noise in [0, 1] at (x, y) in lattice units, repeating every `period` cells, with
// quintic interpolation (continuous first and second derivatives).
float valueNoise(float x, float y, int period, std::uint32_t seed);

// Fractal sum of `octaves` value-noise octaves, frequency doubling and amplitude times `gain`
// each; normalised to [0, 1]. Tiles with period `base_period` cells of the first octave.
float fbm(float x, float y, int base_period, int octaves, float gain, std::uint32_t seed);

}  // namespace texbench
