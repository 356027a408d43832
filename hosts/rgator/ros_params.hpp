#pragma once

#include <array>
#include <string>

#include "tp/config/pipeline_config.hpp"
#include "tp/params/param_schema.hpp"
#include "tp/params/param_values.hpp"

namespace tp::rgator {

// The `ros:` section: the topics of the ROS 1 node (`tplan ros`) and of a rosbag replay
// (`tplan replay BAG.bag`), and how clouds get their sensor pose (README.md, "ROS"). Known to
// every build, so that one config validates whether or not this build has ROS.
struct RosParams {
  std::string cloud_topic = "/points";  // sensor_msgs/PointCloud2, sensor frame
  std::string odom_topic = "/odom";     // nav_msgs/Odometry, the vehicle in the world (ENU)
  std::string goal_topic = "/goal";     // geometry_msgs/PoseStamped
  // geometry_msgs/PoseStamped: the sensor-to-world pose at a cloud's stamp; "" (default): the
  // odometry interpolated at the stamp times sensor_extrinsic.
  std::string sensor_pose_topic;
  std::string path_topic = "/tplan/path";                    // nav_msgs/Path, published
  std::string costmap_topic = "/tplan/costmap";              // nav_msgs/OccupancyGrid, published
  std::string profile_topic = "/tplan/tick_profile";         // std_msgs/String (JSON), published
  std::string frame_id = "map";                              // of what is published
  std::array<double, 6> sensor_extrinsic{0, 0, 0, 0, 0, 0};  // x y z [m] roll pitch yaw [rad]
  double costmap_hz = 1.0;  // OccupancyGrid publications per second of log time
  // How long (wall) the node waits for the clouds stamped up to a tick before it ticks without
  // them: 0 is a live vehicle's choice (no latency added; a late cloud goes into a later
  // tick); > 0 makes the node tick on the same inputs as a replay of the same messages.
  double cloud_wait_s = 0.0;
  int cloud_queue = 100, odom_queue = 10000;  // subscriber queues (messages)
  // Log time the node keeps of its inputs and figures (ticks, timings, plans): a node runs for
  // a shift, so older entries are forgotten and its memory stays bounded (README.md, "ROS").
  double keep_s = 600.0;

  static const ParamSchema& schema();
  // Throws InputError at the section's YAML position for a name that is not a ROS name.
  static RosParams fromParams(const ParamValues& v);
};

// The `ros:` config section, for loadPipelineConfig.
const ConfigSection& rosSection();

}  // namespace tp::rgator
