#include "tp/motion/kinematic_bicycle.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "tp/diagnostics.hpp"
#include "tp/geometry/arc_motion.hpp"
#include "tp/motion/angle.hpp"

namespace tp {

KinematicBicycle::KinematicBicycle(double wheelbase_m, double max_steering_rad)
    : wheelbase_(wheelbase_m), max_steering_(max_steering_rad) {
  if (!std::isfinite(wheelbase_) || wheelbase_ <= 0.0)
    throw InputError("bicycle model: wheelbase " + std::to_string(wheelbase_) +
                     " m is not allowed; it must be > 0 m");
  if (!std::isfinite(max_steering_) || max_steering_ <= 0.0 || max_steering_ >= 0.5 * motion::kPi)
    throw InputError("bicycle model: max steering angle " + std::to_string(max_steering_) +
                     " rad is not allowed; allowed (0, pi/2) rad");
}

double KinematicBicycle::minTurningRadius() const { return wheelbase_ / std::tan(max_steering_); }

double KinematicBicycle::curvature(double steering_rad) const {
  if (!(std::abs(steering_rad) <= max_steering_))
    throw std::invalid_argument("bicycle model: steering " + std::to_string(steering_rad) +
                                " rad exceeds the limit " + std::to_string(max_steering_) + " rad");
  return std::tan(steering_rad) / wheelbase_;
}

double KinematicBicycle::steeringFor(double curvature) const {
  return std::atan(curvature * wheelbase_);
}

Pose2 KinematicBicycle::integrate(const Pose2& start, double steering_rad, double speed_mps,
                                  double duration_s) const {
  return advanceAlongArc(start, curvature(steering_rad), speed_mps * duration_s);
}

}  // namespace tp
