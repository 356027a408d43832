#pragma once

#include <cstdint>
#include <vector>

#include "tp/map/layer.hpp"

namespace tp::sim {

// Connected components of a raster: id[cell] in [0, count), or -1 for a cell in none. Ids are
// given in row-major order of each component's first cell (from the south-west), so they are
// the same on every run.
struct GridComponents {
  std::vector<std::int32_t> id;
  std::int32_t count = 0;
};

// Soil patches: 4-connected regions of equal soil label (an unknown label is a patch too).
GridComponents soilPatches(const LabelLayer& soil);

// Obstacles: 8-connected regions of occupied cells (occupancy >= 0.5), so that a fence drawn
// as a diagonal staircase is one obstacle. Touching obstacles count as one.
GridComponents obstacleComponents(const FloatLayer& occupancy);

}  // namespace tp::sim
