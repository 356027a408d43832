#include "sensor_log.hpp"

#include <pcl/PCLPointCloud2.h>
#include <pcl/common/io.h>
#include <pcl/conversions.h>
#include <pcl/io/pcd_io.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <stdexcept>

#include "csv_rows.hpp"
#include "pcd_header.hpp"
#include "tp/diagnostics.hpp"
#include "tp/io/native_map_io.hpp"

namespace tp::perception {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

constexpr const char* kFormat = "terrainplanner-sensor-log";
constexpr int kVersion = 1;
constexpr const char* kManifest = "manifest.json";
const std::string kScansHeader =
    "index,stamp_s,file,tx,ty,tz,r00,r01,r02,r10,r11,r12,r20,r21,r22,points";
const std::string kPosesHeader = "stamp_s,x,y,yaw,z,pitch,roll,speed_mps";
const std::string kSoilHeader = "stamp_s,ix,iy,label";
const std::string kSightingsHeader = "stamp_s,rows";
constexpr const char* kSightings = "soil_sightings.csv";
constexpr const char* kPrior = "prior.tpmap";

// %.17g: enough digits for every double to read back bit-identical.
std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

// "out/run/" -> "out/run", so that the sibling partial directory is not created inside it.
fs::path normalizedDir(const fs::path& dir) {
  if (dir.empty()) throw InputError("sensor log: empty directory name");
  fs::path d = dir.lexically_normal();
  if (!d.has_filename() && d.has_parent_path()) d = d.parent_path();
  return d;
}

std::ofstream openCsv(const fs::path& file, const std::string& header) {
  std::ofstream out(file, std::ios::binary);
  if (!out) throw InputError(file.string() + ": cannot create file");
  out << header << '\n';
  return out;
}

void closeChecked(std::ofstream& out, const fs::path& file) {
  out.close();
  if (!out) throw InputError(file.string() + ": write failed (disk full?)");
}

// Version 1 fixes every file name, so a log cannot point outside its directory.
std::string cloudName(std::size_t scan) {
  char name[32];
  std::snprintf(name, sizeof name, "clouds/%06zu.pcd", scan);
  return name;
}

json gridToJson(const GridGeometry& g) {
  return {{"origin", {g.origin().x(), g.origin().y()}},
          {"resolution", g.resolution()},
          {"nx", g.nx()},
          {"ny", g.ny()}};
}

GridGeometry gridFromJson(const json& j) {
  const json& o = j.at("origin");
  return GridGeometry({o.at(0).get<double>(), o.at(1).get<double>()},
                      j.at("resolution").get<double>(), j.at("nx").get<int>(),
                      j.at("ny").get<int>());
}

}  // namespace

SensorLogWriter::SensorLogWriter(fs::path dir, json meta)
    : dir_(normalizedDir(dir)), meta_(meta.is_null() ? json::object() : std::move(meta)) {
  std::error_code ec;
  if (fs::exists(dir_, ec) && !(fs::is_directory(dir_, ec) && fs::is_empty(dir_, ec)))
    throw InputError(dir_.string() +
                     ": exists and is not an empty directory; a sensor log is never overwritten");
  partial_ = dir_;
  partial_ += ".partial-" + std::to_string(::getpid());
  try {
    fs::remove_all(partial_);  // left by a killed run that had our pid
    fs::create_directories(partial_ / "clouds");
    scans_ = openCsv(partial_ / "scans.csv", kScansHeader);
    poses_ = openCsv(partial_ / "poses.csv", kPosesHeader);
    soil_ = openCsv(partial_ / "soil.csv", kSoilHeader);
    sightings_ = openCsv(partial_ / kSightings, kSightingsHeader);
  } catch (const std::exception& e) {
    fs::remove_all(partial_, ec);
    throw InputError(partial_.string() + ": cannot create the sensor log (" + e.what() + ")");
  }
}

SensorLogWriter::~SensorLogWriter() {
  if (finished_) return;
  scans_.close();
  poses_.close();
  soil_.close();
  sightings_.close();
  std::error_code ec;
  fs::remove_all(partial_, ec);
}

void SensorLogWriter::requireOpen() const {
  if (finished_ || !scans_.is_open()) throw std::logic_error("SensorLogWriter: already finished");
}

void SensorLogWriter::setSoilGrid(const GridGeometry& grid, std::vector<std::string> legend) {
  requireOpen();
  if (soil_rows_ > 0 && soil_grid_ != grid)
    throw std::logic_error("SensorLogWriter: the soil grid changed after sightings were logged");
  soil_grid_ = grid;
  legend_ = std::move(legend);
}

void SensorLogWriter::setPrior(const TerrainMap& prior) {
  requireOpen();
  writeNativeMap(prior, partial_ / kPrior);
  has_prior_ = true;
}

void SensorLogWriter::addMeta(const std::string& key, json value) {
  requireOpen();
  meta_[key] = std::move(value);
}

void SensorLogWriter::addScan(const LidarScan& scan) {
  requireOpen();
  const std::string name = cloudName(scan_count_);
  const fs::path file = partial_ / name;
  int rc = -1;
  try {
    rc = pcl::io::savePCDFileBinary(file.string(), scan.cloud);
  } catch (const std::exception& e) {
    throw InputError(file.string() + ": cannot write PCD (" + e.what() + ")");
  }
  if (rc < 0) throw InputError(file.string() + ": cannot write PCD");

  const Eigen::Vector3d t = scan.sensor_to_world.translation();
  const Eigen::Matrix3d r = scan.sensor_to_world.linear();
  scans_ << scan_count_ << ',' << num(scan.stamp_s) << ',' << name;
  for (int i = 0; i < 3; ++i) scans_ << ',' << num(t[i]);
  for (int row = 0; row < 3; ++row)
    for (int col = 0; col < 3; ++col) scans_ << ',' << num(r(row, col));
  scans_ << ',' << scan.cloud.size() << '\n';
  ++scan_count_;
}

void SensorLogWriter::addPose(double stamp_s, double x, double y, double yaw, double z,
                              double pitch, double roll, double speed_mps) {
  requireOpen();
  poses_ << num(stamp_s) << ',' << num(x) << ',' << num(y) << ',' << num(yaw) << ',' << num(z)
         << ',' << num(pitch) << ',' << num(roll) << ',' << num(speed_mps) << '\n';
  ++pose_count_;
}

void SensorLogWriter::addSoilSighting(
    double stamp_s, const std::vector<std::pair<CellIndex, std::int32_t>>& labels) {
  requireOpen();
  if (!soil_grid_) throw std::logic_error("SensorLogWriter: setSoilGrid() before soil sightings");
  for (const auto& [cell, label] : labels) {
    if (!soil_grid_->contains(cell) || label < 0 || std::size_t(label) >= legend_.size())
      throw std::invalid_argument("SensorLogWriter: soil sighting off the grid or the legend");
  }
  const std::string stamp = num(stamp_s);
  for (const auto& [cell, label] : labels)
    soil_ << stamp << ',' << cell.ix << ',' << cell.iy << ',' << label << '\n';
  soil_rows_ += labels.size();
  if (labels.empty()) return;
  sightings_ << stamp << ',' << labels.size() << '\n';
  ++sighting_count_;
}

void SensorLogWriter::finish() {
  requireOpen();
  closeChecked(scans_, partial_ / "scans.csv");
  closeChecked(poses_, partial_ / "poses.csv");
  closeChecked(soil_, partial_ / "soil.csv");
  closeChecked(sightings_, partial_ / kSightings);

  const json manifest = {
      {"format", kFormat},
      {"version", kVersion},
      {"units", {{"length", "m"}, {"angle", "rad"}, {"time", "s"}, {"speed", "m/s"}}},
      {"frames", {{"world", "ENU"}, {"clouds", "sensor"}, {"scan_pose", "sensor_to_world"}}},
      {"scans",
       {{"file", "scans.csv"},
        {"count", scan_count_},
        {"cloud_dir", "clouds"},
        {"pcd_encoding", "binary"}}},
      {"poses", {{"file", "poses.csv"}, {"count", pose_count_}}},
      {"soil",
       {{"file", "soil.csv"},
        {"rows", soil_rows_},
        {"grid", soil_grid_ ? gridToJson(*soil_grid_) : json(nullptr)},
        {"legend", legend_},
        {"sightings", {{"file", kSightings}, {"count", sighting_count_}}}}},
      {"prior", has_prior_ ? json{{"file", kPrior}, {"format", "tpmap"}} : json(nullptr)},
      {"meta", meta_}};
  std::ofstream out(partial_ / kManifest, std::ios::binary);
  out << manifest.dump(2) << '\n';
  closeChecked(out, partial_ / kManifest);

  std::error_code ec;
  fs::rename(partial_, dir_, ec);  // replaces an empty `dir`, fails on a non-empty one
  if (ec)
    throw InputError(dir_.string() + ": cannot move the sensor log into place (" + ec.message() +
                     ")");
  finished_ = true;
}

SensorLogReader::SensorLogReader(fs::path dir) : dir_(normalizedDir(dir)) {
  readManifest();
  readScans();
  readPoses();
  readSoil();
  readSightings();
  if (manifest_.contains("prior") && !manifest_.at("prior").is_null()) {
    prior_file_ = dir_ / kPrior;
    if (!fs::is_regular_file(*prior_file_))
      throw InputError((dir_ / kManifest).string() + ": prior: " + prior_file_->string() +
                       " is missing");
  }
}

void SensorLogReader::readManifest() {
  const fs::path file = dir_ / kManifest;
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError(file.string() + ": missing or unreadable (not a sensor log?)");
  try {
    manifest_ = json::parse(in);
    if (manifest_.at("format") != kFormat)
      throw std::runtime_error(std::string("format is not '") + kFormat + "'");
    if (manifest_.at("version") != kVersion)
      throw std::runtime_error("version " + manifest_.at("version").dump() +
                               " is not supported (this reader reads version 1)");
    const json& soil = manifest_.at("soil");
    if (!soil.at("grid").is_null()) soil_grid_ = gridFromJson(soil.at("grid"));
    legend_ = soil.at("legend").get<std::vector<std::string>>();
    if (!manifest_.at("meta").is_object()) throw std::runtime_error("meta is not an object");
  } catch (const std::exception& e) {  // json's, GridGeometry's and the checks above
    throw InputError(file.string() + ": " + e.what());
  }
}

namespace {
// Reads `name`.csv row by row and checks that it has as many rows as the manifest promises.
void readSection(const json& manifest, const fs::path& dir, const char* name, const char* count_key,
                 const std::string& header, const std::function<void(const CsvRow&)>& row,
                 const char* file_name = nullptr) {
  const std::string where = (dir / kManifest).string() + ": " + name + "." + count_key;
  const fs::path file = dir / (file_name ? std::string(file_name) : std::string(name) + ".csv");
  std::size_t promised = 0;
  try {
    promised = manifest.at(name).at(count_key).get<std::size_t>();
  } catch (const std::exception& e) {
    throw InputError(where + ": " + e.what());
  }
  const std::size_t rows = readCsv(file, header, row);
  if (promised != rows)
    throw InputError(where + " is " + std::to_string(promised) + " but " + file.string() + " has " +
                     std::to_string(rows) + " rows");
}
}  // namespace

void SensorLogReader::readScans() {
  readSection(manifest_, dir_, "scans", "count", kScansHeader, [&](const CsvRow& row) {
    if (row.get<std::size_t>(0) != scans_.size())
      row.fail("index " + std::string(row.text(0)) + ", expected " + std::to_string(scans_.size()));
    if (row.text(2) != cloudName(scans_.size()))
      row.fail("file '" + std::string(row.text(2)) + "', expected " + cloudName(scans_.size()));
    ScanEntry e{row.real(1), cloudName(scans_.size()), Eigen::Isometry3d::Identity(), 0};
    if (!fs::is_regular_file(dir_ / e.file))
      row.fail((dir_ / e.file).string() + ": missing PCD file");
    for (int i = 0; i < 3; ++i) e.sensor_to_world.translation()[i] = row.real(3 + i);
    Eigen::Matrix3d r;
    for (int i = 0; i < 9; ++i) r(i / 3, i % 3) = row.real(6 + i);
    if (!((r.transpose() * r - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff() < 1e-9))
      row.fail("the rotation is not orthonormal");
    e.sensor_to_world.linear() = r;
    e.points = row.get<std::size_t>(15);
    scans_.push_back(std::move(e));
  });
}

void SensorLogReader::readPoses() {
  readSection(manifest_, dir_, "poses", "count", kPosesHeader, [&](const CsvRow& row) {
    poses_.push_back({row.real(0), row.real(1), row.real(2), row.real(3), row.real(4), row.real(5),
                      row.real(6), row.real(7)});
  });
}

void SensorLogReader::readSoil() {
  readSection(manifest_, dir_, "soil", "rows", kSoilHeader, [&](const CsvRow& row) {
    if (!soil_grid_) row.fail("soil rows but the manifest has no soil grid");
    const double stamp = row.real(0);
    const CellIndex cell{row.get<int>(1), row.get<int>(2)};
    const std::int32_t label = row.get<std::int32_t>(3);
    if (!soil_grid_->contains(cell))
      row.fail("cell (" + std::to_string(cell.ix) + ", " + std::to_string(cell.iy) +
               ") is off the soil grid");
    if (label < 0 || std::size_t(label) >= legend_.size())
      row.fail("label " + std::to_string(label) + " is not in the legend (" +
               std::to_string(legend_.size()) + " labels)");
    // Bit equality on purpose: one sighting's rows carry the very same printed stamp.
    if (soil_.empty() || soil_.back().stamp_s != stamp) soil_.push_back({stamp, {}});
    soil_.back().labels.emplace_back(cell, label);
    soil_row_stamps_.push_back(stamp);
    soil_rows_list_.emplace_back(cell, label);
  });
  soil_rows_ = soil_rows_list_.size();
}

void SensorLogReader::readSightings() {
  const json& soil = manifest_.at("soil");
  if (!soil.contains("sightings")) return;  // an older log: soil() is all there is
  if (soil.at("sightings").value("file", "") != kSightings)
    throw InputError((dir_ / kManifest).string() + ": soil.sightings.file is not " + kSightings);
  std::size_t next = 0;
  readSection(
      soil, dir_, "sightings", "count", kSightingsHeader,
      [&](const CsvRow& row) {
        const double stamp = row.real(0);
        const std::size_t rows = row.get<std::size_t>(1);
        if (rows == 0 || rows > soil_rows_ - next)
          row.fail("rows " + std::to_string(rows) + ": soil.csv has " +
                   std::to_string(soil_rows_ - next) + " rows left");
        SoilSighting s{stamp, {}};
        for (std::size_t i = next; i < next + rows; ++i) {
          if (soil_row_stamps_[i] != stamp)  // bit equality: both printed from the same double
            row.fail("soil.csv row " + std::to_string(i + 2) + " has another stamp");
          s.labels.push_back(soil_rows_list_[i]);
        }
        next += rows;
        sightings_.push_back(std::move(s));
      },
      kSightings);
  has_sightings_ = true;
  if (next != soil_rows_)
    throw InputError((dir_ / kSightings).string() + ": covers " + std::to_string(next) +
                     " of soil.csv's " + std::to_string(soil_rows_) + " rows");
}

namespace {

// What PCL read must be what the vetted header says: one layout for every reader of the blob.
void checkPclAgrees(const pcl::PCLPointCloud2& blob, const PcdHeader& h, const std::string& file) {
  bool same = blob.fields.size() == h.fields.size() && blob.point_step == h.point_step &&
              std::uint64_t(blob.width) * blob.height == h.points &&
              blob.data.size() == h.points * h.point_step;
  for (std::size_t i = 0; same && i < h.fields.size(); ++i)
    same = blob.fields[i].offset == h.fields[i].offset &&
           blob.fields[i].count == h.fields[i].count &&
           unsigned(pcl::getFieldSize(blob.fields[i].datatype)) == h.fields[i].size;
  if (!same)
    throw InputError(file + ": corrupt PCD file (PCL read another layout than its header gives)");
}

}  // namespace

// pcl::PCDReader of PCL 1.13 trusts the header (pcd_header.hpp), so no byte reaches it unvetted.
pcl::PCLPointCloud2 readPcdBlob(const std::string& file, Eigen::Vector4f* sensor_origin,
                                Eigen::Quaternionf* sensor_orientation) {
  const PcdHeader header = readPcdHeader(file);
  pcl::PCDReader reader;
  pcl::PCLPointCloud2 blob;
  Eigen::Vector4f origin;
  Eigen::Quaternionf orientation;
  int pcd_version = 0;
  try {
    if (reader.read(file, blob, origin, orientation, pcd_version) < 0)
      throw InputError(file + ": corrupt or truncated PCD file");
  } catch (const InputError&) {
    throw;
  } catch (const std::exception& e) {  // pcl::IOException, std::out_of_range from the parser
    throw InputError(file + ": corrupt PCD file (" + e.what() + ")");
  }
  checkPclAgrees(blob, header, file);
  if (sensor_origin) *sensor_origin = origin;
  if (sensor_orientation) *sensor_orientation = orientation;
  return blob;
}

namespace {
void loadCloud(const std::string& file, pcl::PointCloud<pcl::PointXYZ>& cloud) {
  const pcl::PCLPointCloud2 blob =
      readPcdBlob(file, &cloud.sensor_origin_, &cloud.sensor_orientation_);
  for (const std::string name : {"x", "y", "z"})
    if (std::none_of(blob.fields.begin(), blob.fields.end(), [&](const pcl::PCLPointField& f) {
          return f.name == name && f.datatype == pcl::PCLPointField::FLOAT32;
        }))
      throw InputError(file + ": corrupt PCD file (its header lacks the float field '" + name +
                       "')");
  // fromPCLPointCloud2 of PCL 1.13 takes &cloud[0] of an empty cloud (undefined behaviour).
  if (blob.width * blob.height == 0)
    cloud.clear();
  else
    pcl::fromPCLPointCloud2(blob, cloud);
}
}  // namespace

LidarScan SensorLogReader::scan(std::size_t i) const {
  const ScanEntry& e = scans_.at(i);
  const std::string file = (dir_ / e.file).string();
  LidarScan scan;
  scan.stamp_s = e.stamp_s;
  scan.sensor_to_world = e.sensor_to_world;
  loadCloud(file, scan.cloud);
  if (scan.cloud.size() != e.points)
    throw InputError(file + ": holds " + std::to_string(scan.cloud.size()) +
                     " points, scans.csv says " + std::to_string(e.points));
  return scan;
}

}  // namespace tp::perception
