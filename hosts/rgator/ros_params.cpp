#include "ros_params.hpp"

#include <cctype>

#include "tp/diagnostics.hpp"

namespace tp::rgator {

namespace {

// A ROS graph resource name (wiki.ros.org/Names): a letter, '/' or '~' first, then letters,
// digits, '_' and '/'.
bool isRosName(const std::string& s) {
  if (s.empty()) return false;
  const auto first = static_cast<unsigned char>(s[0]);
  if (!std::isalpha(first) && s[0] != '/' && s[0] != '~') return false;
  for (char ch : s) {
    const auto c = static_cast<unsigned char>(ch);
    if (!std::isalnum(c) && ch != '_' && ch != '/' && ch != '~') return false;
  }
  return s.find("//") == std::string::npos;
}

std::string name(const ParamValues& v, const char* key, bool may_be_empty = false) {
  const std::string& s = v.string(key);
  if ((may_be_empty && s.empty()) || isRosName(s)) return s;
  const std::string where = v.where(key).str();
  throw InputError((where.empty() ? std::string("ros") : where) + ": ros." + key + " '" + s +
                   "' is not a ROS name (a letter, '/' or '~', then letters, digits, '_', '/')");
}

}  // namespace

const ParamSchema& RosParams::schema() {
  const RosParams d;
  static const ParamSchema s{
      stringParam("cloud_topic", d.cloud_topic, "sensor_msgs/PointCloud2 in the sensor frame"),
      stringParam("odom_topic", d.odom_topic, "nav_msgs/Odometry: the vehicle in the world (ENU)"),
      stringParam("goal_topic", d.goal_topic, "geometry_msgs/PoseStamped: a new goal"),
      stringParam("sensor_pose_topic", d.sensor_pose_topic,
                  "geometry_msgs/PoseStamped: the sensor's pose at a cloud's stamp; empty: the "
                  "odometry at the stamp times sensor_extrinsic"),
      stringParam("path_topic", d.path_topic, "nav_msgs/Path: the committed path (published)"),
      stringParam("costmap_topic", d.costmap_topic,
                  "nav_msgs/OccupancyGrid: c_total and the lethal mask (published)"),
      stringParam("profile_topic", d.profile_topic,
                  "std_msgs/String: each tick's module timings as JSON (published)"),
      stringParam("frame_id", d.frame_id, "frame of what the node publishes"),
      numberListParam("sensor_extrinsic",
                      std::vector<double>(d.sensor_extrinsic.begin(), d.sensor_extrinsic.end()),
                      "m, rad", 6, -1e3, 1e3,
                      "the sensor in the vehicle frame: x, y, z, roll, pitch, yaw"),
      numberParam("costmap_hz", d.costmap_hz, "Hz", 0.0, 100.0,
                  "OccupancyGrid publications per second of log time; 0: none"),
      numberParam("cloud_wait_s", d.cloud_wait_s, "s", 0.0, 60.0,
                  "wall time a tick waits for the clouds stamped up to it; 0: none (live); "
                  "> 0: the same inputs per tick as a replay of the messages"),
      integerParam("cloud_queue", d.cloud_queue, 1, 1e6, "subscriber queue for clouds"),
      integerParam("odom_queue", d.odom_queue, 1, 1e7, "subscriber queue for odometry"),
      numberParam("keep_s", d.keep_s, "s", 1.0, 1e7,
                  "log time the node keeps of its inputs, ticks, timings and plans; older ones "
                  "are forgotten (summary.json's figures cover the last keep_s, its counts the "
                  "whole run)"),
  };
  return s;
}

const ConfigSection& rosSection() {
  static const ConfigSection s{"ros", &RosParams::schema()};
  return s;
}

RosParams RosParams::fromParams(const ParamValues& v) {
  RosParams p;
  p.cloud_topic = name(v, "cloud_topic");
  p.odom_topic = name(v, "odom_topic");
  p.goal_topic = name(v, "goal_topic");
  p.sensor_pose_topic = name(v, "sensor_pose_topic", true);
  p.path_topic = name(v, "path_topic");
  p.costmap_topic = name(v, "costmap_topic");
  p.profile_topic = name(v, "profile_topic");
  p.frame_id = name(v, "frame_id");
  const std::vector<double>& e = v.numberList("sensor_extrinsic");
  for (std::size_t i = 0; i < p.sensor_extrinsic.size(); ++i) p.sensor_extrinsic[i] = e.at(i);
  p.costmap_hz = v.number("costmap_hz");
  p.cloud_wait_s = v.number("cloud_wait_s");
  p.cloud_queue = int(v.integer("cloud_queue"));
  p.odom_queue = int(v.integer("odom_queue"));
  p.keep_s = v.number("keep_s");
  return p;
}

}  // namespace tp::rgator
