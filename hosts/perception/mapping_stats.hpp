#pragma once

#include <cstdint>

namespace tp::perception {

// What one integrate() did, and what it cost (wall time, ms). Summed over scans by add().
struct MappingStats {
  std::int64_t scans = 0;
  std::int64_t points_in = 0;                // returns in the scan
  std::int64_t points_in_range = 0;          // within [min_range_m, max_range_m]
  std::int64_t points_filtered = 0;          // after the voxel grid
  std::int64_t points_off_map = 0;           // filtered points outside the belief map
  std::int64_t returns_rejected_above = 0;   // mosaic: above the ground estimate (obstacles)
  std::int64_t returns_reset_below = 0;      // mosaic: a lower surface replaced the estimate
  std::int64_t ground_cells = 0;             // cells whose ground was classified anew
  std::int64_t elevation_cells_checked = 0;  // cells whose elevation was computed anew
  std::int64_t cell_hits_added = 0;          // per-cell hit voxels that had none before
  std::int64_t octree_scans = 0;             // scans the octree integrated
  std::int64_t octree_free_voxels = 0;       // voxels updated as free
  std::int64_t octree_occupied_voxels = 0;   // voxels updated as occupied
  std::int64_t columns_rechecked = 0;        // voxel columns re-projected into the belief
  std::int64_t elevation_cells_changed = 0;
  std::int64_t occupancy_cells_changed = 0;
  std::int64_t soil_cells_changed = 0;

  double transform_ms = 0;   // range crop + pcl::transformPointCloud
  double filter_ms = 0;      // pcl::VoxelGrid
  double mosaic_ms = 0;      // Kalman fusion
  double ground_ms = 0;      // ground model + elevation write-back
  double hits_ms = 0;        // per-cell hits
  double octree_ms = 0;      // ray casting + log-odds updates + pruning
  double projection_ms = 0;  // octree columns -> belief occupancy
  double total_ms = 0;

  void add(const MappingStats& o);
};

}  // namespace tp::perception
