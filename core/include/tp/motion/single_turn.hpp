#pragma once

#include <optional>

#include "tp/plugins/primitive_set.hpp"

namespace tp {

// The gentlest one-turn motion from (0, 0, start_yaw) to (x, y, end_yaw): a straight, one arc,
// a straight, with the largest radius that fits, so that one of the two straights is empty.
// It is the tangent construction of Nav2 Smac's lattice generator: the arc touches the start
// and end heading lines at equal distances from where they cross. Lengths in m.
struct SingleTurn {
  double radius = 0.0;  // 0 for a pure straight
  double before = 0.0;  // straight before the arc
  double arc = 0.0;     // |arc length|
  double after = 0.0;   // straight after the arc
  bool left = true;

  double length() const { return before + arc + after; }
};

// nullopt when no such forward motion exists: the end lies behind either heading line, the
// headings differ by pi or more, or (equal headings) the end is not straight ahead.
std::optional<SingleTurn> singleTurn(double start_yaw, double end_yaw, double x, double y);

// As segments from (0, 0, start_yaw), empty straights left out; word "S", "LS", "SR", ...
Primitive toPrimitive(const SingleTurn& turn, double start_yaw);

}  // namespace tp
