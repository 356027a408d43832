#pragma once

#include <octomap/OcTree.h>

#include <cstdint>
#include <vector>

#include "tp/map/grid_geometry.hpp"

namespace tp::perception {

// The heights at which each map cell returned points, at the cell's own size: an OctoMap tree
// whose voxels are the map's cells in x and y (map-local frame, as the occupancy octree), holding
// hits only. The occupancy octree's voxel columns span several cells (0.2 m over 0.1 m cells), so
// its band verdict says that something stands in the column; these hits say in which of its
// cells, so that a post does not take its neighbours with it.
class CellHits {
 public:
  // Over an nx x ny map of `cell_size` cells.
  CellHits(double cell_size, int nx, int ny);

  // Records a return at map-local `p`; true if its voxel had none before. False off the key
  // space too.
  bool insert(const octomap::point3d& p);
  // Whether cell (ix, iy) holds a hit in a voxel whose centre lies in [z_lo, z_hi].
  bool any(CellIndex cell, double z_lo, double z_hi) const;
  int bandLow(double z_lo) const;   // lowest voxel index whose centre is >= z_lo
  int bandHigh(double z_hi) const;  // highest voxel index whose centre is <= z_hi

  std::size_t voxelCount() const { return tree_.getNumLeafNodes(); }

 private:
  // Per cell the lowest and highest voxel index holding a hit (lowest > highest: none), so that
  // a band outside them, which is most of the asking (ground cells have no hit above them), is
  // answered without searching the tree.
  struct Span {
    std::int16_t lowest = 1, highest = 0;
  };
  octomap::OcTree tree_;
  int nx_, ny_;
  std::vector<Span> spans_;
};

}  // namespace tp::perception
