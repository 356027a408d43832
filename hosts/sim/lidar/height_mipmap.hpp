#pragma once

#include <vector>

#include "tp/map/grid_geometry.hpp"
#include "tp/map/layer.hpp"

namespace tp::sim {

// A max-pyramid over a height field, so that a ray can skip every block whose highest column
// lies below it. Level 0 is the field itself with unknown (NaN) cells stored as -inf: a ray
// cannot hit a cell nobody knows the height of, so it passes through. Level k cell (i, j) is the
// max of the level k-1 cells (2i..2i+1, 2j..2j+1); children beyond the map's edge count as -inf.
// Level k has ceil(nx / 2^k) x ceil(ny / 2^k) cells; the top level is 1 x 1.
class HeightMipmap {
 public:
  struct Level {
    int nx = 0;
    int ny = 0;
    double cells = 1;        // level-0 cells per side of one cell of this level (2^k)
    std::vector<float> max;  // row-major from the south-west cell, like Layer
    float at(int ix, int iy) const { return max[std::size_t(iy) * nx + ix]; }
  };

  // Throws InputError when the layer's size differs from the geometry's.
  HeightMipmap(const GridGeometry& geometry, const FloatLayer& surface);

  const GridGeometry& geometry() const { return geometry_; }
  int levelCount() const { return int(levels_.size()); }
  const Level& level(int k) const { return levels_[std::size_t(k)]; }
  // The level-0 height of a cell, -inf where the surface is unknown.
  float height(int ix, int iy) const { return levels_.front().at(ix, iy); }

 private:
  GridGeometry geometry_;
  std::vector<Level> levels_;
};

}  // namespace tp::sim
