#pragma once

#include <cstdint>
#include <filesystem>

#include "tp/params/param_schema.hpp"
#include "tp/params/param_values.hpp"

namespace tp::sim {

// Relative half-widths of the box the true soil parameters are drawn from: a patch of nominal
// k_c gets k_c * (1 + k_c_margin * u), u uniform in [-1, 1], and likewise for k_phi and n.
struct SoilMargin {
  double k_c = 0.2;
  double k_phi = 0.2;
  double n = 0.2;
};

// The `world:` config section: how the simulator makes its truth from a map.
struct WorldParams {
  std::filesystem::path soil_table = "soils/paper.yaml";  // resolved by fromParams
  SoilMargin soil_margin;
  std::int64_t seed = -1;  // -1: the run's seed
  // Height given to the occupied cells of a map without an `obstacle_height` layer (a real DEM
  // with an occupancy raster), so that the LiDAR sees its obstacles [m].
  double obstacle_height_m = 1.0;

  static const ParamSchema& schema();
  // A relative soil_table is taken relative to `config_dir` (the config file's folder).
  static WorldParams fromParams(const ParamValues& values,
                                const std::filesystem::path& config_dir = {});
  // The seed the world's draws use: `seed`, or `run_seed` when it is -1.
  std::uint64_t seedFor(std::uint64_t run_seed) const;
};

}  // namespace tp::sim
