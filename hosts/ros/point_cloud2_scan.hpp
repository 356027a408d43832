#pragma once

#include <string>

#include <sensor_msgs/PointCloud2.h>

#include "replay_log.hpp"

namespace tp::ros1 {

// The x, y and z of a PointCloud2 (FLOAT32 or FLOAT64 fields, count 1, little-endian; other
// fields ignored), as a cloud in its own frame with the stamp left to the caller. The message
// is checked against itself before a byte is read: the fields lie inside point_step, a row
// inside row_step, the rows inside data, at most 10^8 points. Points with a NaN or infinite
// coordinate are dropped and counted. Throws InputError naming `where` otherwise.
rgator::CloudLoad cloudFromPointCloud2(const sensor_msgs::PointCloud2& msg,
                                       const std::string& where);

// A PointCloud2 of x, y, z FLOAT32 fields, dense, one row: how the bag export writes clouds.
sensor_msgs::PointCloud2 pointCloud2From(const pcl::PointCloud<pcl::PointXYZ>& cloud);

}  // namespace tp::ros1
