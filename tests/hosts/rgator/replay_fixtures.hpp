#pragma once

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <filesystem>
#include <string>
#include <vector>

#include "replay.hpp"
#include "test_support.hpp"
#include "tp/config/pipeline_config.hpp"
#include "tp/plugins/plugin_registry.hpp"

namespace tp::test {

// A 30 m x 16 m world of loam, the Jackal and the paper's hybrid, with iteration budgets and
// generous clocks so that a run is the same on a loaded machine (the simulator tests' world).
// `flat`: a level world (amplitude 0), on which a ring of points at z = 0 is the truth.
std::string worldConfig(const std::string& extra = "", bool flat = false);

// A config loaded as `tplan replay` loads it: the simulator's sections, replay: and ros:.
struct Loaded {
  TempDir dir;
  PluginRegistry registry;
  PipelineConfig config;
  explicit Loaded(const std::string& text);
};

// A flat ring of ground points around a sensor `height` m above flat ground at z = 0, in the
// sensor frame (level sensor): `rings` circles from 1 m out to `range` m.
pcl::PointCloud<pcl::PointXYZ> groundRing(double height, double range, int rings = 8,
                                          int per_ring = 90);

// A manifest log of a vehicle driving +x at `speed` m/s from (x0, y0): poses at 10 Hz over
// [0, duration], a cloud (groundRing) at each stamp of `cloud_stamps`, written as binary PCD.
struct ManifestLog {
  std::filesystem::path manifest;
  std::vector<std::filesystem::path> clouds;
};
ManifestLog writeDrivingLog(const std::filesystem::path& dir, double duration,
                            const std::vector<double>& cloud_stamps, double speed = 0.5,
                            double x0 = 3.0, double y0 = 8.0, const std::string& extra_yaml = "");

// The config's map as the true world with a boulder the prior does not show: 0.8 m around
// (16, 8), 1.2 m tall, on the small scenario's straight line beyond a LiDAR's 8 m at the start.
TerrainMap truthWithBoulder(const PipelineConfig& config);

// The R-Gator on a DEM prior (`map_options`: the files map's options after its elevation),
// slope cost only, lattice, octree and ground model at the prior's `resolution_m`, 20 Hz
// ticks; `extra` adds sections.
std::string demReplayConfig(const std::filesystem::path& elevation, const std::string& map_options,
                            double resolution_m, int max_iterations, const std::string& extra = "");

// A manifest's pose CSV of a vehicle standing at `at` (x, y, ground z; level) at 10 Hz over
// [0, duration].
void writeStandingPoses(const std::filesystem::path& csv, const Eigen::Vector3d& at,
                        double duration);

// A file of ../shared/data/lidar (PROVENANCE.md there).
std::filesystem::path lidarData(const std::string& name);
#define REQUIRE_SHARED_DATA(file) \
  if (!std::filesystem::exists(file)) GTEST_SKIP() << file << " is absent (../shared/data)"

// Stamps from `from` to `to` (inclusive) every `step`.
std::vector<double> stamps(double from, double to, double step);

}  // namespace tp::test
