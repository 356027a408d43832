#pragma once

// A small sensor log written by the project's own SensorLogWriter: the fuzzers of the log's
// files start from it and replace one file with their input.
#include <filesystem>

#include "fuzz_support.hpp"
#include "sensor_log.hpp"

namespace tp::fuzz {

inline std::filesystem::path writeTemplateLog() {
  const auto dir = scratchDir() / "template_log";
  std::filesystem::remove_all(dir);
  perception::SensorLogWriter w(dir, {{"host", "fuzz"}});
  w.setSoilGrid(GridGeometry({0.0, 0.0}, 0.5, 8, 8), {"gravel", "sand"});
  for (int s = 0; s < 2; ++s) {
    perception::LidarScan scan;
    scan.stamp_s = 0.1 * s;
    scan.sensor_to_world.translation() = Eigen::Vector3d(1.0 + s, 2.0, 0.5);
    for (int i = 0; i < 5 + s; ++i) scan.cloud.push_back(pcl::PointXYZ(0.1f * i, 1.0f, -0.5f));
    w.addScan(scan);
    w.addPose(0.1 * s, 1.0 + s, 2.0, 0.3, 0.0, 0.01, -0.02, 1.0);
    w.addSoilSighting(0.1 * s, {{CellIndex{s, 3}, s}, {CellIndex{4, 4}, 0}});
  }
  w.finish();
  return dir;
}

// A fresh copy of the template log in `dir`.
inline void copyTemplateLog(const std::filesystem::path& from, const std::filesystem::path& dir) {
  std::filesystem::remove_all(dir);
  std::filesystem::copy(from, dir, std::filesystem::copy_options::recursive);
}

}  // namespace tp::fuzz
