// The node's bounded memory (ros.keep_s): a drive fed message by message through RosInputs
// into a ReplayRun, as the node feeds it, once forgetting all but the last 3 s and once keeping
// everything. The decisions are the same; what the forgetting run holds stays bounded.
#include "history_window.hpp"

#include <gtest/gtest.h>

#include <boost/make_shared.hpp>

#include "point_cloud2_scan.hpp"
#include "replay_fixtures.hpp"
#include "ros_messages.hpp"

namespace tp::ros1 {
namespace {

constexpr double kDrive_s = 24.0, kKeep_s = 3.0;

struct Fed {
  std::vector<std::pair<double, std::function<void(RosInputs&)>>> messages;  // by stamp
};

// 100 Hz odometry along +x at 0.4 m/s, a ring cloud at 10 Hz with a NaN point (an event each,
// as from a driver's organised clouds), a goal at 0 and new ones at 8 s and 16 s (each a
// re-seed, so that plans are made all along the drive).
Fed drive() {
  Fed f;
  pcl::PointCloud<pcl::PointXYZ> ring = test::groundRing(0.5, 6.0);
  ring[0].z = std::numeric_limits<float>::quiet_NaN();
  for (int k = 0; k <= int(kDrive_s * 100); ++k) {
    const double t = 0.01 * k;
    nav_msgs::Odometry o;
    o.header.stamp.fromSec(1.0 + t);
    o.pose.pose = poseMsg(Pose2{3.0 + 0.4 * t, 8.0, 0.0});
    f.messages.push_back({t, [o](RosInputs& in) { EXPECT_EQ(in.addOdometry(o), ""); }});
    if (k % 10 == 0) {
      sensor_msgs::PointCloud2 m = pointCloud2From(ring);
      m.header.stamp.fromSec(1.0 + t);
      const auto msg = boost::make_shared<const sensor_msgs::PointCloud2>(m);
      f.messages.push_back({t, [msg](RosInputs& in) { EXPECT_EQ(in.addCloud(msg), ""); }});
    }
    if (k == 0 || k == 800 || k == 1600) {
      geometry_msgs::PoseStamped g;
      g.header.stamp.fromSec(1.0 + t);
      g.pose = poseMsg(Pose2{26.0, k == 800 ? 10.0 : k == 1600 ? 6.0 : 8.0, 0.0});
      f.messages.push_back({t, [g](RosInputs& in) { EXPECT_EQ(in.addGoal(g), ""); }});
    }
  }
  return f;
}

bool samePath(const Path& a, const Path& b) {
  return std::equal(a.begin(), a.end(), b.begin(), b.end(), [](const auto& p, const auto& q) {
    return p.pose.x == q.pose.x && p.pose.y == q.pose.y && p.pose.yaw == q.pose.yaw && p.s == q.s &&
           p.curvature == q.curvature && p.reverse == q.reverse;
  });
}

struct Sizes {
  std::size_t poses = 0, clouds = 0, ticks = 0, plans = 0, timings = 0;
  void atLeast(const RosInputs& in, const rgator::ReplayRun& run) {
    poses = std::max(poses, in.log().poses.size());
    clouds = std::max(clouds, in.log().clouds.size());
    ticks = std::max(ticks, run.progress().ticks.size());
    plans = std::max(plans, run.stack().record().plans.size());
    for (const auto& [module, ms] : run.stack().record().tick_ms)
      timings = std::max(timings, ms.size());
  }
};

// The node's loop on a log that grows: the messages stamped up to a tick (and 50 ms more, in
// flight) are in before it ticks.
rgator::ReplayResult feed(const test::Loaded& l, std::optional<double> keep_s, Sizes& sizes) {
  const rgator::ReplaySettings settings = rgator::ReplaySettings::fromConfig(l.config);
  RosInputs in(RosParams::fromParams(l.config.hostSection("ros")), "test");
  const Fed f = drive();
  std::size_t next = 0;
  const auto until = [&](double t) {
    for (; next < f.messages.size() && f.messages[next].first <= t - 1.0 + 0.05; ++next)
      f.messages[next].second(in);
  };
  until(1.0);
  in.settleStart();
  rgator::ReplayRun run(l.config, l.registry, settings, in.log());
  EXPECT_TRUE(run.begin()) << run.failure();
  std::optional<HistoryWindow> window;
  if (keep_s) window.emplace(*keep_s, settings.rate_hz);
  for (long k = 1; run.tickTime(k) <= 1.0 + kDrive_s - 0.1; ++k) {
    until(run.tickTime(k));
    EXPECT_TRUE(run.tick(k)) << run.failure();
    if (window) window->after(run.tickTime(k), run, in);
    sizes.atLeast(in, run);
  }
  return run.finish(1.0);
}

TEST(HistoryWindow, ANodeThatForgetsDecidesTheSameAndHoldsOnlyItsWindow) {
  test::Loaded l(test::worldConfig("ros: {sensor_extrinsic: [0, 0, 0.5, 0, 0, 0]}\n", true));
  Sizes all, window;
  const rgator::ReplayResult kept = feed(l, std::nullopt, all);
  const rgator::ReplayResult forgot = feed(l, kKeep_s, window);

  // The same decisions: every plan the window kept is the unforgetting run's, in the same
  // place of the sequence; the same counts.
  const auto& a = kept.record.plans;
  const auto& b = forgot.record.plans;
  ASSERT_GE(a.size(), 3u);  // the seed and a re-seed to each new goal
  EXPECT_EQ(forgot.record.planCount(), a.size());
  ASSERT_LT(b.size(), a.size());
  for (std::size_t i = 0; i < b.size(); ++i) {
    const auto& want = a[forgot.record.plans_forgotten + i];
    EXPECT_EQ(b[i].t, want.t);
    EXPECT_EQ(b[i].action, want.action);
    EXPECT_TRUE(samePath(b[i].path, want.path)) << "plan " << i;
  }
  EXPECT_EQ(forgot.record.reseeds, kept.record.reseeds);
  EXPECT_EQ(forgot.clouds.integrated, kept.clouds.integrated);
  EXPECT_EQ(forgot.path_length_m, kept.path_length_m);
  EXPECT_EQ(forgot.events_forgotten + forgot.events.size(), kept.events.size());
  EXPECT_GE(kept.events.size(), std::size_t(kDrive_s * 10) - 2);  // non_finite_points
  EXPECT_LE(forgot.events.size(), std::size_t(1.25 * kKeep_s * 10) + 2);
  ASSERT_TRUE(forgot.forgotten_before_s);
  EXPECT_FALSE(kept.forgotten_before_s);
  EXPECT_EQ(forgot.ticks.back().t, kept.ticks.back().t);

  // What it held: 1.25 keep_s of history at most (forgetting runs every keep_s / 4), against
  // the whole drive.
  const double rate = rgator::ReplaySettings::fromConfig(l.config).rate_hz;
  EXPECT_LE(window.poses, std::size_t(1.25 * kKeep_s * 100) + 10);
  EXPECT_LE(window.clouds, std::size_t(1.25 * kKeep_s * 10) + 2);
  EXPECT_LE(window.ticks, std::size_t(1.25 * kKeep_s * rate) + 1);
  EXPECT_LE(window.timings, std::size_t(1.25 * kKeep_s * rate) + 1);
  EXPECT_GE(all.poses, std::size_t((kDrive_s - 1.0) * 100));
  EXPECT_GE(all.ticks, std::size_t((kDrive_s - 1.0) * rate));
}

}  // namespace
}  // namespace tp::ros1
