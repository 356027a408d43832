#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include "soil_table_file.hpp"
#include "tp/io/synthetic_terrain.hpp"
#include "tp/map/terrain_map.hpp"
#include "world_params.hpp"

// Layers the true world adds to its map.
namespace tp::layers {
inline constexpr const char* kSurface = "surface";      // elevation + obstacle_height [m]
inline constexpr const char* kTrueKc = "true_k_c";      // N m^-(n+1)
inline constexpr const char* kTrueKphi = "true_k_phi";  // N m^-(n+2)
inline constexpr const char* kTrueN = "true_n";         // 1
}  // namespace tp::layers

namespace tp::sim {

// The truth the judge and the LiDAR emulator see (SPEC §6), never the planner's belief: the
// terrain (elevation, soil_label, occupancy, obstacle_height), the surface a sensor hits, and
// the true Bekker parameters, drawn once per soil patch (a 4-connected region of one label)
// uniformly inside the margin box around the label's nominal values.
class SimWorld {
 public:
  // `truth` needs `elevation`, `soil_label` and `occupancy` without unknown cells; a map
  // without `obstacle_height` (a real DEM) gets params.obstacle_height_m on its occupied cells.
  // Every label that occurs must be in `table`. `seed` is the resolved seed (seedFor).
  // `obstacles` is the generator's list, kept for reports (empty for a real DEM).
  // Throws InputError naming the missing layer, the unknown cells, the missing label (with the
  // table's labels) or a margin that takes n to 2 or beyond.
  SimWorld(TerrainMap truth, const SoilTable& table, const WorldParams& params, std::uint64_t seed,
           std::vector<SyntheticObstacle> obstacles = {});

  // Reads params.soil_table and builds the world with seed params.seedFor(run_seed).
  static SimWorld create(TerrainMap truth, const WorldParams& params, std::uint64_t run_seed,
                         std::vector<SyntheticObstacle> obstacles = {});

  const TerrainMap& map() const { return map_; }
  const GridGeometry& geometry() const { return map_.geometry(); }
  const std::vector<SyntheticObstacle>& obstacles() const { return obstacles_; }

  // The soil patch of every cell (row-major) and the true parameters of each, in double.
  const std::vector<std::int32_t>& patchOfCell() const { return patch_of_cell_; }
  const std::vector<BekkerParams>& patchSoil() const { return patch_soil_; }
  // The true parameters under a world point; nullopt off the map.
  std::optional<BekkerParams> soilAt(const Eigen::Vector2d& p) const;

 private:
  TerrainMap map_;
  std::vector<SyntheticObstacle> obstacles_;
  std::vector<std::int32_t> patch_of_cell_;
  std::vector<BekkerParams> patch_soil_;
};

}  // namespace tp::sim
