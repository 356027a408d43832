#pragma once

#include <memory>

#include "tp/geometry/pose.hpp"
#include "tp/map/terrain_map.hpp"

namespace tp {

// Exact collision of the vehicle body (a box) with the obstacles of the occupancy layer, by
// FCL against an OctoMap octree (fcl::OcTree). The octree holds one voxel per occupied cell in
// the map's local frame; a 3-D OctoMap from LiDAR can be dropped in the same way. Used as the
// narrow phase behind the footprint table's broad phase.
class BodyCollisionChecker {
 public:
  BodyCollisionChecker();
  BodyCollisionChecker(double length, double width, const GridGeometry& geometry);
  ~BodyCollisionChecker();
  BodyCollisionChecker(BodyCollisionChecker&&) noexcept;
  BodyCollisionChecker& operator=(BodyCollisionChecker&&) noexcept;

  // Sets the voxels of `region` from the occupancy layer (> 0.5 occupied); others are free.
  void updateObstacles(const FloatLayer& occupancy, const CellRegion& region);
  bool collides(const Pose2& pose) const;
  std::size_t occupiedVoxels() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace tp
