// The ROS 1 node end to end, over a live master of its own on loopback: a bag played to
// `tplan ros` commits the very plans `tplan replay` makes of the same bag, and the sensor
// faults a bag carries over the wire are the replay's events.
#include <gtest/gtest.h>

#include <nav_msgs/OccupancyGrid.h>
#include <nav_msgs/Path.h>
#include <ros/ros.h>
#include <rosbag/bag.h>
#include <std_msgs/String.h>
#include <algorithm>
#include <chrono>
#include <csignal>
#include <fstream>
#include <mutex>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>
#include <thread>

#include "point_cloud2_scan.hpp"
#include "ros_messages.hpp"
#include "ros_process.hpp"
#include "rosbag_log.hpp"
#include "sim_log_fixture.hpp"
#include "test_support.hpp"

namespace tp::ros1 {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

const std::string kTplan = TP_TPLAN;
// Queues deep enough for a whole test bag: the node keeps every message, whatever the pace.
const std::string kKeepAll = "cloud_queue: 100000, odom_queue: 1000000";

json readJson(const fs::path& p) { return json::parse(test::fileText(p)); }

// What the planner decided, plan by plan: when, what, why, how much it searched, every pose.
// (repair_ms is wall time and differs from run to run.)
void expectSamePlans(const json& got, const json& want) {
  ASSERT_EQ(got.size(), want.size());
  ASSERT_FALSE(want.empty());
  for (std::size_t i = 0; i < want.size(); ++i) {
    SCOPED_TRACE("plan " + std::to_string(i));
    for (const char* key : {"t", "action", "trigger", "expansions"})
      EXPECT_EQ(got[i].value(key, json()), want[i].value(key, json())) << key;
    EXPECT_TRUE(got[i].value("path", json()) == want[i].value("path", json()))
        << "the paths differ (" << got[i].value("path", json()).size() << " and "
        << want[i].value("path", json()).size() << " samples)";
  }
}

// What the node published, as a subscriber in this process saw it.
struct Published {
  std::mutex m;
  std::vector<std::size_t> path_sizes;  // poses of every Path, in order
  std::optional<nav_msgs::OccupancyGrid> grid;
  std::vector<std::string> profiles;
};

// Listens to the node's three published topics while it exists (roscpp in this process, on
// the private master's ROS_MASTER_URI).
class Listener {
 public:
  explicit Listener(Published& p) {
    ros::init(ros::M_string{}, "tp_test_listener",
              ros::init_options::NoSigintHandler | ros::init_options::AnonymousName);
    nh_ = std::make_unique<ros::NodeHandle>();
    subs_.push_back(
        nh_->subscribe<nav_msgs::Path>("/tplan/path", 1000, [&p](const nav_msgs::PathConstPtr& m) {
          const std::lock_guard<std::mutex> lock(p.m);
          p.path_sizes.push_back(m->poses.size());
        }));
    subs_.push_back(nh_->subscribe<nav_msgs::OccupancyGrid>(
        "/tplan/costmap", 10, [&p](const nav_msgs::OccupancyGridConstPtr& m) {
          const std::lock_guard<std::mutex> lock(p.m);
          p.grid = *m;
        }));
    subs_.push_back(nh_->subscribe<std_msgs::String>("/tplan/tick_profile", 100000,
                                                     [&p](const std_msgs::StringConstPtr& m) {
                                                       const std::lock_guard<std::mutex> lock(p.m);
                                                       p.profiles.push_back(m->data);
                                                     }));
    // After ros::init: a spinner holds a NodeHandle.
    spinner_ = std::make_unique<ros::AsyncSpinner>(1);
    spinner_->start();
  }
  ~Listener() {
    spinner_->stop();
    subs_.clear();
    nh_.reset();
    ros::shutdown();
  }

 private:
  std::unique_ptr<ros::NodeHandle> nh_;
  std::vector<ros::Subscriber> subs_;
  std::unique_ptr<ros::AsyncSpinner> spinner_;
};

// The node's run on `bag` played at `rate` x real time over a private master: its --out
// directory, once it went idle and exited 0. With `published`, a listener records what the
// node published meanwhile.
fs::path runNodeOnBag(const tp::test::TempDir& dir, const fs::path& config, const fs::path& bag,
                      const std::string& rate, Published* published = nullptr) {
  test::PrivateRosMaster master(dir / "ros");
  EXPECT_TRUE(master.up()) << test::fileText(dir / "ros" / "master.err");
  std::optional<Listener> listener;
  if (published) listener.emplace(*published);
  const fs::path out = dir / "node";
  test::ChildProcess node(
      {kTplan, "ros", "--config", config.string(), "--out", out.string(), "--idle-exit", "3"},
      dir / "node.out", dir / "node.err");
  test::ChildProcess play({"rosbag", "play", "--wait-for-subscribers", "-q", "-r", rate,
                           "--queue=100000", bag.string()},
                          dir / "play.out", dir / "play.err");
  EXPECT_EQ(play.wait(240), 0) << test::fileText(dir / "play.err");
  EXPECT_EQ(node.wait(240), 0) << test::fileText(dir / "node.err");
  std::this_thread::sleep_for(std::chrono::milliseconds(500));  // the last messages in flight
  return out;
}

TEST(RosNode, ABagPlayedOverALiveMasterCommitsThePlansOfItsReplay) {
  test::Loaded l(test::boulderScenario());
  test::recordBoulderRun(l, l.dir / "log");
  rgator::RosParams exact;
  exact.sensor_pose_topic = "/tplan/sensor_pose";
  writeBagFromLog(l.dir / "log", l.dir / "run.bag", exact);
  const fs::path config = l.dir.write(
      "ros.yaml", test::withPriorAndRos(
                      test::boulderScenario(), l.dir / "log" / "prior.tpmap",
                      "sensor_pose_topic: /tplan/sensor_pose, cloud_wait_s: 10, " + kKeepAll));
  const tp::test::CommandResult replay =
      tp::test::runCommand(kTplan + " replay " + (l.dir / "run.bag").string() + " --config " +
                           config.string() + " --out " + (l.dir / "replay").string());
  ASSERT_EQ(replay.exit_code, 0) << replay.err;

  const fs::path node = runNodeOnBag(l.dir, config, l.dir / "run.bag", "3");
  ASSERT_TRUE(fs::exists(node / "plans.json")) << test::fileText(l.dir / "node.err");
  const json want = readJson(l.dir / "replay" / "plans.json");
  expectSamePlans(readJson(node / "plans.json"), want);
  EXPECT_GE(want.size(), 2u);  // a seed and at least one repair or re-seed
  const json a = readJson(node / "summary.json"), b = readJson(l.dir / "replay" / "summary.json");
  EXPECT_EQ(a["outcome"], "completed");
  EXPECT_EQ(a["clouds"]["integrated"], b["clouds"]["integrated"]);
  EXPECT_EQ(a["repairs"], b["repairs"]);
}

// A drive along +x on the flat world with the faults of issue 9 in its clouds: NaN points at
// 1 s, a cloud whose data is cut short at 2 s, no cloud from 3 s to 6 s, an empty one at 6.5 s.
void writeFaultyBag(const fs::path& path) {
  rosbag::Bag b;
  b.open(path.string(), rosbag::bagmode::Write);
  const pcl::PointCloud<pcl::PointXYZ> ring = test::groundRing(0.5, 6.0);
  const auto at = [](double t) { return ros::Time(1.0 + t); };
  for (int k = 0; k <= 800; ++k) {
    const double t = 0.01 * k;
    if (k % 10 == 0 && !(t > 2.95 && t < 6.05)) {
      pcl::PointCloud<pcl::PointXYZ> c = ring;
      if (k == 100)
        for (int i = 0; i < 5; ++i) c[i].z = std::numeric_limits<float>::quiet_NaN();
      if (k == 650) c.clear();
      sensor_msgs::PointCloud2 m = pointCloud2From(c);
      if (k == 200) m.data.resize(m.data.size() - 5);
      m.header.stamp.fromSec(t);
      b.write("/points", at(t), m);
    }
    nav_msgs::Odometry o;
    o.header.stamp.fromSec(t);
    o.pose.pose = poseMsg(Pose2{3.0 + 0.5 * t, 8.0, 0.0});
    b.write("/odom", at(t), o);
    if (k == 0) {
      geometry_msgs::PoseStamped g;
      g.pose = poseMsg(Pose2{26.0, 8.0, 0.0});
      b.write("/goal", at(t), g);
    }
  }
}

// The events of a summary as "t kind", but the node's own watchdog (inputs_stalled), which a
// replay has no wall time for.
std::vector<std::string> eventsOf(const json& summary) {
  std::vector<std::string> out;
  for (const json& e : summary.at("events"))
    if (e.at("kind") != "inputs_stalled")
      out.push_back(std::to_string(e.at("t").get<double>()) + " " +
                    e.at("kind").get<std::string>());
  return out;
}

TEST(RosNode, SensorFaultsOverTheWireAreTheReplaysEventsAndNoneEndsTheNode) {
  tp::test::TempDir dir;
  const fs::path config = dir.write(
      "ros.yaml",
      test::worldConfig(
          "ros: {sensor_extrinsic: [0, 0, 0.5, 0, 0, 0], cloud_wait_s: 10, " + kKeepAll + "}\n",
          true));
  writeFaultyBag(dir / "faults.bag");
  const tp::test::CommandResult replay =
      tp::test::runCommand(kTplan + " replay " + (dir / "faults.bag").string() + " --config " +
                           config.string() + " --out " + (dir / "replay").string());
  ASSERT_EQ(replay.exit_code, 0) << replay.err;
  const json want = readJson(dir / "replay" / "summary.json");
  std::vector<std::string> kinds;
  for (const json& e : want.at("events")) kinds.push_back(e.at("kind"));
  EXPECT_EQ(kinds, (std::vector<std::string>{"non_finite_points", "bad_cloud", "stale_clouds",
                                             "clouds_resumed", "empty_cloud"}));

  Published published;
  const fs::path node = runNodeOnBag(dir, config, dir / "faults.bag", "4", &published);
  ASSERT_TRUE(fs::exists(node / "summary.json")) << test::fileText(dir / "node.err");
  const json got = readJson(node / "summary.json");
  EXPECT_EQ(eventsOf(got), eventsOf(want));
  for (const char* k : {"delivered", "integrated", "bad", "empty", "points", "non_finite_dropped"})
    EXPECT_EQ(got["clouds"][k], want["clouds"][k]) << k;
  EXPECT_EQ(got["clouds"]["bad"], 1);
  EXPECT_EQ(got["clouds"]["empty"], 1);
  EXPECT_EQ(got["clouds"]["non_finite_dropped"], 5);
  expectSamePlans(readJson(node / "plans.json"), readJson(dir / "replay" / "plans.json"));
  // The stale spell is one stop the node commanded, in ticks.csv as in the replay's.
  EXPECT_EQ(test::fileText(node / "ticks.csv").size(),
            test::fileText(dir / "replay" / "ticks.csv").size());

  // What it published: paths, an empty one for the stale spell's stop and the committed path
  // again after it; the cost grid over the map's 300 x 160 cells; a profile per tick.
  const std::lock_guard<std::mutex> lock(published.m);
  const std::vector<std::size_t>& sizes = published.path_sizes;
  ASSERT_GE(sizes.size(), 3u);
  const auto empty = std::find(sizes.begin(), sizes.end(), 0u);
  ASSERT_NE(empty, sizes.end()) << "no empty path for the stop";
  EXPECT_TRUE(std::any_of(empty, sizes.end(), [](std::size_t n) { return n > 0; }))
      << "no path after the stop";
  // The bag over, no message comes: past stale_cloud_timeout_s of wall time the node's watchdog
  // stops the vehicle (a second empty path) while the last tick waits for clouds.
  EXPECT_GE(std::count(sizes.begin(), sizes.end(), 0u), 2);
  bool stalled = false;
  for (const json& e : got.at("events")) stalled = stalled || e.at("kind") == "inputs_stalled";
  EXPECT_TRUE(stalled);
  ASSERT_TRUE(published.grid);
  EXPECT_EQ(published.grid->info.width, 300u);
  EXPECT_EQ(published.grid->info.height, 160u);
  EXPECT_FLOAT_EQ(published.grid->info.resolution, 0.1f);
  EXPECT_TRUE(std::all_of(published.grid->data.begin(), published.grid->data.end(),
                          [](std::int8_t v) { return v >= -1 && v <= 100; }));
  EXPECT_TRUE(std::any_of(published.grid->data.begin(), published.grid->data.end(),
                          [](std::int8_t v) { return v >= 0; }));
  ASSERT_FALSE(published.profiles.empty());
  const json last = json::parse(published.profiles.back());
  EXPECT_TRUE(last.contains("t") && last.contains("action") && last.contains("ms")) << last;
}

// The live default, cloud_wait_s 0: no tick waits for clouds, a late one goes into a later
// tick. The node still takes every cloud but perhaps the last (it may come after the last
// tick) and stops for the real gap in them.
TEST(RosNode, LiveWithoutWaitingForCloudsItStillTakesThemAndStopsForTheGap) {
  tp::test::TempDir dir;
  const fs::path config = dir.write(
      "ros.yaml",
      test::worldConfig("ros: {sensor_extrinsic: [0, 0, 0.5, 0, 0, 0], " + kKeepAll + "}\n", true));
  writeFaultyBag(dir / "faults.bag");
  const fs::path node = runNodeOnBag(dir, config, dir / "faults.bag", "2");
  ASSERT_TRUE(fs::exists(node / "summary.json")) << test::fileText(dir / "node.err");
  const json got = readJson(node / "summary.json");
  EXPECT_EQ(got["outcome"], "completed");
  // 81 stamps, 31 of them in the gap: 50 clouds, the last perhaps after the last tick; one
  // is cut short (bad).
  EXPECT_EQ(got["clouds"]["bad"], 1);
  EXPECT_GE(got["clouds"]["delivered"].get<int>(), 49);
  EXPECT_LE(got["clouds"]["delivered"].get<int>(), 50);
  if (HasFailure())
    ADD_FAILURE() << "the node said:\n" << test::fileText(dir / "node.err") << got.dump(1);
  EXPECT_GE(readJson(node / "plans.json").size(), 1u);
  std::vector<std::string> kinds;
  for (const json& e : got.at("events")) kinds.push_back(e.at("kind"));
  EXPECT_NE(std::find(kinds.begin(), kinds.end(), "stale_clouds"), kinds.end());
  EXPECT_NE(std::find(kinds.begin(), kinds.end(), "clouds_resumed"), kinds.end());
}

TEST(RosNode, WithoutAMasterItSaysWhereItLookedAndExits2) {
  tp::test::TempDir d;
  const fs::path config = d.write("c.yaml", test::worldConfig("", true));
  const std::string uri = "http://127.0.0.1:" + std::to_string(test::freeTcpPort());
  const tp::test::CommandResult r =
      tp::test::runCommand("ROS_MASTER_URI=" + uri + " ROS_HOME=" + d.path().string() + " " +
                           kTplan + " ros --config " + config.string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("no ROS master at " + uri), std::string::npos) << r.err;
}

}  // namespace
}  // namespace tp::ros1
