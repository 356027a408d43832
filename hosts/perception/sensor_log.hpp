#pragma once

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <pcl/PCLPointCloud2.h>

#include "lidar_scan.hpp"
#include "tp/map/cell_region.hpp"
#include "tp/map/grid_geometry.hpp"
#include "tp/map/terrain_map.hpp"

namespace tp::perception {

// Reads a PCD file whole (any fields, any encoding) after vetting its header; a corrupt or
// truncated file, or one PCL cannot parse, is an InputError naming the file. The header's
// VIEWPOINT goes into the optional outputs.
pcl::PCLPointCloud2 readPcdBlob(const std::string& file, Eigen::Vector4f* sensor_origin = nullptr,
                                Eigen::Quaternionf* sensor_orientation = nullptr);

// The on-disk sensor log (`tplan run --record DIR`): what a host fed the mapping, so that the
// RGator host (or a test) can replay exactly the same data later. A log directory holds
//   manifest.json  format "terrainplanner-sensor-log" v1: counts, file names, soil grid and
//                  legend, units, and the host's `meta` object (config, seed, commit, ...)
//   scans.csv      index,stamp_s,file,tx,ty,tz,r00,r01,r02,r10,r11,r12,r20,r21,r22,points
//                  (sensor-to-world: translation and row-major rotation matrix, not a
//                  quaternion, so that the pose reads back bit-identical)
//   clouds/NNNNNN.pcd  scan NNNNNN's points in the sensor frame, binary PCD (uncompressed:
//                  exact floats, and a truncated file is detected from its size)
//   poses.csv      stamp_s,x,y,yaw,z,pitch,roll,speed_mps (vehicle poses, ENU, rad, m/s)
//   soil.csv       stamp_s,ix,iy,label (soil-label sightings on the soil grid's cells)
//   soil_sightings.csv  stamp_s,rows: each non-empty addSoilSighting() call, its rows being the
//                  next `rows` of soil.csv (manifest soil.sightings; added to version 1: a log
//                  without it groups soil.csv by stamp)
//   prior.tpmap    optional (manifest `prior`, null when none; added to version 1): the
//                  planner's prior as a native map (tp/io/native_map_io.hpp), so that a replay
//                  starts from the very belief the host started from
// Doubles are written with %.17g, so everything round-trips bit-exactly. Version 1 fixes all
// file names; the manifest lists them for people and other tools. The simulator adds to `meta`
// an `onboard` object: rate_hz, map_update_hz, initial_scans, start and goal [x, y, yaw],
// start_s and end_s (the first and last tick), which a replay needs to make the same calls.

// A vehicle pose as the host logged it.
struct LoggedPose {
  double stamp_s = 0, x = 0, y = 0, yaw = 0, z = 0, pitch = 0, roll = 0, speed_mps = 0;
};

// Soil labels observed at one instant: (cell of the soil grid, label index into the legend).
struct SoilSighting {
  double stamp_s = 0;
  std::vector<std::pair<CellIndex, std::int32_t>> labels;
};

// Writes a log into `dir` + ".partial-<pid>" and renames it to `dir` in finish(), so that a
// failed or interrupted run leaves no half-written log: the destructor without finish()
// removes the partial directory. Missing parent directories of `dir` are created.
class SensorLogWriter {
 public:
  // Throws InputError naming `dir` when it exists and is not an empty directory.
  explicit SensorLogWriter(std::filesystem::path dir, nlohmann::json meta = {});
  ~SensorLogWriter();
  SensorLogWriter(const SensorLogWriter&) = delete;
  SensorLogWriter& operator=(const SensorLogWriter&) = delete;

  // The grid the soil sightings' cell indices refer to and the legend (legend[v] names label
  // v). Required before the first addSoilSighting(); without it the manifest's grid is null.
  void setSoilGrid(const GridGeometry& grid, std::vector<std::string> legend);

  // Writes prior.tpmap: the planner's starting map. Throws InputError when it cannot.
  void setPrior(const TerrainMap& prior);
  // Sets meta[key] (the manifest is written by finish()).
  void addMeta(const std::string& key, nlohmann::json value);

  void addScan(const LidarScan& scan);
  void addPose(double stamp_s, double x, double y, double yaw, double z, double pitch, double roll,
               double speed_mps);
  // Throws std::invalid_argument for a cell off the soil grid or a label not in the legend. The
  // reader regroups rows by stamp: an empty sighting leaves no trace, and two calls with the
  // same stamp in a row read back as one sighting.
  void addSoilSighting(double stamp_s,
                       const std::vector<std::pair<CellIndex, std::int32_t>>& labels);

  // Writes the manifest, closes the files and renames the log into place. Throws InputError
  // when a file cannot be written or `dir` appeared meanwhile; the partial log is then removed
  // by the destructor.
  void finish();

  const std::filesystem::path& dir() const { return dir_; }
  const std::filesystem::path& partialDir() const { return partial_; }

 private:
  void requireOpen() const;

  std::filesystem::path dir_;
  std::filesystem::path partial_;
  nlohmann::json meta_;
  std::optional<GridGeometry> soil_grid_;
  std::vector<std::string> legend_;
  std::ofstream scans_, poses_, soil_, sightings_;
  std::size_t scan_count_ = 0, pose_count_ = 0, soil_rows_ = 0, sighting_count_ = 0;
  bool has_prior_ = false;
  bool finished_ = false;
};

// Reads and validates a log written by SensorLogWriter. Every problem is an InputError naming
// the file (and the line, for CSV rows). Clouds are loaded on demand by scan().
class SensorLogReader {
 public:
  explicit SensorLogReader(std::filesystem::path dir);

  std::size_t scanCount() const { return scans_.size(); }
  // Loads scan i's cloud; a corrupt or truncated PCD is an InputError naming the file.
  LidarScan scan(std::size_t i) const;
  double scanStamp(std::size_t i) const { return scans_.at(i).stamp_s; }
  std::filesystem::path scanFile(std::size_t i) const { return dir_ / scans_.at(i).file; }
  const std::vector<LoggedPose>& poses() const { return poses_; }
  // Soil rows grouped into sightings: consecutive rows with the same stamp form one sighting.
  const std::vector<SoilSighting>& soil() const { return soil_; }
  // The sightings as the host made them, one per addSoilSighting() call (soil_sightings.csv);
  // for a log without that file, soil().
  const std::vector<SoilSighting>& soilSightings() const {
    return has_sightings_ ? sightings_ : soil_;
  }
  // prior.tpmap when the log carries one.
  std::optional<std::filesystem::path> priorFile() const { return prior_file_; }
  const std::optional<GridGeometry>& soilGrid() const { return soil_grid_; }
  const std::vector<std::string>& soilLegend() const { return legend_; }
  const nlohmann::json& manifest() const { return manifest_; }
  const nlohmann::json& meta() const { return manifest_.at("meta"); }

 private:
  struct ScanEntry {
    double stamp_s;
    std::filesystem::path file;  // relative to the log directory
    Eigen::Isometry3d sensor_to_world;
    std::size_t points;
  };
  void readManifest();
  void readScans();
  void readPoses();
  void readSoil();
  void readSightings();

  std::filesystem::path dir_;
  nlohmann::json manifest_;
  std::vector<ScanEntry> scans_;
  std::vector<LoggedPose> poses_;
  std::vector<SoilSighting> soil_, sightings_;
  std::vector<std::pair<CellIndex, std::int32_t>> soil_rows_list_;  // every soil.csv row
  std::vector<double> soil_row_stamps_;
  std::size_t soil_rows_ = 0;
  bool has_sightings_ = false;
  std::optional<std::filesystem::path> prior_file_;
  std::optional<GridGeometry> soil_grid_;
  std::vector<std::string> legend_;
};

}  // namespace tp::perception
