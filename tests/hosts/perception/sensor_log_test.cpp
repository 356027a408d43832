#include "sensor_log.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <bit>
#include <cmath>
#include <fstream>
#include <random>
#include <sstream>

#include "expect_input_error.hpp"
#include "test_support.hpp"
#include "tp/random/portable_draws.hpp"

namespace tp::perception {
namespace {

namespace fs = std::filesystem;
using test::expectInputError;
using test::TempDir;
using Labels = std::vector<std::pair<CellIndex, std::int32_t>>;

LidarScan randomScan(std::mt19937_64& rng, double stamp, std::size_t points) {
  LidarScan s;
  s.stamp_s = stamp;
  const Eigen::Vector3d axis =
      Eigen::Vector3d(uniformDraw(rng, -1, 1), uniformDraw(rng, -1, 1), uniformDraw(rng, -1, 1))
          .normalized();
  s.sensor_to_world = Eigen::Translation3d(uniformDraw(rng, -50, 50), uniformDraw(rng, -50, 50),
                                           uniformDraw(rng, 0, 3)) *
                      Eigen::AngleAxisd(uniformDraw(rng, -M_PI, M_PI), axis);
  for (std::size_t i = 0; i < points; ++i)
    s.cloud.push_back(pcl::PointXYZ(float(uniformDraw(rng, -30, 30)),
                                    float(uniformDraw(rng, -30, 30)),
                                    float(uniformDraw(rng, -2, 5))));
  return s;
}

const GridGeometry kSoilGrid({-10.5, 3.25}, 0.5, 40, 30);
const std::vector<std::string> kLegend = {"sand", "clay", "gravel"};

// A finished log with `scans` random scans (the first empty), poses and soil sightings.
struct RecordedLog {
  std::vector<LidarScan> scans;
  std::vector<LoggedPose> poses;
  std::vector<SoilSighting> soil;

  RecordedLog(const fs::path& dir, int scans_wanted) {
    std::mt19937_64 rng(7);
    SensorLogWriter w(dir, {{"config", "configs/default.yaml"}, {"seed", 42}});
    w.setSoilGrid(kSoilGrid, kLegend);
    for (int i = 0; i < scans_wanted; ++i) {
      scans.push_back(randomScan(rng, 0.1 * i + 1e-9, i == 0 ? 0 : 100 + 37 * i));
      w.addScan(scans.back());
    }
    // Awkward doubles on purpose: -0, subnormal, 0.1 and a value needing all 17 digits.
    poses = {{0.0, -0.0, 4.9e-324, 0.1, 1.0 / 3.0, -M_PI / 7, 1e-300, 2.5},
             {0.01, 12.345678901234567, -3.0, M_PI, 0.2, 0.0, -0.05, -1.0}};
    for (int i = 0; i < 5; ++i)
      poses.push_back({0.02 + 0.01 * i, uniformDraw(rng, -100, 100), uniformDraw(rng, -100, 100),
                       uniformDraw(rng, -M_PI, M_PI), uniformDraw(rng, -1, 1),
                       uniformDraw(rng, -0.3, 0.3), uniformDraw(rng, -0.3, 0.3),
                       uniformDraw(rng, 0, 2)});
    for (const LoggedPose& p : poses)
      w.addPose(p.stamp_s, p.x, p.y, p.yaw, p.z, p.pitch, p.roll, p.speed_mps);
    soil = {{0.1, {{{0, 0}, 0}, {{39, 29}, 2}, {{5, 7}, 1}}},
            {0.2, {{{3, 4}, 1}}},
            {0.30000000000000004, {{{3, 4}, 0}, {{10, 20}, 2}}}};
    for (const SoilSighting& s : soil) w.addSoilSighting(s.stamp_s, s.labels);
    w.finish();
  }
};

void overwrite(const fs::path& p, const std::string& text) {
  std::ofstream(p, std::ios::binary | std::ios::trunc) << text;
}

TEST(SensorLog, RoundTripIsBitIdentical) {
  TempDir tmp;
  const fs::path dir = tmp / "log";
  const RecordedLog log(dir, 4);
  EXPECT_FALSE(fs::exists(fs::path(dir.string() + ".partial-" + std::to_string(::getpid()))));

  const SensorLogReader r(dir);
  ASSERT_EQ(r.scanCount(), log.scans.size());
  for (std::size_t i = 0; i < log.scans.size(); ++i) {
    const LidarScan want = log.scans[i];
    const LidarScan got = r.scan(i);
    EXPECT_TRUE(test::sameBits(got.stamp_s, want.stamp_s)) << i;
    for (int k = 0; k < 16; ++k)
      EXPECT_TRUE(test::sameBits(got.sensor_to_world.matrix().data()[k],
                                 want.sensor_to_world.matrix().data()[k]))
          << "scan " << i << " pose entry " << k;
    ASSERT_EQ(got.cloud.size(), want.cloud.size()) << i;
    EXPECT_EQ(got.cloud.width, want.cloud.width);
    EXPECT_EQ(got.cloud.height, want.cloud.height);
    for (std::size_t p = 0; p < want.cloud.size(); ++p) {
      EXPECT_EQ(std::bit_cast<std::uint32_t>(got.cloud[p].x),
                std::bit_cast<std::uint32_t>(want.cloud[p].x));
      EXPECT_EQ(std::bit_cast<std::uint32_t>(got.cloud[p].y),
                std::bit_cast<std::uint32_t>(want.cloud[p].y));
      EXPECT_EQ(std::bit_cast<std::uint32_t>(got.cloud[p].z),
                std::bit_cast<std::uint32_t>(want.cloud[p].z));
    }
  }

  ASSERT_EQ(r.poses().size(), log.poses.size());
  for (std::size_t i = 0; i < log.poses.size(); ++i) {
    const LoggedPose &a = r.poses()[i], &b = log.poses[i];
    for (auto m : {&LoggedPose::stamp_s, &LoggedPose::x, &LoggedPose::y, &LoggedPose::yaw,
                   &LoggedPose::z, &LoggedPose::pitch, &LoggedPose::roll, &LoggedPose::speed_mps})
      EXPECT_TRUE(test::sameBits(a.*m, b.*m)) << "pose " << i << ": " << a.*m << " vs " << b.*m;
  }

  ASSERT_EQ(r.soil().size(), log.soil.size());
  for (std::size_t i = 0; i < log.soil.size(); ++i) {
    EXPECT_TRUE(test::sameBits(r.soil()[i].stamp_s, log.soil[i].stamp_s));
    EXPECT_EQ(r.soil()[i].labels, log.soil[i].labels) << "sighting " << i;
  }
  ASSERT_TRUE(r.soilGrid().has_value());
  EXPECT_EQ(*r.soilGrid(), kSoilGrid);
  EXPECT_EQ(r.soilLegend(), kLegend);

  const nlohmann::json& m = r.manifest();
  EXPECT_EQ(m.at("format"), "terrainplanner-sensor-log");
  EXPECT_EQ(m.at("version"), 1);
  EXPECT_EQ(m.at("scans").at("count"), 4);
  EXPECT_EQ(m.at("poses").at("count"), 7);
  EXPECT_EQ(m.at("soil").at("rows"), 6);
  EXPECT_EQ(r.meta().at("seed"), 42);
  EXPECT_EQ(r.meta().at("config"), "configs/default.yaml");
}

TEST(SensorLog, UnfinishedWriterLeavesNothing) {
  TempDir tmp;
  const fs::path dir = tmp / "sub" / "log";
  fs::path partial;
  {
    std::mt19937_64 rng(1);
    SensorLogWriter w(dir);
    partial = w.partialDir();
    EXPECT_EQ(partial.parent_path(), dir.parent_path());
    w.addScan(randomScan(rng, 0.0, 50));
    w.addPose(0, 1, 2, 3, 4, 5, 6, 7);
    EXPECT_TRUE(fs::exists(partial / "clouds" / "000000.pcd"));
    EXPECT_FALSE(fs::exists(dir));
  }
  EXPECT_FALSE(fs::exists(partial));
  EXPECT_FALSE(fs::exists(dir));
}

TEST(SensorLog, RefusesNonEmptyDirectoryButTakesAnEmptyOne) {
  TempDir tmp;
  tmp.write("busy/old.txt", "keep me");
  expectInputError([&] { SensorLogWriter w(tmp / "busy"); }, {(tmp / "busy").string()});
  EXPECT_EQ(test::fileText(tmp / "busy" / "old.txt"), "keep me");

  fs::create_directories(tmp / "empty");
  {
    SensorLogWriter w(tmp / "empty/");  // a trailing slash must not put the partial inside
    EXPECT_EQ(w.partialDir().parent_path(), tmp.path());
    w.finish();
  }
  EXPECT_EQ(SensorLogReader(tmp / "empty").scanCount(), 0u);
}

TEST(SensorLog, CorruptOrTruncatedPcdNamesTheFile) {
  TempDir tmp;
  const fs::path dir = tmp / "log";
  const RecordedLog log(dir, 4);
  const fs::path garbage = dir / "clouds" / "000001.pcd";
  const fs::path truncated = dir / "clouds" / "000002.pcd";
  const fs::path empty = dir / "clouds" / "000003.pcd";
  overwrite(garbage, "this is not a point cloud\n\x01\x02\x03");
  fs::resize_file(truncated, fs::file_size(truncated) / 2);
  fs::resize_file(empty, 0);  // crashes PCL 1.13's reader unless the header is vetted first

  const SensorLogReader r(dir);
  EXPECT_EQ(r.scan(0).cloud.size(), 0u);  // the untouched scans still load
  expectInputError([&] { r.scan(1); }, {garbage.string()});
  expectInputError([&] { r.scan(2); }, {truncated.string()});
  expectInputError([&] { r.scan(3); }, {empty.string()});
}

TEST(SensorLog, ManifestCountDisagreeingWithCsvIsAnError) {
  TempDir tmp;
  const fs::path dir = tmp / "log";
  const RecordedLog log(dir, 2);
  nlohmann::json m = nlohmann::json::parse(test::fileText(dir / "manifest.json"));
  m["scans"]["count"] = 3;
  overwrite(dir / "manifest.json", m.dump());
  expectInputError([&] { SensorLogReader r(dir); },
                   {(dir / "manifest.json").string(), "scans.count is 3", "has 2 rows"});
}

TEST(SensorLog, MissingManifestOrPcdIsAnError) {
  TempDir tmp;
  const fs::path dir = tmp / "log";
  const RecordedLog log(dir, 2);
  fs::remove(dir / "clouds" / "000001.pcd");
  expectInputError([&] { SensorLogReader r(dir); },
                   {(dir / "scans.csv").string() + ":3", "000001.pcd", "missing"});
  fs::remove(dir / "manifest.json");
  expectInputError([&] { SensorLogReader r(dir); }, {(dir / "manifest.json").string()});
}

TEST(SensorLog, BadCsvRowNamesFileAndLine) {
  TempDir tmp;
  const fs::path dir = tmp / "log";
  const RecordedLog log(dir, 1);
  std::string poses = test::fileText(dir / "poses.csv");
  poses.replace(poses.find(",2.5\n"), 4, ",2.5x");  // the first row, line 2
  overwrite(dir / "poses.csv", poses);
  expectInputError([&] { SensorLogReader r(dir); },
                   {(dir / "poses.csv").string() + ":2", "'2.5x' is not a number"});
}

TEST(SensorLog, WriterRejectsMisuse) {
  TempDir tmp;
  SensorLogWriter w(tmp / "log");
  EXPECT_THROW(w.addSoilSighting(0, Labels{{{0, 0}, 0}}), std::logic_error);  // no grid yet
  w.setSoilGrid(kSoilGrid, kLegend);
  EXPECT_THROW(w.addSoilSighting(0, Labels{{{40, 0}, 0}}), std::invalid_argument);
  EXPECT_THROW(w.addSoilSighting(0, Labels{{{0, 0}, 3}}), std::invalid_argument);
  w.finish();
  EXPECT_THROW(w.addPose(0, 0, 0, 0, 0, 0, 0, 0), std::logic_error);
  EXPECT_EQ(SensorLogReader(tmp / "log").soil().size(), 0u);  // rejected rows were not written
}

}  // namespace
}  // namespace tp::perception
