#include "tp/geometry/arc_motion.hpp"

#include <cmath>

namespace tp {

Pose2 advanceAlongArc(const Pose2& p, double kappa, double u) {
  const double dtheta = kappa * u;
  // Below this turn the series form avoids the 0/0 of (sin(theta + dtheta) - sin(theta)) / kappa.
  if (std::abs(dtheta) < 1e-9) {
    const double mid = p.yaw + 0.5 * dtheta;
    return {p.x + u * std::cos(mid), p.y + u * std::sin(mid), p.yaw + dtheta};
  }
  const double theta = p.yaw + dtheta;
  return {p.x + (std::sin(theta) - std::sin(p.yaw)) / kappa,
          p.y - (std::cos(theta) - std::cos(p.yaw)) / kappa, theta};
}

ArcMotion::ArcMotion(const Pose2& start, double kappa)
    : start_(start), kappa_(kappa), sin0_(std::sin(start.yaw)), cos0_(std::cos(start.yaw)) {}

Pose2 ArcMotion::at(double u) const {
  const double dtheta = kappa_ * u;
  if (std::abs(dtheta) < 1e-9) return advanceAlongArc(start_, kappa_, u);
  const double theta = start_.yaw + dtheta;
  return {start_.x + (std::sin(theta) - sin0_) / kappa_,
          start_.y - (std::cos(theta) - cos0_) / kappa_, theta};
}

}  // namespace tp
