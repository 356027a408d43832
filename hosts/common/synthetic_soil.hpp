#pragma once

#include <cstdint>

#include "tp/map/terrain_map.hpp"

namespace tp::hosts {

// Soil labels for a map that has none (a bare DEM): the soil field of the synthetic world
// (tp::generateSyntheticTerrain with its default soil classes and fractions, SPEC §6) over the
// map's extent, resampled by nearest neighbour (tp::resampleLabels) onto the map's grid. It
// replaces any `soil_label` layer the map had. The field is generated at no more than
// `max_side` cells a side and its patches are about a sixth of the map's shorter side, so the
// result looks the same on a 100 m and a 30 km map.
void overlaySyntheticSoil(TerrainMap& map, std::uint64_t seed, int max_side = 1024);

}  // namespace tp::hosts
