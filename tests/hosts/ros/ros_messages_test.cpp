// ROS 1 messages <-> the planner's types, against independent constructions (Eigen's angle-axis
// composition for orientations, hand-computed cells for the cost grid).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "pose_interpolation.hpp"
#include "ros_messages.hpp"
#include "tp/cost/cost_model.hpp"
#include "tp/diagnostics.hpp"

namespace tp::ros1 {
namespace {

geometry_msgs::Quaternion quaternion(double roll, double pitch, double yaw) {
  const Eigen::Quaterniond q(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) *
                             Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
                             Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()));
  geometry_msgs::Quaternion m;
  m.x = q.x(), m.y = q.y(), m.z = q.z(), m.w = q.w();
  return m;
}

TEST(RosMessages, OdometryGivesBackTheRollPitchAndYawItWasMadeOf) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> angle(-M_PI, M_PI), tilt(-1.4, 1.4);
  for (int i = 0; i < 200; ++i) {
    const double roll = tilt(rng), pitch = tilt(rng), yaw = angle(rng);
    nav_msgs::Odometry o;
    o.header.stamp.fromSec(12.5);
    o.pose.pose.position.x = 1.0 * i, o.pose.pose.position.y = -2.0, o.pose.pose.position.z = 0.3;
    o.pose.pose.orientation = quaternion(roll, pitch, yaw);
    o.twist.twist.linear.x = 0.7;
    const perception::LoggedPose p = poseFromOdometry(o, "/odom #0");
    EXPECT_NEAR(p.roll, roll, 1e-9);
    EXPECT_NEAR(p.pitch, pitch, 1e-9);
    EXPECT_NEAR(p.yaw, yaw, 1e-9);
    EXPECT_DOUBLE_EQ(p.x, 1.0 * i);
    EXPECT_DOUBLE_EQ(p.stamp_s, 12.5);
    EXPECT_DOUBLE_EQ(p.speed_mps, 0.7);
    // And back through the isometry the manifest reader uses for the same angles.
    const Eigen::Isometry3d a = rgator::isometryFromXyzRpy(0, 0, 0, p.roll, p.pitch, p.yaw);
    const Eigen::Isometry3d b = isometryOf(o.pose.pose, "/odom #0");
    EXPECT_TRUE(a.linear().isApprox(b.linear(), 1e-9));
  }
}

TEST(RosMessages, AnUnnormalisedQuaternionIsNormalisedAZeroOneRefused) {
  geometry_msgs::Pose p;
  p.orientation = quaternion(0, 0, 0.8);
  p.orientation.z *= 3, p.orientation.w *= 3;
  EXPECT_NEAR(planarPose(p, "/goal #0").yaw, 0.8, 1e-12);
  p.orientation = geometry_msgs::Quaternion();
  p.orientation.w = 0;
  try {
    planarPose(p, "/goal #3 (stamp 2 s)");
    ADD_FAILURE() << "a zero quaternion was taken";
  } catch (const InputError& e) {
    EXPECT_NE(
        std::string(e.what()).find("/goal #3 (stamp 2 s): the orientation quaternion is zero"),
        std::string::npos)
        << e.what();
  }
}

TEST(RosMessages, NonFiniteNumbersAreRefusedWithWhatIsNotFinite) {
  nav_msgs::Odometry o;
  o.pose.pose.orientation.w = 1;
  o.pose.pose.position.y = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(poseFromOdometry(o, "/odom #1"), InputError);
  o.pose.pose.position.y = 0;
  o.pose.pose.orientation.x = std::numeric_limits<double>::infinity();
  try {
    poseFromOdometry(o, "/odom #1");
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("/odom #1: the orientation is not finite"),
              std::string::npos)
        << e.what();
  }
}

TEST(RosMessages, APathKeepsEveryPoseAndItsHeading) {
  Path path;
  for (int i = 0; i < 20; ++i) path.push_back({{0.5 * i, std::sin(0.3 * i), -3.0 + 0.31 * i}});
  const nav_msgs::Path m = pathMsg(path, "map", 7.25);
  ASSERT_EQ(m.poses.size(), path.size());
  EXPECT_EQ(m.header.frame_id, "map");
  EXPECT_DOUBLE_EQ(m.header.stamp.toSec(), 7.25);
  for (std::size_t i = 0; i < path.size(); ++i) {
    const Pose2 back = planarPose(m.poses[i].pose, "path");
    EXPECT_DOUBLE_EQ(back.x, path[i].pose.x);
    EXPECT_DOUBLE_EQ(back.y, path[i].pose.y);
    EXPECT_NEAR(std::remainder(back.yaw - path[i].pose.yaw, 2 * M_PI), 0.0, 1e-12);
  }
}

TEST(RosMessages, TheCostGridScalesCTotalMarksLethalAndUnknownCells) {
  TerrainMap map(GridGeometry({-2.0, 5.0}, 0.25, 4, 3));
  FloatLayer& c = map.addFloatLayer(layers::kCTotal, 0.0f);
  FloatLayer& lethal = map.addFloatLayer(kLethalLayer, 0.0f);
  c(1, 0) = 1.0f;   // half of c_high 2
  c(2, 0) = 1.99f;  // just below it
  c(3, 0) = 2.0f;   // at c_high: lethal by the fusion rule
  c(0, 1) = std::numeric_limits<float>::quiet_NaN();
  c(1, 2) = 0.1f;
  lethal(1, 2) = 1.0f;  // a term's lethal test
  const nav_msgs::OccupancyGrid g = costGridMsg(map, 2.0, "odom", 3.0);
  EXPECT_EQ(g.info.width, 4u);
  EXPECT_EQ(g.info.height, 3u);
  EXPECT_FLOAT_EQ(g.info.resolution, 0.25f);
  EXPECT_DOUBLE_EQ(g.info.origin.position.x, -2.0);
  EXPECT_DOUBLE_EQ(g.info.origin.position.y, 5.0);
  ASSERT_EQ(g.data.size(), 12u);
  EXPECT_EQ(g.data[0], 0);
  EXPECT_EQ(g.data[1], 49);  // floor(99 * 0.5)
  EXPECT_EQ(g.data[2], 98);  // floor(99 * 0.995)
  EXPECT_EQ(g.data[3], 100);
  EXPECT_EQ(g.data[4], -1);   // (0, 1): row 1 starts at 4
  EXPECT_EQ(g.data[9], 100);  // (1, 2)
  EXPECT_EQ(g.header.frame_id, "odom");
}

TEST(RosMessages, AMapWithoutCostsIsAllUnknown) {
  const TerrainMap map(GridGeometry({0.0, 0.0}, 1.0, 2, 2));
  const nav_msgs::OccupancyGrid g = costGridMsg(map, 1.0, "map", 0.0);
  EXPECT_EQ(g.data, std::vector<std::int8_t>(4, -1));
}

}  // namespace
}  // namespace tp::ros1
