// The rosbag reader and the bag export: a recorded run written as a bag reads back as the run's
// inputs (and python's rosbag, an independent reader, counts the same messages); a bag the
// reader cannot use is one InputError naming the bag.
#include <gtest/gtest.h>

#include <geometry_msgs/PoseStamped.h>
#include <nav_msgs/Odometry.h>
#include <rosbag/bag.h>
#include <fstream>
#include <map>

#include "replay_log.hpp"
#include "rosbag_log.hpp"
#include "sensor_log.hpp"
#include "sim_log_fixture.hpp"
#include "test_support.hpp"
#include "tp/diagnostics.hpp"

namespace tp::ros1 {
namespace {

namespace fs = std::filesystem;

rgator::RosParams exactPoses() {
  rgator::RosParams p;
  p.sensor_pose_topic = "/tplan/sensor_pose";
  return p;
}

void expectBagError(const fs::path& bag, const rgator::RosParams& p, const std::string& words) {
  try {
    readRosbag(bag, p);
    ADD_FAILURE() << "read; expected: " << words;
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find(bag.string()), std::string::npos) << what;
    EXPECT_NE(what.find(words), std::string::npos) << what;
  }
}

class ExportedBag : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    loaded_ = new test::Loaded(test::boulderScenario());
    test::recordBoulderRun(*loaded_, loaded_->dir / "log");
    writeBagFromLog(loaded_->dir / "log", loaded_->dir / "run.bag", exactPoses());
  }
  static void TearDownTestSuite() { delete loaded_; }
  static fs::path log() { return loaded_->dir / "log"; }
  static fs::path bag() { return loaded_->dir / "run.bag"; }
  static test::Loaded* loaded_;
};
test::Loaded* ExportedBag::loaded_ = nullptr;

TEST_F(ExportedBag, ReadsBackAsTheRecordedInputs) {
  const rgator::ReplayLog native = rgator::readNativeLog(log());
  const rgator::ReplayLog bagged = readRosbag(bag(), exactPoses());
  EXPECT_EQ(bagged.format, "rosbag");
  ASSERT_EQ(bagged.poses.size(), native.poses.size());
  for (std::size_t i = 0; i < native.poses.size(); i += 37) {
    EXPECT_NEAR(bagged.poses[i].stamp_s, native.poses[i].stamp_s, 1e-9);
    EXPECT_DOUBLE_EQ(bagged.poses[i].x, native.poses[i].x);
    EXPECT_DOUBLE_EQ(bagged.poses[i].y, native.poses[i].y);
    EXPECT_NEAR(std::remainder(bagged.poses[i].yaw - native.poses[i].yaw, 2 * M_PI), 0, 1e-9);
    EXPECT_NEAR(bagged.poses[i].pitch, native.poses[i].pitch, 1e-9);
  }
  ASSERT_EQ(bagged.clouds.size(), native.clouds.size());
  for (std::size_t i = 0; i < native.clouds.size(); i += 7) {
    const rgator::CloudLoad a = bagged.load_cloud(i), b = native.load_cloud(i);
    ASSERT_EQ(a.scan.cloud.size(), b.scan.cloud.size());
    for (std::size_t k = 0; k < b.scan.cloud.size(); k += 101)
      EXPECT_EQ(a.scan.cloud[k].getVector3fMap(), b.scan.cloud[k].getVector3fMap());
    EXPECT_TRUE(a.scan.sensor_to_world.isApprox(b.scan.sensor_to_world, 1e-12)) << "cloud " << i;
  }
  ASSERT_TRUE(bagged.goal && native.goal);
  EXPECT_DOUBLE_EQ(bagged.goal->x, native.goal->x);
  // The start is the goal's stamp, or the first pose's when that is later (a bag knows no
  // earlier instant to start from).
  EXPECT_NEAR(bagged.start_s.value_or(-1),
              std::max(native.start_s.value_or(0), native.poses.front().stamp_s), 1e-9);
}

TEST_F(ExportedBag, PythonsRosbagCountsTheSameMessages) {
  const perception::SensorLogReader native(log());
  const tp::test::CommandResult r = tp::test::runCommand(
      "/usr/bin/python3 -c \"import rosbag, sys; b = rosbag.Bag(sys.argv[1]); "
      "print(*[b.get_message_count(t) for t in ['/points', '/odom', '/goal', "
      "'/tplan/sensor_pose']])\" " +
      bag().string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out, std::to_string(native.scanCount()) + " " +
                       std::to_string(native.poses().size()) + " 1 " +
                       std::to_string(native.scanCount()) + "\n");
}

TEST_F(ExportedBag, WithoutTheSensorPoseTopicCloudsTakeTheOdometryTimesTheExtrinsic) {
  rgator::RosParams p;  // sensor_pose_topic "": the odometry at the stamp x sensor_extrinsic
  p.sensor_extrinsic = {0.1, 0, 0.5, 0, 0, 0};
  const rgator::ReplayLog bagged = readRosbag(bag(), p);
  const rgator::ReplayLog native = rgator::readNativeLog(log());
  const std::size_t i = native.clouds.size() / 2;
  const rgator::CloudLoad c = bagged.load_cloud(i);
  const perception::LoggedPose* before = &native.poses.front();
  for (const perception::LoggedPose& q : native.poses)
    if (q.stamp_s <= native.clouds[i].stamp_s) before = &q;
  // The sensor rides 0.1 m ahead of the vehicle and 0.5 m up, along the vehicle's heading.
  const Eigen::Vector3d sensor = c.scan.sensor_to_world.translation();
  EXPECT_NEAR(sensor.z() - before->z, 0.5, 0.05);
  EXPECT_NEAR((sensor.head<2>() - Eigen::Vector2d(before->x, before->y)).norm(), 0.1, 0.06);
}

TEST(RosbagLog, ATruncatedOrForeignFileIsNotAReadableBag) {
  tp::test::TempDir d;
  const fs::path whole = d / "whole.bag", cut = d / "cut.bag";
  {
    rosbag::Bag b;
    b.open(whole.string(), rosbag::bagmode::Write);
    for (int k = 0; k < 200; ++k) {
      nav_msgs::Odometry o;
      o.header.stamp.fromSec(0.01 * k);
      o.pose.pose.orientation.w = 1;
      b.write("/odom", ros::Time(1.0 + 0.01 * k), o);
    }
  }
  {
    std::ifstream in(whole, std::ios::binary);
    std::string bytes(4096, '\0');
    in.read(bytes.data(), std::streamsize(bytes.size()));
    std::ofstream(cut, std::ios::binary) << bytes;
  }
  EXPECT_EQ(readRosbag(whole, rgator::RosParams{}).poses.size(), 200u);
  expectBagError(cut, exactPoses(), "not a well-formed rosbag 2.0 file");
  expectBagError(d.write("text.bag", "#ROSBAG V1.2\nthis is no bag\n"), exactPoses(),
                 "does not start with '#ROSBAG V2.0'");
  expectBagError(d / "missing.bag", exactPoses(), "cannot read");
}

TEST(RosbagLog, ATopicOfAnotherTypeIsNamedWithBothTypes) {
  tp::test::TempDir d;
  const fs::path path = d / "typed.bag";
  {
    rosbag::Bag b;
    b.open(path.string(), rosbag::bagmode::Write);
    geometry_msgs::PoseStamped p;
    p.pose.orientation.w = 1;
    b.write("/odom", ros::Time(1.0), p);
  }
  expectBagError(path, rgator::RosParams{},
                 "topic /odom holds geometry_msgs/PoseStamped, not nav_msgs/Odometry");
}

TEST(RosbagLog, OdometryThatGoesBackInTimeIsRefusedWithItsIndexAndStamp) {
  tp::test::TempDir d;
  const fs::path path = d / "back.bag";
  {
    rosbag::Bag b;
    b.open(path.string(), rosbag::bagmode::Write);
    int k = 0;
    for (double t : {1.0, 1.1, 1.05}) {
      nav_msgs::Odometry o;
      o.header.stamp.fromSec(t);
      o.pose.pose.orientation.w = 1;
      b.write("/odom", ros::Time(2.0 + k++), o);  // bag time in order, header stamps not
    }
  }
  expectBagError(path, rgator::RosParams{}, "/odom #2 (stamp 1.05 s): the stamp does not increase");
}

// The rosbag fuzzer's findings: a connection record whose header length says ~4 GB (librosbag
// allocated it), and a cloud whose `fields` count does (roscpp allocated it). Each is refused
// before the library that would allocate reads it.
TEST(RosbagLog, TheFuzzersFindingsAreRefusedBeforeLibrosbagReadsThem) {
  const fs::path dir = fs::path(tp::test::sourceDir()) / "tests" / "fuzz" / "regressions";
  const std::map<std::string, std::string> findings{
      {"rosbag_oom_connection_header.bag", "not a well-formed rosbag 2.0 file"},
      {"rosbag_cloud_fields_count.bag", "a corrupt sensor_msgs/PointCloud2"}};
  int seen = 0;
  for (const fs::directory_entry& e : fs::directory_iterator(dir)) {
    const std::string name = e.path().filename().string();
    if (name.rfind("rosbag_", 0) != 0) continue;
    SCOPED_TRACE(name);
    ASSERT_TRUE(findings.count(name)) << "a regression without its expected error";
    expectBagError(e.path(), exactPoses(), findings.at(name));
    ++seen;
  }
  EXPECT_EQ(seen, int(findings.size()));
}

// A compressed chunk that says it unpacks to 1 GiB: refused by its size, not allocated.
TEST(RosbagLog, AChunkThatUnpacksToMoreThan256MiBIsRefused) {
  tp::test::TempDir d;
  const fs::path path = d / "big.bag";
  {
    rosbag::Bag b;
    b.open(path.string(), rosbag::bagmode::Write);
    b.setCompression(rosbag::compression::BZ2);
    nav_msgs::Odometry o;
    o.pose.pose.orientation.w = 1;
    b.write("/odom", ros::Time(1.0), o);
  }
  std::string bytes;
  {
    std::ifstream in(path, std::ios::binary);
    bytes.assign(std::istreambuf_iterator<char>(in), {});
  }
  // The chunk header's size field: "size=" then 4 little-endian bytes.
  const std::size_t at = bytes.find("size=");
  ASSERT_NE(at, std::string::npos);
  const std::uint32_t huge = 1u << 30;
  bytes.replace(at + 5, 4, reinterpret_cast<const char*>(&huge), 4);
  std::ofstream(path, std::ios::binary) << bytes;
  expectBagError(path, exactPoses(), "unpacks to 1073741824 bytes (at most 256 MiB)");
}

}  // namespace
}  // namespace tp::ros1
