#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "lidar_scan.hpp"
#include "sensor_log.hpp"
#include "tp/geometry/pose.hpp"
#include "tp/map/terrain_map.hpp"

namespace tp::rgator {

// A cloud as it was delivered: its stamp, and the cloud itself, loaded when the replay gets
// there (a long log does not fit in memory).
struct CloudLoad {
  perception::LidarScan scan;  // sensor frame, finite points only
  std::size_t non_finite = 0;  // points dropped for a NaN or infinite coordinate
};

// Soil labels for the belief's cells, at a stamp.
using SoilLabels = std::vector<std::pair<CellIndex, std::int32_t>>;

// What a replay reads from a log, whatever its format (the native log of `tplan run --record`,
// or a YAML manifest of files from another source): the stamped inputs in stamp order, and
// what the log says about the run. Loading is lazy and throws InputError naming the file.
struct ReplayLog {
  std::string format;  // "native" or "manifest"
  std::filesystem::path path;

  struct Stamped {
    double stamp_s = 0;
    std::string name;  // the file (and row) it comes from, for messages
  };
  std::vector<Stamped> clouds, soil;  // each in stamp order
  std::function<CloudLoad(std::size_t)> load_cloud;
  // Sighting i on `belief`'s cells and legend (labels the belief lacks are an InputError).
  std::function<SoilLabels(std::size_t, const TerrainMap& belief)> load_soil;
  std::vector<perception::LoggedPose> poses;  // stamp order
  std::string poses_name;                     // the file, for messages
  // Entries forgotten from the front of clouds and poses (a node that runs for hours keeps a
  // window, ros.keep_s). Indices count from the first entry ever: entry i of clouds is
  // clouds[i - clouds_forgotten], and load_cloud takes i.
  std::size_t clouds_forgotten = 0, poses_forgotten = 0;

  std::optional<std::filesystem::path> prior_file;  // a native map the log carries
  std::optional<Pose2> start, goal;
  // Goals given during the run (a ROS goal topic), in stamp order: each replaces the goal at the
  // first tick stamped at or after it, and the planner seeds to it from where the vehicle is.
  struct StampedGoal {
    double stamp_s = 0;
    Pose2 goal;
  };
  std::vector<StampedGoal> later_goals;
  std::optional<double> start_s, end_s;  // the first and the last tick, log time
  // The simulator's loop rates a native log records, for a check against the replay's.
  std::optional<double> rate_hz, map_update_hz;
};

// Reads a log directory written by SensorLogWriter (`tplan run --record DIR`).
ReplayLog readNativeLog(const std::filesystem::path& dir);

// Maps cell labels from the grid and legend they were observed on onto `belief`'s: the same
// grid is taken as it is, another through each cell's centre (cells off the belief are
// dropped); labels by name. Throws InputError naming `where` for a name the belief's legend
// lacks or a belief without a soil_label layer.
SoilLabels toBelief(const SoilLabels& seen, const GridGeometry& grid,
                    const std::vector<std::string>& legend, const TerrainMap& belief,
                    const std::string& where);

}  // namespace tp::rgator
