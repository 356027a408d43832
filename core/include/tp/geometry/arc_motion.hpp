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
  const Pose2& start() const { return start_; }
  double curvature() const { return kappa_; }

 private:
  Pose2 start_;
  double kappa_, sin0_, cos0_;
};

// Poses at u0, u0 + du, u0 + 2 du, ... along one arc, by rotating the heading's unit vector
// one step at a time instead of a sincos per pose. Positions come from the closed form on the
// rotated vector, so rounding grows by about one ulp per step, not with the arc's length.
class ArcStepper {
 public:
  ArcStepper(const Pose2& start, double kappa, double u0, double du);
  OrientedPose pose() const;
  void next();

 private:
  Pose2 start_;
  double kappa_, sin0_, cos0_, u_, du_;
  double cos_, sin_;            // of the current heading
  double step_cos_, step_sin_;  // of the heading change per step
  bool straight_;
};

}  // namespace tp
