#pragma once

#include <cstdint>
#include <limits>
#include <memory>
#include <vector>

#include "tp/motion/state_lattice.hpp"

namespace tp::dstar {

// Dense ids of the lattice states over a rectangle of positions (every heading), in tiles of
// 16 x 16 positions allocated on first use: a lookup is two loads, no hashing, and memory grows
// with the area a search touched, not with the rectangle (a 30 m repair window at 0.5 m and 16
// headings is 64 tiles of 16 KiB).
class LatticeStateIndex {
 public:
  using Id = std::uint32_t;
  static constexpr Id kNone = std::numeric_limits<Id>::max();

  LatticeStateIndex() = default;
  // Positions ix0 <= ix < ix0 + nx, iy0 <= iy < iy0 + ny; headings 0 <= heading < headings.
  LatticeStateIndex(int ix0, int iy0, int nx, int ny, int headings);

  bool covers(const LatticeState& s) const {
    return s.ix >= ix0_ && s.iy >= iy0_ && s.ix - ix0_ < nx_ && s.iy - iy0_ < ny_ &&
           s.heading >= 0 && s.heading < headings_;
  }
  // kNone when s has no id (or is not covered).
  Id find(const LatticeState& s) const;
  // The id slot of a covered state (kNone until assigned), its tile made if need be.
  Id& slot(const LatticeState& s);

 private:
  static constexpr int kTile = 16;
  std::size_t tileOf(int x, int y) const { return std::size_t(y / kTile) * tiles_x_ + x / kTile; }
  std::size_t inTile(int x, int y, int heading) const {
    return (std::size_t(y % kTile) * kTile + x % kTile) * headings_ + heading;
  }

  int ix0_ = 0, iy0_ = 0, nx_ = 0, ny_ = 0, headings_ = 0, tiles_x_ = 0;
  std::vector<std::unique_ptr<Id[]>> tiles_;
};

}  // namespace tp::dstar
