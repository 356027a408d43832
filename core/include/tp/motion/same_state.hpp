#pragma once

#include <cmath>

#include "tp/geometry/pose.hpp"

namespace tp::motion {

// States closer than this (m and rad) are one state and the steering solvers join them by the
// empty path: below it the geometry is rounding noise, and a goal 1e-12 m to the side or 1e-10 m
// behind would otherwise cost a full loop (Dubins) or a cusp word of length ~sqrt(noise)
// (Reeds-Shepp).
inline constexpr double kSameState = 1e-9;

inline bool sameState(const Pose2& a, const Pose2& b) {
  const double dx = b.x - a.x, dy = b.y - a.y;
  return dx * dx + dy * dy < kSameState * kSameState &&
         std::abs(wrapAngle(b.yaw - a.yaw)) < kSameState;
}

}  // namespace tp::motion
