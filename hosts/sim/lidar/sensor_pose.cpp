#include "sensor_pose.hpp"

namespace tp::sim {

Eigen::Isometry3d sensorToWorld(const Eigen::Vector3d& vehicle_position, double yaw_rad,
                                double pitch_rad, double roll_rad,
                                const Eigen::Vector3d& mount_xyz_m) {
  Eigen::Isometry3d body = Eigen::Isometry3d::Identity();
  body.translate(vehicle_position);
  body.rotate(Eigen::AngleAxisd(yaw_rad, Eigen::Vector3d::UnitZ()) *
              Eigen::AngleAxisd(pitch_rad, Eigen::Vector3d::UnitY()) *
              Eigen::AngleAxisd(roll_rad, Eigen::Vector3d::UnitX()));
  return body * Eigen::Translation3d(mount_xyz_m);
}

}  // namespace tp::sim
