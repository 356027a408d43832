#pragma once

#include <Eigen/Geometry>

namespace tp::sim {

// The sensor's pose in the world frame for a vehicle standing on the terrain. The vehicle body
// frame (REP-103: x forward, y left, z up) sits at `vehicle_position` (world frame) and is
// rotated by yaw about z, then pitch about the new y, then roll about the new x (ZYX; positive
// pitch lowers the nose); the sensor sits at `mount_xyz_m` in the body frame with its axes
// parallel to the body's.
Eigen::Isometry3d sensorToWorld(const Eigen::Vector3d& vehicle_position, double yaw_rad,
                                double pitch_rad, double roll_rad,
                                const Eigen::Vector3d& mount_xyz_m);

}  // namespace tp::sim
