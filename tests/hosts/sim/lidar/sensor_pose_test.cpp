#include "sensor_pose.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "lidar_emulator.hpp"

namespace tp::sim {
namespace {

constexpr double kPi = std::numbers::pi;

TEST(SensorPose, YawTurnsTheMountOffsetAboutWorldZ) {
  const Eigen::Isometry3d t = sensorToWorld({10, 20, 3}, kPi / 2, 0, 0, {1.0, 0.0, 0.35});
  EXPECT_TRUE(t.translation().isApprox(Eigen::Vector3d(10, 21, 3.35), 1e-12));
  // The sensor's +x (ray azimuth 0) now points north.
  EXPECT_TRUE((t.linear() * Eigen::Vector3d::UnitX()).isApprox(Eigen::Vector3d::UnitY(), 1e-12));
}

TEST(SensorPose, PositivePitchLowersTheNoseAndPositiveRollLiftsTheLeftSide) {
  const double a = 0.5;
  const Eigen::Vector3d nose = sensorToWorld({0, 0, 0}, 0, a, 0, {1, 0, 0}).translation();
  EXPECT_TRUE(nose.isApprox(Eigen::Vector3d(std::cos(a), 0, -std::sin(a)), 1e-12));
  const Eigen::Vector3d left = sensorToWorld({0, 0, 0}, 0, 0, a, {0, 1, 0}).translation();
  EXPECT_TRUE(left.isApprox(Eigen::Vector3d(0, std::cos(a), std::sin(a)), 1e-12));
}

TEST(SensorPose, ComposesYawPitchRollInZyxOrder) {
  const double y = 0.7, p = -0.2, r = 0.3;
  const Eigen::Vector3d pos(1, -2, 0.5), mount(0.2, 0.1, 0.4);
  Eigen::Matrix3d rz, ry, rx;  // written out, not from Eigen's AngleAxis
  rz << std::cos(y), -std::sin(y), 0, std::sin(y), std::cos(y), 0, 0, 0, 1;
  ry << std::cos(p), 0, std::sin(p), 0, 1, 0, -std::sin(p), 0, std::cos(p);
  rx << 1, 0, 0, 0, std::cos(r), -std::sin(r), 0, std::sin(r), std::cos(r);
  const Eigen::Matrix3d rot = rz * ry * rx;
  const Eigen::Isometry3d t = sensorToWorld(pos, y, p, r, mount);
  EXPECT_TRUE(t.linear().isApprox(rot, 1e-12));
  EXPECT_TRUE(t.translation().isApprox(pos + rot * mount, 1e-12));
}

TEST(SensorPose, TheEmulatorUsesItsMount) {
  LidarParams params;
  params.mount_xyz_m = {0.3, 0.0, 1.2};
  const LidarEmulator lidar(params, GridGeometry({0, 0}, 1.0, 4, 4), FloatLayer(4, 4, 0.0f));
  const Eigen::Isometry3d t = lidar.sensorToWorld({1, 1, 0}, kPi, 0, 0);
  EXPECT_TRUE(t.translation().isApprox(Eigen::Vector3d(0.7, 1, 1.2), 1e-12));
}

}  // namespace
}  // namespace tp::sim
