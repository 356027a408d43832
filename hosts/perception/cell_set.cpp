#include "cell_set.hpp"

#include <algorithm>

namespace tp::perception {

CellSet::CellSet(int nx, int ny) : nx_(nx), member_(std::size_t(nx) * std::size_t(ny), 0) {}

bool CellSet::insert(CellIndex c) {
  std::uint8_t& m = member_[index(c)];
  if (m) return false;
  m = 1;
  if (cells_.empty()) bounds_ = CellRegion::cell(c);
  cells_.push_back(c);
  // By hand rather than CellRegion::united(): this runs for every return of a scan, and that
  // is a call into the core library that cannot be inlined.
  bounds_.ix0 = std::min(bounds_.ix0, c.ix);
  bounds_.iy0 = std::min(bounds_.iy0, c.iy);
  bounds_.ix1 = std::max(bounds_.ix1, c.ix + 1);
  bounds_.iy1 = std::max(bounds_.iy1, c.iy + 1);
  return true;
}

void CellSet::clear() {
  for (const CellIndex& c : cells_) member_[index(c)] = 0;
  cells_.clear();
  bounds_ = {};
}

}  // namespace tp::perception
