#pragma once

#include <octomap/OcTree.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <Eigen/Core>
#include <cstdint>

#include "mapping_params.hpp"
#include "scan_key_set.hpp"

namespace tp::perception {

// What one scan did to the octree: the voxels it updated as free and as occupied (disjoint;
// occupied wins, as in OctoMap's insertPointCloud), and those of them that crossed a threshold
// the belief projection cares about: up into occupied (above occupancy_threshold), or down out
// of occupied or into confidently free (at or below clear_max_probability). Only a crossing
// can change a cell's verdict, so the mapper re-projects only where one happened.
// Kept from scan to scan, so that its sets' storage is reused.
struct OctreeUpdate {
  ScanKeySet free;
  ScanKeySet occupied;
  std::vector<octomap::OcTreeKey> became_free;  // or stopped being occupied
  std::vector<octomap::OcTreeKey> became_occupied;
};

// What a column's obstacle band says about its cell.
enum class BandVerdict : std::uint8_t {
  occupied,  // some band voxel is occupied
  free,      // none is, and enough of them are confidently free
  unknown,   // not enough evidence either way: the belief keeps what it had
};

// The OctoMap log-odds occupancy map (Hornung et al. 2013; SPEC §6), in the map-local frame
// (world minus the map origin, so that float coordinates keep millimetres on a UTM map).
// Voxel (kx, ky, kz) spans [(k - 32768) r, (k - 32767) r) on each axis, so with r a whole
// multiple of the map's cell size every voxel column covers whole cells.
//
// A scan is inserted the way insertPointCloud(..., lazy_eval = true, discretize = true) does
// it (every return marks its voxel occupied; the ray to it, cast with computeRayKeys to the
// return's voxel centre, marks free; occupied wins), with one difference: each ray is cleared
// only over the part the belief can use. The caller gives, per return, the fraction of the ray
// from the sensor worth clearing: the mapper stops a ray where it sinks below the lowest voxel
// any obstacle band can hold, and at clearing_range_m (costmap_2d's raytrace_range). Ray
// casting is what costs, and the tail of a ground return's ray runs through voxels that are
// never looked at. Rays that end in the same voxel are cast once, and the voxels they cross are
// told apart by ScanKeySet rather than a hash set.
class OccupancyOctree {
 public:
  explicit OccupancyOctree(const MappingParams& params);

  // Inserts the returns (map-local frame) seen from `origin`; `clear_fraction[i]` in [0, 1] is
  // the part of return i's ray, from the sensor, to clear (empty: whole rays), further cut at
  // clearing_range_m. Fills `update`. Prunes every prune_every_n_scans insertions
  // (updateInnerOccupancy() + prune()).
  void insert(const pcl::PointCloud<pcl::PointXYZ>& cloud, const std::vector<float>& clear_fraction,
              const Eigen::Vector3f& origin, OctreeUpdate& update);

  double resolution() const { return tree_.getResolution(); }
  // The voxel index along one axis of a map-local coordinate (the key minus 32768).
  int indexOf(double coordinate) const;
  static int indexOf(const octomap::OcTreeKey& key, int axis) { return int(key[axis]) - 32768; }
  // Largest |coordinate| the key space holds.
  double extent() const { return 32767.0 * resolution(); }

  // The voxel indices whose centres lie in [z_lo, z_hi] are bandLow(z_lo)..bandHigh(z_hi).
  int bandLow(double z_lo) const;
  int bandHigh(double z_hi) const;
  // The verdict of voxels iz_lo..iz_hi (inclusive; none when lo > hi) of column (ix, iy).
  BandVerdict band(int ix, int iy, int iz_lo, int iz_hi) const;

  std::size_t nodeCount() const { return tree_.size(); }
  std::size_t memoryBytes() const { return tree_.memoryUsage(); }
  const octomap::OcTree& tree() const { return tree_; }

 private:
  octomap::OcTree tree_;
  double clearing_range_;
  float clear_log_odds_;
  int clear_min_free_;
  int prune_every_;
  std::int64_t inserts_ = 0;
  // The returns' keys and where their rays stop, into hits_ and ends_.
  void keysOf(const pcl::PointCloud<pcl::PointXYZ>& cloud, const std::vector<float>& clear_fraction,
              const octomap::point3d& origin);
  void castRays(const octomap::point3d& origin, OctreeUpdate& update);
  void applyUpdate(OctreeUpdate& update);
  // Scratch reused across scans (no allocation per scan once warm).
  std::vector<octomap::OcTreeKey> hits_, ends_;
  ScanKeySet ray_ends_;
  octomap::KeyRay ray_;
};

}  // namespace tp::perception
