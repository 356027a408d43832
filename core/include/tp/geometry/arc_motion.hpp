#pragma once

#include "tp/geometry/pose.hpp"

namespace tp {

// The pose reached from `start` after signed arc length u along a path of constant curvature
// kappa (1/m, + turns left when driving forward; u < 0 drives in reverse with the same
// steering). Exact (closed form), also for kappa = 0.
Pose2 advanceAlongArc(const Pose2& start, double kappa, double u);

}  // namespace tp
