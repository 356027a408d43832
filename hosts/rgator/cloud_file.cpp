#include "cloud_file.hpp"

#include <pcl/PCLPointCloud2.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstring>
#include <string>

#include "las_file.hpp"
#include "sensor_log.hpp"
#include "tp/diagnostics.hpp"

namespace tp::rgator {

namespace {

std::string lowerExtension(const std::filesystem::path& file) {
  std::string ext = file.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return std::tolower(c); });
  return ext;
}

const pcl::PCLPointField& coordinate(const pcl::PCLPointCloud2& blob, const char* name,
                                     const std::string& file) {
  // PDAL writes X, Y, Z: the case of a coordinate's name is no part of its meaning.
  for (const pcl::PCLPointField& f : blob.fields)
    if (f.name.size() == 1 && std::tolower(f.name[0]) == name[0] && f.count == 1 &&
        (f.datatype == pcl::PCLPointField::FLOAT32 || f.datatype == pcl::PCLPointField::FLOAT64))
      return f;
  throw InputError(file + ": the cloud has no float32 or float64 field '" + name + "'");
}

double readCoordinate(const std::uint8_t* point, const pcl::PCLPointField& f) {
  if (f.datatype == pcl::PCLPointField::FLOAT32) {
    float v;
    std::memcpy(&v, point + f.offset, sizeof v);
    return v;
  }
  double v;
  std::memcpy(&v, point + f.offset, sizeof v);
  return v;
}

}  // namespace

std::size_t dropNonFinite(pcl::PointCloud<pcl::PointXYZ>& cloud) {
  const std::size_t before = cloud.size();
  const auto finite = [](const pcl::PointXYZ& p) {
    return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z);
  };
  if (std::all_of(cloud.begin(), cloud.end(), finite)) return 0;
  pcl::PointCloud<pcl::PointXYZ> kept;
  kept.reserve(before);
  for (const pcl::PointXYZ& p : cloud)
    if (finite(p)) kept.push_back(p);
  kept.sensor_origin_ = cloud.sensor_origin_;
  kept.sensor_orientation_ = cloud.sensor_orientation_;
  cloud = std::move(kept);  // push_back() made it width N, height 1, dense
  return before - cloud.size();
}

CloudFile readCloudFile(const std::filesystem::path& file, const Eigen::Isometry3d& to_frame) {
  const std::string name = file.string();
  const std::string ext = lowerExtension(file);
  if (ext == ".las" || ext == ".laz") return readLasFile(file, to_frame);
  if (ext != ".pcd")
    throw InputError(name + ": unknown cloud format '" + ext + "' (PCD and LAS files are read)");
  const pcl::PCLPointCloud2 blob = perception::readPcdBlob(name);
  const pcl::PCLPointField& fx = coordinate(blob, "x", name);
  const pcl::PCLPointField& fy = coordinate(blob, "y", name);
  const pcl::PCLPointField& fz = coordinate(blob, "z", name);
  CloudFile out;
  out.points_read = std::size_t(blob.width) * blob.height;  // readPcdBlob: data holds them all
  out.cloud.reserve(out.points_read);
  for (std::size_t i = 0; i < out.points_read; ++i) {
    const std::uint8_t* p = blob.data.data() + i * blob.point_step;
    const Eigen::Vector3d v =
        to_frame *
        Eigen::Vector3d(readCoordinate(p, fx), readCoordinate(p, fy), readCoordinate(p, fz));
    out.cloud.push_back({float(v.x()), float(v.y()), float(v.z())});
  }
  out.non_finite = dropNonFinite(out.cloud);
  return out;
}

}  // namespace tp::rgator
