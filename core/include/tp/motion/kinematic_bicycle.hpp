#pragma once

#include "tp/geometry/pose.hpp"

namespace tp {

// The kinematic single-track ("bicycle") model of an Ackermann vehicle, reference point at the
// rear axle: x' = v cos(theta), y' = v sin(theta), theta' = v tan(phi) / L, with steering
// |phi| <= phi_max. For constant steering and speed the motion is an arc of curvature
// tan(phi) / L (a straight at phi = 0), integrated here in closed form.
class KinematicBicycle {
 public:
  // Throws InputError unless 0 < wheelbase and 0 < max_steering < pi/2 (rad).
  KinematicBicycle(double wheelbase_m, double max_steering_rad);

  double wheelbase() const { return wheelbase_; }
  double maxSteering() const { return max_steering_; }
  // R_min = L / tan(phi_max).
  double minTurningRadius() const;
  // tan(phi) / L; std::invalid_argument when |phi| > phi_max (the model cannot steer there).
  double curvature(double steering_rad) const;
  // The steering angle that drives curvature kappa: atan(kappa L).
  double steeringFor(double curvature) const;
  // The pose after `duration` s at constant steering and (signed) speed, in closed form.
  Pose2 integrate(const Pose2& start, double steering_rad, double speed_mps,
                  double duration_s) const;

 private:
  double wheelbase_;
  double max_steering_;
};

}  // namespace tp
