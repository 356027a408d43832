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
  // A straight line needs no trigonometry: what advanceAlongArc computes, bit for bit.
  if (kappa_ == 0.0) return {start_.x + u * cos0_, start_.y + u * sin0_, start_.yaw + kappa_ * u};
  const double dtheta = kappa_ * u;
  if (std::abs(dtheta) < 1e-9) return advanceAlongArc(start_, kappa_, u);
  const double theta = start_.yaw + dtheta;
  return {start_.x + (std::sin(theta) - sin0_) / kappa_,
          start_.y - (std::cos(theta) - cos0_) / kappa_, theta};
}

ArcStepper::ArcStepper(const Pose2& start, double kappa, double u0, double du)
    : start_(start),
      kappa_(kappa),
      sin0_(std::sin(start.yaw)),
      cos0_(std::cos(start.yaw)),
      u_(u0),
      du_(du),
      cos_(std::cos(start.yaw + kappa * u0)),
      sin_(std::sin(start.yaw + kappa * u0)),
      step_cos_(std::cos(kappa * du)),
      step_sin_(std::sin(kappa * du)),
      straight_(kappa == 0.0) {}

OrientedPose ArcStepper::pose() const {
  if (straight_)
    return {{start_.x + u_ * cos0_, start_.y + u_ * sin0_, start_.yaw + kappa_ * u_}, cos_, sin_};
  const double dtheta = kappa_ * u_;
  // The same small-turn switch as advanceAlongArc: (sin - sin0) / kappa cancels below it.
  if (std::abs(dtheta) < 1e-9) {
    const Pose2 p = advanceAlongArc(start_, kappa_, u_);
    return {p, cos_, sin_};
  }
  return {
      {start_.x + (sin_ - sin0_) / kappa_, start_.y - (cos_ - cos0_) / kappa_, start_.yaw + dtheta},
      cos_,
      sin_};
}

void ArcStepper::next() {
  u_ += du_;
  if (straight_) return;
  const double c = cos_ * step_cos_ - sin_ * step_sin_;
  sin_ = sin_ * step_cos_ + cos_ * step_sin_;
  cos_ = c;
}

}  // namespace tp
