#pragma once

#include <cstdint>

#include "sim_world.hpp"
#include "tp/params/param_schema.hpp"
#include "tp/params/param_values.hpp"

namespace tp::sim {

// The `prior:` config section: what the planner knows before it drives (SPEC §6).
struct PriorParams {
  // Survey resolution: the DEM is averaged over square blocks of this size, which must be a
  // whole number of the map's cells [m].
  double resolution_m = 2.0;
  // Share of the true obstacles the prior shows, whole obstacles chosen at random; the rest are
  // left to be discovered.
  double obstacle_fraction = 0.5;
  std::int64_t seed = -1;  // -1: the run's seed

  static const ParamSchema& schema();
  static PriorParams fromParams(const ParamValues& values);
  std::uint64_t seedFor(std::uint64_t run_seed) const;
};

// The planner's starting map, on the truth's geometry (and CRS), with three layers only:
//  - `elevation`: the mean of each block of the true elevation, interpolated bilinearly between
//    block centres back onto the cells (held constant beyond the outermost centres), so that
//    block edges make no false steps; at a block centre it equals the block's mean.
//  - `soil_label`: the most common true label of each block (ties: the lowest label value),
//    constant over the block; same legend.
//  - `occupancy`: 1 on the cells of round(obstacle_fraction * N) of the N true obstacles
//    (8-connected occupied regions, see obstacleComponents), 0 elsewhere.
// Blocks start at the map's south-west corner; the last block of a row or column may be
// narrower. The choice of obstacles depends only on params.seedFor(run_seed) and the truth.
// Throws InputError when resolution_m is not a whole multiple of the cell size.
TerrainMap makePriorMap(const SimWorld& world, const PriorParams& params, std::uint64_t run_seed);

}  // namespace tp::sim
