#pragma once

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <Eigen/Geometry>

namespace tp::perception {

// One LiDAR revolution as a driver delivers it (the emulator, or a recorded log): the points in
// the sensor frame and where the sensor was in the world frame (ENU, SPEC §2) at `stamp_s`.
struct LidarScan {
  double stamp_s = 0;
  Eigen::Isometry3d sensor_to_world = Eigen::Isometry3d::Identity();
  pcl::PointCloud<pcl::PointXYZ> cloud;  // sensor frame [m]; no NaN points
};

}  // namespace tp::perception
