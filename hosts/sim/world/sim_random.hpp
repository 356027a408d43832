#pragma once

#include <cstdint>

#include "tp/random/portable_draws.hpp"

namespace tp::sim {

// tp::streamSeed stream numbers, kept apart from the synthetic generator's (0 to 6), so that the
// world's soil draws and the prior's obstacle choice never share a sequence with the map's.
inline constexpr std::uint64_t kSoilTruthStream = 101;
inline constexpr std::uint64_t kPriorObstacleStream = 102;

}  // namespace tp::sim
