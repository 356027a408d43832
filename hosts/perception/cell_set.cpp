#include "cell_set.hpp"

namespace tp::perception {

CellSet::CellSet(int nx, int ny) : nx_(nx), member_(std::size_t(nx) * std::size_t(ny), 0) {}

bool CellSet::insert(CellIndex c) {
  std::uint8_t& m = member_[index(c)];
  if (m) return false;
  m = 1;
  cells_.push_back(c);
  bounds_ = bounds_.united(CellRegion::cell(c));
  return true;
}

void CellSet::clear() {
  for (const CellIndex& c : cells_) member_[index(c)] = 0;
  cells_.clear();
  bounds_ = {};
}

}  // namespace tp::perception
