#pragma once

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <cstddef>
#include <filesystem>

namespace tp::rgator {

// A cloud read from a file of another source, as the mapping takes it: x, y, z only, every
// point finite.
struct CloudFile {
  pcl::PointCloud<pcl::PointXYZ> cloud;
  std::size_t points_read = 0;  // as the file holds them
  std::size_t non_finite = 0;   // NaN or infinite points, dropped (never fed to the mapping)
};

// Reads a PCD file (ASCII, binary or binary_compressed; x, y, z as float32 or float64, any
// other fields ignored) through PCL. A corrupt or truncated file, or one without x, y, z, is an
// InputError naming the file. LAS/LAZ files are an InputError too: no LAS library is packaged
// for Debian 12 (README.md: convert them to PCD).
CloudFile readCloudFile(const std::filesystem::path& file);

// Drops the points with a NaN or infinite coordinate, keeping the others' order; returns how
// many were dropped. The cloud becomes unorganised (height 1) when any is.
std::size_t dropNonFinite(pcl::PointCloud<pcl::PointXYZ>& cloud);

}  // namespace tp::rgator
