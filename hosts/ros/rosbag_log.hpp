#pragma once

#include <filesystem>

#include "replay_log.hpp"
#include "ros_params.hpp"
#include "sensor_log.hpp"

namespace tp::ros1 {

// Reads a ROS 1 bag (rosbag format 2.0, through librosbag_storage) into a replay log: the
// `ros:` section's cloud, odometry, goal and sensor-pose topics, by their header stamps, in the
// bag's order (RosInputs). Everything else in the bag is ignored. Throws InputError naming the
// bag for a file rosbag cannot open, a topic of another message type, a message that cannot be
// read or one RosInputs refuses (with its topic, index and stamp).
rgator::ReplayLog readRosbag(const std::filesystem::path& bag, const rgator::RosParams& params);

// Writes a native log (`tplan run --record`) as a bag a ROS user can play: poses as Odometry,
// clouds as PointCloud2 in the sensor frame with each scan's sensor pose as a PoseStamped on
// sensor_pose_topic (/tplan/sensor_pose when the config names none), and the goal as a
// PoseStamped at the log's start. Soil sightings have no ROS message and are left out. Written
// to a temporary name and renamed. Throws InputError naming the log or the bag.
void writeBagFromLog(const std::filesystem::path& log_dir, const std::filesystem::path& bag,
                     const rgator::RosParams& params);

}  // namespace tp::ros1
