#pragma once

#include <optional>
#include <vector>

#include <Eigen/Geometry>

#include "sensor_log.hpp"

namespace tp::rgator {

// x, y, z, roll, pitch, yaw -> the rigid motion (rotation Rz(yaw) Ry(pitch) Rx(roll), ENU).
Eigen::Isometry3d isometryFromXyzRpy(double x, double y, double z, double roll, double pitch,
                                     double yaw);

// The vehicle's pose at `t`, linear between the two logged poses around it (angles the short
// way); none outside the poses' time span. `poses` in increasing stamp order.
std::optional<Eigen::Isometry3d> vehicleAt(const std::vector<perception::LoggedPose>& poses,
                                           double t);

}  // namespace tp::rgator
