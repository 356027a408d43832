#include "replay_manifest.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <memory>

#include "cloud_file.hpp"
#include "csv_rows.hpp"
#include "pose_interpolation.hpp"
#include "tp/diagnostics.hpp"
#include "tp/io/label_raster_io.hpp"

namespace tp::rgator {

namespace fs = std::filesystem;

namespace {

constexpr const char* kFormat = "terrainplanner-replay-manifest";
const std::string kPosesHeader = "t,x,y,z,roll,pitch,yaw";

// "FILE:LINE:COLUMN: " of a node.
std::string at(const fs::path& file, const YAML::Node& n) {
  const YAML::Mark m = n.IsDefined() ? n.Mark() : YAML::Mark::null_mark();
  if (m.is_null()) return file.string() + ": ";
  return file.string() + ":" + std::to_string(m.line + 1) + ":" + std::to_string(m.column + 1) +
         ": ";
}

std::vector<double> numbers(const fs::path& file, const YAML::Node& n, std::size_t size,
                            const char* what) {
  std::vector<double> v;
  try {
    v = n.as<std::vector<double>>();
  } catch (const YAML::Exception&) {
    throw InputError(at(file, n) + what + " must be a list of numbers");
  }
  if (v.size() != size)
    throw InputError(at(file, n) + what + " must have " + std::to_string(size) + " numbers");
  for (double x : v)
    if (!std::isfinite(x)) throw InputError(at(file, n) + what + " must be finite");
  return v;
}

double number(const fs::path& file, const YAML::Node& n, const char* what) {
  if (!n || !n.IsScalar()) throw InputError(at(file, n) + what + " must be a number");
  double v = 0;
  try {
    v = n.as<double>();
  } catch (const YAML::Exception&) {
    throw InputError(at(file, n) + what + " must be a number");
  }
  if (!std::isfinite(v)) throw InputError(at(file, n) + what + " must be finite");
  return v;
}

std::string text(const fs::path& file, const YAML::Node& n, const char* what) {
  if (!n || !n.IsScalar()) throw InputError(at(file, n) + what + " must be a string");
  return n.as<std::string>();
}

std::vector<perception::LoggedPose> readPoses(const fs::path& file) {
  std::vector<perception::LoggedPose> poses;
  perception::readCsv(file, kPosesHeader, [&](const perception::CsvRow& row) {
    perception::LoggedPose p;
    p.stamp_s = row.real(0);
    p.x = row.real(1), p.y = row.real(2), p.z = row.real(3);
    p.roll = row.real(4), p.pitch = row.real(5), p.yaw = row.real(6);
    for (double v : {p.stamp_s, p.x, p.y, p.z, p.roll, p.pitch, p.yaw})
      if (!std::isfinite(v)) row.fail("a value is not finite");
    if (!poses.empty() && !(p.stamp_s > poses.back().stamp_s))
      row.fail("stamp " + std::string(row.text(0)) + " does not increase");
    poses.push_back(p);
  });
  return poses;
}

struct CloudSpec {
  double t;
  fs::path file;
  bool world_frame;
  Eigen::Isometry3d sensor_to_world;
};

Eigen::Isometry3d extrinsicOf(const fs::path& file, const YAML::Node& n) {
  if (!n) return Eigen::Isometry3d::Identity();
  const std::vector<double> xyz =
      n["xyz"] ? numbers(file, n["xyz"], 3, "xyz") : std::vector<double>{0, 0, 0};
  const std::vector<double> rpy =
      n["rpy"] ? numbers(file, n["rpy"], 3, "rpy") : std::vector<double>{0, 0, 0};
  return isometryFromXyzRpy(xyz[0], xyz[1], xyz[2], rpy[0], rpy[1], rpy[2]);
}

CloudSpec cloudSpec(const fs::path& manifest, const YAML::Node& n,
                    const std::vector<perception::LoggedPose>& poses,
                    const Eigen::Isometry3d& extrinsic) {
  if (!n.IsMap()) throw InputError(at(manifest, n) + "a cloud must be a mapping {t:, file:}");
  CloudSpec c;
  c.t = number(manifest, n["t"], "t");
  c.file = manifest.parent_path() / text(manifest, n["file"], "file");
  const std::string frame = n["frame"] ? text(manifest, n["frame"], "frame") : "sensor";
  if (frame != "sensor" && frame != "world")
    throw InputError(at(manifest, n["frame"]) + "frame must be sensor or world");
  c.world_frame = frame == "world";
  if (n["pose"]) {
    const std::vector<double> p = numbers(manifest, n["pose"], 6, "pose");
    c.sensor_to_world = isometryFromXyzRpy(p[0], p[1], p[2], p[3], p[4], p[5]);
  } else if (const auto v = vehicleAt(poses, c.t)) {
    c.sensor_to_world = *v * extrinsic;
  } else {
    throw InputError(at(manifest, n) + "cloud " + c.file.string() + " at t = " +
                     std::to_string(c.t) + " s has no pose: give pose: or cover it by the poses");
  }
  return c;
}

CloudLoad loadCloud(const CloudSpec& c) {
  // A world-frame file's points move into the sensor frame before they become float.
  CloudFile f = readCloudFile(
      c.file, c.world_frame ? c.sensor_to_world.inverse() : Eigen::Isometry3d::Identity());
  CloudLoad out;
  out.non_finite = f.non_finite;
  out.scan.stamp_s = c.t;
  out.scan.sensor_to_world = c.sensor_to_world;
  out.scan.cloud = std::move(f.cloud);
  return out;
}

struct LabelSpec {
  double t;
  fs::path raster, legend;
};

SoilLabels loadLabels(const LabelSpec& s, const TerrainMap& belief) {
  const LabelLegend legend = readLabelLegend(s.legend);
  const LabelLayer layer = readLabelRaster(s.raster, legend, belief.geometry(), belief.crsWkt());
  SoilLabels seen;
  for (int iy = 0; iy < layer.ny(); ++iy)
    for (int ix = 0; ix < layer.nx(); ++ix)
      if (layer(ix, iy) != kUnknownLabel) seen.push_back({{ix, iy}, layer(ix, iy)});
  return toBelief(seen, belief.geometry(), legend.names, belief, s.raster.string());
}

std::optional<Pose2> pose2(const fs::path& file, const YAML::Node& n, const char* what) {
  if (!n) return std::nullopt;
  const std::vector<double> v = numbers(file, n, 3, what);
  return Pose2{v[0], v[1], v[2]};
}

template <class T>
void sortByStamp(std::vector<T>& v) {
  std::stable_sort(v.begin(), v.end(), [](const T& a, const T& b) { return a.t < b.t; });
}

}  // namespace

ReplayLog readManifestLog(const fs::path& manifest) {
  YAML::Node root;
  try {
    root = YAML::LoadFile(manifest.string());
  } catch (const YAML::BadFile&) {
    throw InputError(manifest.string() + ": missing or unreadable manifest");
  } catch (const YAML::Exception& e) {
    throw InputError(manifest.string() + ":" + std::to_string(e.mark.line + 1) + ":" +
                     std::to_string(e.mark.column + 1) + ": YAML syntax error: " + e.msg);
  }
  if (!root.IsMap() || !root["format"] || root["format"].as<std::string>("") != kFormat)
    throw InputError(manifest.string() + ": not a replay manifest (format: " + kFormat +
                     " missing)");
  if (!root["version"] || root["version"].as<int>(0) != 1)
    throw InputError(at(manifest, root["version"]) + "version must be 1");
  ReplayLog log;
  log.format = "manifest";
  log.path = manifest;
  const fs::path dir = manifest.parent_path();
  if (root["poses"]) {
    const fs::path poses = dir / text(manifest, root["poses"], "poses");
    log.poses = readPoses(poses);
    log.poses_name = poses.string();
  }
  const Eigen::Isometry3d extrinsic = extrinsicOf(manifest, root["sensor_extrinsic"]);

  std::vector<CloudSpec> clouds;
  if (root["clouds"]) {
    if (!root["clouds"].IsSequence())
      throw InputError(at(manifest, root["clouds"]) + "clouds must be a list");
    for (const YAML::Node& n : root["clouds"])
      clouds.push_back(cloudSpec(manifest, n, log.poses, extrinsic));
  }
  sortByStamp(clouds);
  for (const CloudSpec& c : clouds) log.clouds.push_back({c.t, c.file.string()});
  auto shared_clouds = std::make_shared<const std::vector<CloudSpec>>(std::move(clouds));
  log.load_cloud = [shared_clouds](std::size_t i) { return loadCloud(shared_clouds->at(i)); };

  std::vector<LabelSpec> labels;
  if (root["soil_labels"]) {
    for (const YAML::Node& n : root["soil_labels"])
      labels.push_back({number(manifest, n["t"], "t"), dir / text(manifest, n["file"], "file"),
                        dir / text(manifest, n["legend"], "legend")});
  }
  sortByStamp(labels);
  for (const LabelSpec& s : labels) log.soil.push_back({s.t, s.raster.string()});
  auto shared_labels = std::make_shared<const std::vector<LabelSpec>>(std::move(labels));
  log.load_soil = [shared_labels](std::size_t i, const TerrainMap& belief) {
    return loadLabels(shared_labels->at(i), belief);
  };

  log.start = pose2(manifest, root["start"], "start");
  log.goal = pose2(manifest, root["goal"], "goal");
  if (root["start_s"]) log.start_s = number(manifest, root["start_s"], "start_s");
  if (root["end_s"]) log.end_s = number(manifest, root["end_s"], "end_s");
  return log;
}

}  // namespace tp::rgator
