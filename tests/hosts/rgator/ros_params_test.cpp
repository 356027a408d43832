// The ros: section is known to every build (a config validates with or without ROS): its
// topic names are checked against ROS's naming rule at the YAML position, its numbers by range.
#include <gtest/gtest.h>

#include "replay_fixtures.hpp"
#include "ros_params.hpp"
#include "tp/diagnostics.hpp"

namespace tp::rgator {
namespace {

TEST(RosParams, DefaultsAndGivenValuesAreRead) {
  test::Loaded l(
      test::worldConfig("ros: {cloud_topic: /velodyne_points, sensor_pose_topic: '', "
                        "sensor_extrinsic: [0.2, 0, 1.1, 0, 0.05, 0], cloud_wait_s: 2}\n"));
  const RosParams p = RosParams::fromParams(l.config.hostSection("ros"));
  EXPECT_EQ(p.cloud_topic, "/velodyne_points");
  EXPECT_EQ(p.odom_topic, "/odom");
  EXPECT_TRUE(p.sensor_pose_topic.empty());
  EXPECT_DOUBLE_EQ(p.sensor_extrinsic[2], 1.1);
  EXPECT_DOUBLE_EQ(p.sensor_extrinsic[4], 0.05);
  EXPECT_DOUBLE_EQ(p.cloud_wait_s, 2.0);
  EXPECT_EQ(p.cloud_queue, 100);
}

TEST(RosParams, ANameThatIsNoROSNameIsRefusedAtItsPosition) {
  test::Loaded l(test::worldConfig("ros:\n  odom_topic: /odom\n  path_topic: 'my path'\n"));
  try {
    RosParams::fromParams(l.config.hostSection("ros"));
    FAIL() << "no InputError";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("replay.yaml:"), std::string::npos) << what;
    EXPECT_NE(what.find("ros.path_topic 'my path' is not a ROS name"), std::string::npos) << what;
  }
}

TEST(RosParams, OutOfRangeNumbersAreRefusedWhenTheConfigLoads) {
  EXPECT_THROW(test::Loaded(test::worldConfig("ros: {cloud_wait_s: -1}\n")), InputError);
  EXPECT_THROW(test::Loaded(test::worldConfig("ros: {sensor_extrinsic: [0, 0, 1]}\n")), InputError);
}

}  // namespace
}  // namespace tp::rgator
