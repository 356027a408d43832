#pragma once

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <Eigen/Geometry>
#include <cstdint>
#include <memory>
#include <optional>
#include <utility>
#include <vector>

#include "cell_hits.hpp"
#include "cell_set.hpp"
#include "elevation_mosaic.hpp"
#include "ground_model.hpp"
#include "lidar_scan.hpp"
#include "mapping_params.hpp"
#include "mapping_stats.hpp"
#include "occupancy_octree.hpp"
#include "soil_votes.hpp"
#include "tp/map/terrain_map.hpp"
#include "tp/pipeline/hybrid_pipeline.hpp"

namespace tp::perception {

// Mapping as the vehicle does it (SPEC §6), shared by the simulator and the RGator replay:
// each LiDAR scan is range-cropped, put into the map frame with its pose
// (pcl::transformPointCloud), thinned by pcl::VoxelGrid, fused into the elevation mosaic
// (ground) and the OctoMap (obstacles), and what changed is written into the planner's belief
// map in place. integrate() and observeSoil() return, per layer, the bounding box of the cells
// whose written value changed (elevation by more than elevation_update_threshold_m, occupancy
// when its value changed, soil when its label changed), and leave every other cell
// bit-for-bit as it was. They do not mark the belief dirty: the host hands the changes to the
// planner (HybridPipeline::tick), which marks them when it fuses them, possibly over ticks. One box
// per layer by default: TerrainMap keeps one dirty rectangle per layer and unites whatever it is
// given; with region_tile_cells > 0 the changes come as one box per tile instead (see README.md).
//
// Ground and elevation: GroundModel tells which mosaic cells are ground (not an obstacle's
// face) from their neighbours; the belief's elevation is the mosaic there, the ground around
// elsewhere on observed cells, the prior on cells never observed. An occupied cell gets the
// ground around it even where its mosaic passed for ground (a boulder's flat top, wider than
// the ground test's radius): the elevation is the terrain's, so that the slope and attitude
// terms do not see an obstacle as a cliff around it (the collision check keeps the obstacle).
//
// Occupancy projection: a cell's obstacle band is the voxels of its column whose centres lie
// in [g + obstacle_min_height_m, g + obstacle_max_height_m], g its ground (GroundModel). The
// cell is 1 when its ground is known, a band voxel is occupied AND the cell itself returned a
// point in its band (CellHits: a 0.2 m voxel column spans 2 x 2 cells). It becomes 0 only when
// no band voxel is occupied and clear_min_free_voxels of them are confidently free
// (probability <= clear_max_probability, several misses from unknown), the band taken from the
// prior where the ground is unknown; an obstacle besides only where its own surface was seen
// level with the terrain (not a boulder's top, not a pit's floor). So a prior obstacle, or one
// the octree saw and no longer sees, is cleared only on confident free-space evidence, never on
// a lack of hits. Otherwise the cell keeps its value (the prior where never observed).
class TerrainMapper {
 public:
  // `belief` must outlive the mapper and keep its geometry; its `elevation` and `occupancy`
  // layers are created (NaN) when missing, and its elevation now is the prior. Throws
  // InputError on bad params, an octree resolution that is not a whole multiple of the map's
  // cell size, a ground_radius_m below the cell size, or a map larger than the octree's key
  // space.
  TerrainMapper(TerrainMap& belief, MappingParams params);

  std::vector<MapChange> integrate(const LidarScan& scan);
  // Fuses observed soil labels (the simulator applies the confusion) by per-cell majority vote
  // (SoilVotes). Throws InputError for a cell off the map, a label outside the soil_label
  // layer's legend, or a belief without a soil_label layer with a legend (none for an empty
  // batch, which changes nothing).
  std::vector<MapChange> observeSoil(const std::vector<std::pair<CellIndex, std::int32_t>>& labels);

  const ElevationMosaic& mosaic() const { return mosaic_; }
  const GroundModel& ground() const { return ground_; }
  const CellHits& cellHits() const { return hits_; }
  const OccupancyOctree& octree() const { return octree_; }
  const MappingParams& params() const { return params_; }
  const MappingStats& lastStats() const { return last_; }    // of the last integrate()
  const MappingStats& totalStats() const { return total_; }  // summed over every call

 private:
  struct Column {             // per voxel column over the map
    std::uint32_t occupied;   // belief cells in it that are occupied (> 0.5)
    std::uint32_t undecided;  // belief cells in it that are not free (!= 0: occupied, unknown)
    std::int32_t top_hit;     // highest voxel index that ever became occupied (INT32_MIN: none)
  };

  void cropAndTransform(const LidarScan& scan, const Eigen::Isometry3d& sensor_to_local);
  void voxelFilter();
  void fuseElevation(const Eigen::Vector3f& origin);
  void writeElevation();
  void recordHits();
  void classifyGround();
  void integrateOctree(const Eigen::Vector3f& origin);
  // Whether voxel iz of the column lies in the band of one of its cells that is not occupied
  // (for a hit) or not free (for free space).
  bool inBandOf(CellIndex column, int iz, bool hit) const;
  void clearFractions(const Eigen::Vector3f& origin);
  std::optional<double> groundAt(double x, double y) const;  // map-local
  void projectOccupancy();
  void recheckColumn(CellIndex column);
  double columnGround(CellIndex column) const;  // the lowest of its cells' (NaN: none known)
  std::optional<double> clearingGround(CellIndex cell) const;
  CellRegion cellsOfColumn(CellIndex column) const;
  CellIndex columnOf(CellIndex cell) const {
    return {cell.ix / cells_per_voxel_, cell.iy / cells_per_voxel_};
  }
  Column& column(CellIndex col) { return columns_[std::size_t(col.iy) * columns_nx_ + col.ix]; }
  const Column& column(CellIndex col) const {
    return columns_[std::size_t(col.iy) * columns_nx_ + col.ix];
  }
  void setOccupancy(CellIndex cell, float value);
  void report(const char* layer, CellSet& cells, std::int64_t& count,
              std::vector<MapChange>& changes);
  std::vector<MapChange> finish();

  TerrainMap& belief_;
  MappingParams params_;
  GridGeometry local_;  // the belief's grid with its origin at (0, 0): the octree's frame
  int cells_per_voxel_;
  int columns_nx_, columns_ny_;
  std::vector<Column> columns_;
  ElevationMosaic mosaic_;
  CellHits hits_;
  GroundModel ground_;
  OccupancyOctree octree_;
  std::unique_ptr<SoilVotes> soil_votes_;  // made on the first observation

  pcl::PointCloud<pcl::PointXYZ>::Ptr local_cloud_;
  pcl::PointCloud<pcl::PointXYZ> filtered_;
  std::vector<float> return_ground_;   // per filtered return: the ground under it (NaN: unknown)
  std::vector<float> clear_fraction_;  // per filtered return: the part of its ray to clear
  OctreeUpdate update_;
  CellSet touched_, elevation_changed_, occupancy_changed_, soil_changed_;
  CellSet ground_moved_;     // cells to classify anew
  CellSet elevation_cells_;  // cells whose elevation may have changed this scan
  CellSet band_moved_;       // cells whose band ground moved this scan
  CellSet recheck_;          // voxel columns, deduplicated
  CellSet considered_;       // voxel columns whose ground moved, deduplicated
  std::int64_t scans_ = 0;
  MappingStats last_, total_;
};

}  // namespace tp::perception
