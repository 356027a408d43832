#pragma once

#include <cstdint>
#include <random>

namespace tp {

// Random numbers that are the same on every standard library and machine, so that a config and
// a seed give the same run bit for bit: std::mt19937_64 is specified exactly, the
// std::*_distribution classes are not.

// Independent streams from one seed (splitmix64: every bit of the seed reaches every stream).
inline std::uint64_t streamSeed(std::uint64_t seed, std::uint64_t stream) {
  std::uint64_t z = seed + 0x9E3779B97F4A7C15ull * (stream + 1);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

// [0, 1) from the top 53 bits: exact.
inline double unitDraw(std::mt19937_64& rng) { return double(rng() >> 11) * 0x1.0p-53; }

// [lo, hi).
inline double uniformDraw(std::mt19937_64& rng, double lo, double hi) {
  return lo + (hi - lo) * unitDraw(rng);
}

}  // namespace tp
