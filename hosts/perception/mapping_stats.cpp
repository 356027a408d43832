#include "mapping_stats.hpp"

namespace tp::perception {

void MappingStats::add(const MappingStats& o) {
  scans += o.scans;
  points_in += o.points_in;
  points_in_range += o.points_in_range;
  points_filtered += o.points_filtered;
  points_off_map += o.points_off_map;
  returns_rejected_above += o.returns_rejected_above;
  returns_reset_below += o.returns_reset_below;
  ground_cells += o.ground_cells;
  elevation_cells_checked += o.elevation_cells_checked;
  cell_hits_added += o.cell_hits_added;
  octree_scans += o.octree_scans;
  octree_free_voxels += o.octree_free_voxels;
  octree_occupied_voxels += o.octree_occupied_voxels;
  columns_rechecked += o.columns_rechecked;
  elevation_cells_changed += o.elevation_cells_changed;
  occupancy_cells_changed += o.occupancy_cells_changed;
  soil_cells_changed += o.soil_cells_changed;
  transform_ms += o.transform_ms;
  filter_ms += o.filter_ms;
  mosaic_ms += o.mosaic_ms;
  ground_ms += o.ground_ms;
  hits_ms += o.hits_ms;
  octree_ms += o.octree_ms;
  projection_ms += o.projection_ms;
  total_ms += o.total_ms;
}

}  // namespace tp::perception
