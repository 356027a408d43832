#pragma once

// A second, independent Dubins solver for checking the first: world-frame circle geometry
// (tangent points between turning circles, and the middle circle of CCC words) instead of the
// normal-form algebra, every word computed, no pruning. Slow and simple on purpose.

#include <array>

#include "tp/geometry/pose.hpp"

namespace tp::test {

// Lengths in m of the six words LSL, RSR, RSL, LSR, RLR, LRL (+inf where a word does not
// exist), each as the shortest of its own variants.
std::array<double, 6> independentDubinsLengths(const Pose2& from, const Pose2& to, double radius);

double independentDubinsLength(const Pose2& from, const Pose2& to, double radius);

}  // namespace tp::test
