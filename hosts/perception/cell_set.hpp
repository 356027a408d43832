#pragma once

#include <cstdint>
#include <vector>

#include "tp/map/cell_region.hpp"

namespace tp::perception {

// The distinct cells of an nx x ny raster that one update touched, in first-touch order (so
// that what is done with them is deterministic), with their bounding box. clear() costs what
// was inserted, not the raster, so that a scan touching little pays little.
class CellSet {
 public:
  CellSet(int nx, int ny);

  // False if the cell was already in; the cell must lie on the raster.
  bool insert(CellIndex c);
  bool contains(CellIndex c) const { return member_[index(c)] != 0; }
  void clear();

  const std::vector<CellIndex>& cells() const { return cells_; }
  std::size_t size() const { return cells_.size(); }
  bool empty() const { return cells_.empty(); }
  CellRegion bounds() const { return bounds_; }

 private:
  std::size_t index(CellIndex c) const { return std::size_t(c.iy) * std::size_t(nx_) + c.ix; }

  int nx_;
  std::vector<std::uint8_t> member_;
  std::vector<CellIndex> cells_;
  CellRegion bounds_;
};

}  // namespace tp::perception
