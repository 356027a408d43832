#pragma once

#include <cmath>
#include <vector>

#include "tp/map/cell_region.hpp"

namespace tp {

// The cells a rectangular vehicle body may cover, precomputed per heading bin. An entry is
// conservative: it holds every cell the body can touch for a body centre anywhere inside the
// centre's cell and a heading anywhere inside the bin, so a check against it never misses.
class FootprintTable {
 public:
  FootprintTable() = default;
  FootprintTable(double length, double width, double resolution, int heading_bins = 32);

  // Offsets (dx, dy) from the cell that holds the body centre.
  const std::vector<CellIndex>& at(double yaw) const;
  int binOf(double yaw) const;
  const std::vector<CellIndex>& bin(int b) const { return bins_[b]; }
  // Largest |dx| or |dy| of any offset: a centre this far inside the map needs no bounds checks.
  int reach() const { return reach_; }
  int headingBins() const { return int(bins_.size()); }
  double binWidth() const { return 2.0 * M_PI / double(bins_.size()); }

 private:
  std::vector<std::vector<CellIndex>> bins_;
  int reach_ = 0;
};

// Whether the rectangle (centre, yaw, length x width) and the axis-aligned square (centre,
// half side) overlap (separating axis test). The reference the tests hold FCL against.
bool rectangleOverlapsSquare(double cx, double cy, double yaw, double length, double width,
                             double sx, double sy, double half_side);

}  // namespace tp
