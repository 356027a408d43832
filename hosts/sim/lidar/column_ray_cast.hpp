#pragma once

#include <Eigen/Core>
#include <optional>

#include "height_mipmap.hpp"

namespace tp::sim {

// Distance [m] along `direction` (any non-zero length; normalised here) from `origin` (world
// frame) to the first point of the height field within [0, max_range_m], or nullopt.
//
// Surface model: every cell is a flat-topped column filling its square from -inf up to its
// height, so a ray hits either a top (z falls to the height inside the cell) or a vertical side
// (it enters the cell below the height) -- exact for obstacles, which have vertical sides; smooth
// ground becomes a staircase that departs from the bilinear surface by at most the height step
// between neighbouring cells. Unknown cells and everything off the map are empty. An origin inside
// a column hits at distance 0 (or where the ray enters the map).
//
// Traversal: max-mipmap ray marching (Tevs, Ihrke, Seidel, "Maximum mipmaps for fast, accurate,
// and scalable dynamic height field rendering", I3D 2008). A block is skipped when the ray's
// lowest z over it (at its entry or exit, the ray being straight) is above the block's max;
// otherwise the march descends into the half the ray is in. After a skip it climbs one level
// when it enters another parent block. It starts below the blocks around its start that reach
// up to it, since every ray would descend through those. Block faces are kept as integers in
// level-0 cells, so exit times are the same at every level and the answer equals a cell-by-cell
// walk at level 0 (the tests check it against one).
std::optional<double> castRay(const HeightMipmap& mipmap, const Eigen::Vector3d& origin,
                              const Eigen::Vector3d& direction, double max_range_m);

// castRay for many rays from one origin (a LiDAR scan): what depends only on the origin -- its
// cell and the coarse blocks around it that every ray must descend through -- is found once.
// cast() gives exactly castRay's answer. Holds a reference to the mipmap.
class ColumnRayCaster {
 public:
  ColumnRayCaster(const HeightMipmap& mipmap, const Eigen::Vector3d& origin);
  std::optional<double> cast(const Eigen::Vector3d& direction, double max_range_m) const;

  // Where a march begins: a block of level k (given by its level-0 cell) whose every ancestor
  // reaches up to the ray's start.
  struct Start {
    int i = 0;
    int j = 0;
    int k = 0;
  };

 private:
  const HeightMipmap& mipmap_;
  Eigen::Vector3d origin_;
  double u0_ = 0;  // origin in level-0 cell units
  double v0_ = 0;
  bool on_map_ = false;
  Start starts_[4];  // by the signs of the ray's (x, y) motion: on a cell boundary they differ
};

}  // namespace tp::sim
