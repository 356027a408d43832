#pragma once

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <Eigen/Geometry>

#include <cstddef>
#include <filesystem>
#include <string>

namespace tp::rgator {

// A cloud read from a file of another source, as the mapping takes it: x, y, z only, every
// point finite.
struct CloudFile {
  pcl::PointCloud<pcl::PointXYZ> cloud;
  std::size_t points_read = 0;  // as the file holds them
  std::size_t non_finite = 0;   // NaN or infinite points, dropped (never fed to the mapping)
  std::string units;            // LAS: how the coordinates became metres (e.g. "EPSG:2949")
};

// Reads a cloud file by its extension: PCD (ASCII, binary or binary_compressed; x, y, z as
// float32 or float64, any other fields ignored) through PCL, or LAS (las_file.hpp). Each point
// goes through `to_frame` in double precision before it is stored as float (world
// coordinates of an airborne cloud are far from 0). A corrupt or truncated file, or one
// without x, y, z, is an InputError naming the file.
CloudFile readCloudFile(const std::filesystem::path& file,
                        const Eigen::Isometry3d& to_frame = Eigen::Isometry3d::Identity());

// Drops the points with a NaN or infinite coordinate, keeping the others' order; returns how
// many were dropped. The cloud becomes unorganised (height 1) when any is.
std::size_t dropNonFinite(pcl::PointCloud<pcl::PointXYZ>& cloud);

}  // namespace tp::rgator
