#pragma once

#include <cstddef>
#include <functional>

#include "tp/plugins/primitive_set.hpp"

namespace tp {

// A state of the lattice: position (ix, iy) * resolution in the world frame, and a heading
// index into the lattice's HeadingSet.
struct LatticeState {
  int ix = 0;
  int iy = 0;
  int heading = 0;

  friend bool operator==(const LatticeState&, const LatticeState&) = default;
};

struct LatticeStateHash {
  std::size_t operator()(const LatticeState& s) const {
    return std::hash<long long>()((static_cast<long long>(s.ix) * 73856093) ^
                                  (static_cast<long long>(s.iy) * 19349663) ^ s.heading);
  }
};

// A motion between lattice states: from (0, 0, start_heading) to (dx, dy, end_heading) in
// cells, translation-invariant. `motion` starts at the origin with the start heading's angle;
// its segments never curve more than 1 / R_min and end exactly on (dx, dy) * resolution.
struct LatticePrimitive {
  int id = 0;
  int start_heading = 0;
  int end_heading = 0;
  int dx = 0;
  int dy = 0;
  Primitive motion;

  double length() const { return motion.length(); }
  bool reverse() const { return !motion.segments.empty() && motion.segments.front().length < 0; }
};

}  // namespace tp
