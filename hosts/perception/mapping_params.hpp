#pragma once

#include <cstdint>
#include <functional>
#include <string>

#include "tp/params/param_schema.hpp"
#include "tp/params/param_values.hpp"

namespace tp::perception {

// The `mapping:` section (SPEC §6): how LiDAR clouds become the belief's elevation, occupancy
// and soil layers. Defaults suit a Jackal-sized vehicle with a 16-channel LiDAR at 10 Hz; the
// measured cost per scan that chose octree_resolution_m and clearing_range_m is in
// hosts/perception/README.md.
struct MappingParams {
  // Points nearer than min_range_m (the vehicle itself) or farther than max_range_m are dropped.
  double min_range_m = 0.3;
  double max_range_m = 30.0;
  double voxel_leaf_m = 0.1;  // pcl::VoxelGrid leaf, in the map frame

  // OctoMap log-odds occupancy (Hornung et al. 2013); defaults are OctoMap's own.
  double octree_resolution_m = 0.2;  // a whole multiple of the map's cell size
  // Free space is ray-cast only this far from the sensor (costmap_2d's raytrace_range): farther
  // returns still insert their endpoint as occupied, up to max_range_m.
  double clearing_range_m = 10.0;
  int octree_every_n_scans = 2;  // the octree takes every n-th scan; the mosaic takes all
  int prune_every_n_scans = 10;  // octree inserts between updateInnerOccupancy() + prune()
  double prob_hit = 0.7;
  double prob_miss = 0.4;
  double clamping_min = 0.1192;
  double clamping_max = 0.971;
  double occupancy_threshold = 0.5;  // a voxel above it is occupied
  // A cell is cleared (0) when no voxel of its obstacle band is occupied and at least
  // clear_min_free_voxels of them are at or below clear_max_probability.
  double clear_max_probability = 0.2;
  int clear_min_free_voxels = 1;
  // The obstacle band above the ground estimate; occupied voxels outside it (the ground itself,
  // overhangs) are not obstacles. 0.15 m: a step the Jackal's 0.098 m wheels cannot climb, and
  // clear of ground returns with the per-cell hits (see README.md).
  double obstacle_min_height_m = 0.15;
  double obstacle_max_height_m = 1.5;
  // Returns are binned this much farther from the sensor, horizontally (4 sd of the simulated
  // LiDAR's 1 cm range noise): a face's returns then fall in the face's cell, not in the free
  // one in front.
  double hit_depth_m = 0.04;

  // Telling the ground from an obstacle's face (ground_model.hpp): a cell whose height above the
  // prior rises more than ground_step_m + ground_slope * distance above that of an observed
  // cell within ground_radius_m is not ground.
  double ground_radius_m = 0.2;
  double ground_step_m = 0.05;
  double ground_slope = 0.5;  // of the ground relative to the prior's (which carries the hills)
  // The prior's error, learned on the ground cells, is spread over the cells between them on
  // nodes residual_spacing_m apart (residual_grid.hpp); the prior counts as
  // residual_prior_cells observations of no error at each node.
  double residual_spacing_m = 0.5;
  double residual_prior_cells = 0.5;
  // A residual beyond this is no error of the prior's but an obstacle's face that passed for
  // ground (seen before any ground around it), and teaches the grid nothing.
  double residual_max_m = 0.3;

  // Elevation mosaic (Fankhauser et al., elevation_mapping): sd = a + b * range per point.
  double elevation_noise_sd_m = 0.02;          // a
  double elevation_noise_sd_per_m = 0.001;     // b
  double mahalanobis_gate = 3.0;               // beyond it a point is not the same surface
  double elevation_update_threshold_m = 0.02;  // smaller changes are not written to the belief

  int soil_prior_votes = 1;  // the prior label counts as this many observations

  // 0: integrate() reports one bounding box per layer. N > 0: one box per N x N-cell tile that
  // holds changes, for a consumer that keeps several regions (their union is the same box).
  int region_tile_cells = 0;

  static const ParamSchema& schema();
  // Reads and validates (validate()); an error about a value written in a file starts with
  // FILE:LINE:COLUMN.
  static MappingParams fromParams(const ParamValues& values);
  ParamValues toParams() const;
  // Every field inside its schema range, plus the cross-field rules; throws InputError naming
  // the parameter ("mapping.<name>"), its value, the allowed range and the unit.
  void validate() const;

 private:
  // validate(), each message prefixed with where(name) of the parameter it names.
  void check(const std::function<std::string(const std::string&)>& where) const;
};

}  // namespace tp::perception
