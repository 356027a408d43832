#include "pose_interpolation.hpp"

#include <algorithm>
#include <cmath>

namespace tp::rgator {

Eigen::Isometry3d isometryFromXyzRpy(double x, double y, double z, double roll, double pitch,
                                     double yaw) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translation() = Eigen::Vector3d(x, y, z);
  t.linear() = (Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) *
                Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
                Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()))
                   .toRotationMatrix();
  return t;
}

std::optional<Eigen::Isometry3d> vehicleAt(const std::vector<perception::LoggedPose>& poses,
                                           double t) {
  if (poses.empty() || t < poses.front().stamp_s || t > poses.back().stamp_s) return std::nullopt;
  const auto hi =
      std::lower_bound(poses.begin(), poses.end(), t,
                       [](const perception::LoggedPose& p, double s) { return p.stamp_s < s; });
  const perception::LoggedPose& b = *hi;
  const perception::LoggedPose& a = hi == poses.begin() ? b : *(hi - 1);
  const double span = b.stamp_s - a.stamp_s;
  const double w = span > 0 ? (t - a.stamp_s) / span : 1.0;
  const auto mix = [w](double u, double v) { return u + w * (v - u); };
  const auto mixAngle = [w](double u, double v) { return u + w * std::remainder(v - u, 2 * M_PI); };
  return isometryFromXyzRpy(mix(a.x, b.x), mix(a.y, b.y), mix(a.z, b.z), mixAngle(a.roll, b.roll),
                            mixAngle(a.pitch, b.pitch), mixAngle(a.yaw, b.yaw));
}

}  // namespace tp::rgator
