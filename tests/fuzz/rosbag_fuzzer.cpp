// A ROS 1 bag through the rosbag replay reader (hosts/ros, when built): readRosbag(), then
// every cloud loaded as the replay loads it. The seed is a small bag the project's export
// writes (TP_FUZZ_SEED_OUT).
#include <geometry_msgs/PoseStamped.h>
#include <nav_msgs/Odometry.h>
#include <rosbag/bag.h>

#include <cstdint>
#include <cstdlib>

#include "fuzz_support.hpp"
#include "point_cloud2_scan.hpp"
#include "ros_messages.hpp"
#include "rosbag_log.hpp"

namespace {
namespace fs = std::filesystem;

tp::rgator::RosParams params() {
  tp::rgator::RosParams p;
  p.sensor_pose_topic = "/tplan/sensor_pose";
  return p;
}

// Odometry at 10 Hz for 0.5 s, two clouds of 12 points with their sensor poses, a goal.
void writeSeed(const fs::path& path) {
  rosbag::Bag b;
  b.open(path.string(), rosbag::bagmode::Write);
  for (int k = 0; k <= 5; ++k) {
    const double t = 0.1 * k;
    nav_msgs::Odometry o;
    o.header.stamp.fromSec(t);
    o.pose.pose = tp::ros1::poseMsg(tp::Pose2{0.5 * t, 1.0, 0.1});
    b.write("/odom", ros::Time(1.0 + t), o);
    if (k == 0) {
      geometry_msgs::PoseStamped g;
      g.pose = tp::ros1::poseMsg(tp::Pose2{9.0, 1.0, 0.0});
      b.write("/goal", ros::Time(1.0 + t), g);
    }
    if (k % 2 == 1) {
      pcl::PointCloud<pcl::PointXYZ> c;
      for (int i = 0; i < 12; ++i) c.push_back(pcl::PointXYZ(0.5f * i, 0.1f * i, -0.5f));
      sensor_msgs::PointCloud2 m = tp::ros1::pointCloud2From(c);
      m.header.stamp.fromSec(t);
      geometry_msgs::PoseStamped s;
      s.header = m.header;
      s.pose = tp::ros1::poseMsg(tp::Pose2{0.5 * t, 1.0, 0.1}, 0.5);
      b.write("/tplan/sensor_pose", ros::Time(1.0 + t), s);
      b.write("/points", ros::Time(1.0 + t), m);
    }
  }
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  if (const char* out = tp::fuzz::seedOutDir()) {
    fs::create_directories(out);
    writeSeed(fs::path(out) / "small.bag");
    std::exit(0);
  }
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const fs::path bag = tp::fuzz::scratchDir() / "in.bag";
  tp::fuzz::writeBytes(bag, tp::fuzz::asText(data, size));
  tp::fuzz::expectOnlyInputError([&] {
    const tp::rgator::ReplayLog log = tp::ros1::readRosbag(bag, params());
    for (std::size_t i = 0; i < log.clouds.size(); ++i) {
      try {
        (void)log.load_cloud(i);
      } catch (const tp::InputError&) {  // one bad cloud: the replay skips it and goes on
      }
    }
  });
  return 0;
}
