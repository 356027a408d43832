#pragma once

#include <cstdint>
#include <vector>

#include "tp/map/layer.hpp"

namespace tp {

// For every cell, how many lethal cells lie in the square of half-side `reach` cells around
// it. The vehicle's conservative footprint fits in that square for every heading, so a zero
// count clears a footprint check with one load instead of one per footprint cell; the edge
// evaluator keeps it current as the lethal layer changes.
class LethalNeighbourhood {
 public:
  LethalNeighbourhood() = default;
  LethalNeighbourhood(int nx, int ny, int reach);

  // Recounts the cells whose square intersects `changed` (a cell is lethal unless its value is
  // below 0.5, so NaN counts as lethal, as in the footprint check).
  void update(const FloatLayer& lethal, const CellRegion& changed);
  bool noneNear(std::size_t linear_index) const { return counts_[linear_index] == 0; }
  std::uint32_t count(std::size_t linear_index) const { return counts_[linear_index]; }

 private:
  int nx_ = 0, ny_ = 0, reach_ = 0;
  std::vector<std::uint32_t> counts_;
};

}  // namespace tp
