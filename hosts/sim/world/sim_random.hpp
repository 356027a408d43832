#pragma once

#include <cstdint>
#include <random>

namespace tp::sim {

// Independent streams from one seed (splitmix64, as the synthetic generator does), so that the
// world's soil draws and the prior's obstacle choice never share a sequence with the map's.
inline std::uint64_t streamSeed(std::uint64_t seed, std::uint64_t stream) {
  std::uint64_t z = seed + 0x9E3779B97F4A7C15ull * (stream + 1);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

// Stream numbers, kept apart from the generator's (0 to 6).
inline constexpr std::uint64_t kSoilTruthStream = 101;
inline constexpr std::uint64_t kPriorObstacleStream = 102;

// [0, 1) from the top 53 bits: the same on every standard library, unlike
// std::uniform_real_distribution.
inline double unitDraw(std::mt19937_64& rng) { return double(rng() >> 11) * 0x1.0p-53; }

}  // namespace tp::sim
