#include "lattice_state_index.hpp"

#include <algorithm>

namespace tp::dstar {

LatticeStateIndex::LatticeStateIndex(int ix0, int iy0, int nx, int ny, int headings)
    : ix0_(ix0),
      iy0_(iy0),
      nx_(std::max(nx, 0)),
      ny_(std::max(ny, 0)),
      headings_(headings),
      tiles_x_((nx_ + kTile - 1) / kTile) {
  tiles_.resize(std::size_t(tiles_x_) * ((ny_ + kTile - 1) / kTile));
}

LatticeStateIndex::Id LatticeStateIndex::find(const LatticeState& s) const {
  if (!covers(s)) return kNone;
  const int x = s.ix - ix0_, y = s.iy - iy0_;
  const auto& tile = tiles_[tileOf(x, y)];
  return tile ? tile[inTile(x, y, s.heading)] : kNone;
}

LatticeStateIndex::Id& LatticeStateIndex::slot(const LatticeState& s) {
  const int x = s.ix - ix0_, y = s.iy - iy0_;
  auto& tile = tiles_[tileOf(x, y)];
  if (!tile) {
    const std::size_t n = std::size_t(kTile) * kTile * headings_;
    tile = std::make_unique<Id[]>(n);
    std::fill_n(tile.get(), n, kNone);
  }
  return tile[inTile(x, y, s.heading)];
}

}  // namespace tp::dstar
