#pragma once

#include "tp/geometry/pose.hpp"

namespace tp {

// The pose reached from `start` after signed arc length u along a path of constant curvature
// kappa (1/m, + turns left when driving forward; u < 0 drives in reverse with the same
// steering). Exact (closed form), also for kappa = 0.
Pose2 advanceAlongArc(const Pose2& start, double kappa, double u);

// advanceAlongArc for many u on one arc: the start's sine and cosine are computed once, so a
// pose costs one sincos (the hot path of J(e)).
class ArcMotion {
 public:
  ArcMotion(const Pose2& start, double kappa);
  Pose2 at(double u) const;

 private:
  Pose2 start_;
  double kappa_, sin0_, cos0_;
};

}  // namespace tp
