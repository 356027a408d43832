#pragma once

#include <string>

#include <geometry_msgs/PoseStamped.h>
#include <nav_msgs/OccupancyGrid.h>
#include <nav_msgs/Odometry.h>
#include <nav_msgs/Path.h>
#include <Eigen/Geometry>

#include "sensor_log.hpp"
#include "tp/geometry/pose.hpp"
#include "tp/map/terrain_map.hpp"

namespace tp::ros1 {

// Conversions between ROS 1 messages and the planner's types. Each reader checks what it
// reads (finite numbers, a quaternion that is not zero) and throws InputError naming `where`.

// The vehicle pose of an odometry message: position, the quaternion as roll/pitch/yaw
// (Rz Ry Rx, ENU), twist.linear.x as the speed, header.stamp as the stamp.
perception::LoggedPose poseFromOdometry(const nav_msgs::Odometry& msg, const std::string& where);
// A planar pose (x, y, yaw) of a pose message, e.g. a goal.
Pose2 planarPose(const geometry_msgs::Pose& msg, const std::string& where);
// The rigid motion of a pose message, e.g. a sensor's pose.
Eigen::Isometry3d isometryOf(const geometry_msgs::Pose& msg, const std::string& where);

geometry_msgs::Pose poseMsg(const Eigen::Isometry3d& pose);
geometry_msgs::Pose poseMsg(const Pose2& pose, double z = 0.0);

// The committed path as nav_msgs/Path: every sample's pose, stamped with the header's stamp.
nav_msgs::Path pathMsg(const Path& path, const std::string& frame_id, double stamp_s);

// The belief's fused cost as an OccupancyGrid: c_total in [0, c_high) scaled to 0..99, lethal
// cells 100, unknown (no c_total, NaN) -1; the grid's origin and resolution, row-major from
// the grid's origin corner (as OccupancyGrid is).
nav_msgs::OccupancyGrid costGridMsg(const TerrainMap& belief, double c_high,
                                    const std::string& frame_id, double stamp_s);

}  // namespace tp::ros1
