// Sensor faults during a replay: each is reported once, clearly, naming the file and stamp, and
// none stops the host.
#include <gtest/gtest.h>
#include <pcl/io/pcd_io.h>

#include <algorithm>
#include <cmath>
#include <fstream>

#include "replay.hpp"
#include "replay_fixtures.hpp"
#include "replay_manifest.hpp"

namespace tp::rgator {
namespace {

namespace fs = std::filesystem;

std::vector<const ReplayEvent*> eventsOf(const ReplayResult& r, const std::string& kind) {
  std::vector<const ReplayEvent*> out;
  for (const ReplayEvent& e : r.events)
    if (e.kind == kind) out.push_back(&e);
  return out;
}

bool mentions(const ReplayEvent& e, const std::string& text) {
  return e.detail.find(text) != std::string::npos;
}

std::size_t plannerTicks(const ReplayResult& r) { return r.record.tick_ms.at("total").size(); }

struct Faults : ::testing::Test {
  test::Loaded l{test::worldConfig("replay: {stale_cloud_timeout_s: 0.5}\n", /*flat=*/true)};
  ReplayResult replay(const fs::path& manifest) {
    return Replay(l.config, l.registry, readManifestLog(manifest)).run();
  }
};

TEST_F(Faults, CloudsThatStopArrivingStopTheVehicleUntilTheyReturn) {
  std::vector<double> clouds = test::stamps(0.0, 1.0, 0.1);
  for (double t : test::stamps(3.0, 4.0, 0.1)) clouds.push_back(t);
  const auto log = test::writeDrivingLog(l.dir / "log", 4.0, clouds);
  const ReplayResult r = replay(log.manifest);
  EXPECT_EQ(r.outcome, "completed") << r.reason;
  EXPECT_EQ(r.stale_stops, 1);
  const auto stale = eventsOf(r, "stale_clouds");
  ASSERT_EQ(stale.size(), 1u);
  // The last cloud came at 1.0 s: the first tick more than 0.5 s later stops.
  EXPECT_NEAR(stale[0]->t, 1.51, 0.005);
  EXPECT_TRUE(mentions(*stale[0], "clouds/0010.pcd")) << stale[0]->detail;
  EXPECT_TRUE(mentions(*stale[0], "commanded to stop")) << stale[0]->detail;
  const auto resumed = eventsOf(r, "clouds_resumed");
  ASSERT_EQ(resumed.size(), 1u);
  EXPECT_NEAR(resumed[0]->t, 3.0, 0.005);
  EXPECT_TRUE(mentions(*resumed[0], "clouds/0011.pcd")) << resumed[0]->detail;
  // Stopped from 1.51 s through 2.99 s: 149 ticks of 10 ms, none of them the planner's.
  std::size_t paused = 0;
  for (const ReplayTick& t : r.ticks) {
    const bool gap = t.t > 1.505 && t.t < 2.995;
    EXPECT_EQ(t.stop, gap) << t.t;
    EXPECT_EQ(t.action == "paused", gap) << t.t;
    paused += t.action == "paused";
  }
  EXPECT_EQ(paused, 149u);
  EXPECT_NEAR(r.stopped_s, 1.49, 1e-9);
  EXPECT_EQ(plannerTicks(r), r.ticks.size() - paused + 1);  // + the seed
}

TEST_F(Faults, APoseJumpIsReportedAndThePlannerReseedsFromTheNewPose) {
  const auto log = test::writeDrivingLog(l.dir / "log", 3.0, test::stamps(0.0, 3.0, 0.1));
  {  // the localisation resets 3 m to the side at 2.0 s
    std::ofstream poses(l.dir / "log" / "poses.csv");
    poses << "t,x,y,z,roll,pitch,yaw\n";
    for (double t : test::stamps(0.0, 3.0, 0.1))
      poses << t << ',' << 3.0 + 0.5 * t << ',' << (t >= 2.0 - 1e-9 ? 11.0 : 8.0) << ",0,0,0,0\n";
  }
  const ReplayResult r = replay(log.manifest);
  EXPECT_EQ(r.outcome, "completed") << r.reason;
  EXPECT_EQ(r.pose_jumps, 1);
  const auto jumps = eventsOf(r, "pose_jump");
  ASSERT_EQ(jumps.size(), 1u);
  EXPECT_NEAR(jumps[0]->t, 2.01, 0.005);  // the first tick that uses the pose stamped 2.0 s
  EXPECT_TRUE(mentions(*jumps[0], "poses.csv")) << jumps[0]->detail;
  EXPECT_TRUE(mentions(*jumps[0], "t = 2 s")) << jumps[0]->detail;
  EXPECT_EQ(r.record.reseeds, 1);
  const auto plan = std::find_if(r.record.plans.begin(), r.record.plans.end(),
                                 [](const auto& p) { return p.trigger == "pose_jump"; });
  ASSERT_NE(plan, r.record.plans.end());
  EXPECT_EQ(plan->action, "reseeded");
  ASSERT_FALSE(plan->path.empty());
  // From where the vehicle now is (4.0, 11.0), not from the old track at y = 8.
  EXPECT_LT((plan->path.front().pose.position() - Eigen::Vector2d(4.0, 11.0)).norm(), 0.5);
}

TEST_F(Faults, NonFinitePointsAreDroppedAndCounted) {
  const auto log = test::writeDrivingLog(l.dir / "log", 1.0, test::stamps(0.0, 1.0, 0.1));
  auto ring = test::groundRing(0.5, 6.0);
  const std::size_t total = ring.size();
  for (std::size_t i = 0; i < ring.size(); i += 10) ring[i].z = std::nanf("");
  ring[5].x = INFINITY;
  ring.is_dense = false;
  pcl::io::savePCDFileBinary(log.clouds[3].string(), ring);
  const ReplayResult r = replay(log.manifest);
  EXPECT_EQ(r.outcome, "completed") << r.reason;
  const std::size_t bad = (total + 9) / 10 + 1;
  EXPECT_EQ(r.clouds.non_finite, bad);
  EXPECT_EQ(r.clouds.points, log.clouds.size() * total - bad);
  EXPECT_EQ(r.clouds.integrated, log.clouds.size());
  const auto events = eventsOf(r, "non_finite_points");
  ASSERT_EQ(events.size(), 1u);
  EXPECT_TRUE(mentions(*events[0], "0003.pcd")) << events[0]->detail;
  EXPECT_TRUE(mentions(*events[0], std::to_string(bad) + " of " + std::to_string(total)));
  // The mapping never saw a NaN: every mapped elevation is finite where it is known.
  for (float z : r.belief->floatLayer(layers::kElevation).data()) ASSERT_FALSE(std::isinf(z));
}

TEST_F(Faults, EmptyCorruptAndTruncatedCloudsAreSkippedWithTheirFileAndStamp) {
  const auto log = test::writeDrivingLog(l.dir / "log", 1.0, test::stamps(0.0, 1.0, 0.1));
  pcl::PointCloud<pcl::PointXYZ> empty;
  pcl::io::savePCDFileBinary(log.clouds[2].string(), empty);
  std::ofstream(log.clouds[4], std::ios::trunc) << "this is not a point cloud\n";
  fs::resize_file(log.clouds[6], fs::file_size(log.clouds[6]) / 2);
  const ReplayResult r = replay(log.manifest);
  EXPECT_EQ(r.outcome, "completed") << r.reason;
  EXPECT_EQ(r.clouds.delivered, log.clouds.size());
  EXPECT_EQ(r.clouds.integrated, log.clouds.size() - 3);
  EXPECT_EQ(r.clouds.empty, 1u);
  EXPECT_EQ(r.clouds.bad, 2u);
  const auto empties = eventsOf(r, "empty_cloud");
  ASSERT_EQ(empties.size(), 1u);
  EXPECT_TRUE(mentions(*empties[0], "0002.pcd")) << empties[0]->detail;
  EXPECT_TRUE(mentions(*empties[0], "t = 0.2 s")) << empties[0]->detail;
  const auto bad = eventsOf(r, "bad_cloud");
  ASSERT_EQ(bad.size(), 2u);
  EXPECT_TRUE(mentions(*bad[0], "0004.pcd") && mentions(*bad[0], "t = 0.4 s")) << bad[0]->detail;
  EXPECT_TRUE(mentions(*bad[1], "0006.pcd") && mentions(*bad[1], "t = 0.6 s")) << bad[1]->detail;
  EXPECT_TRUE(mentions(*bad[1], "PCD")) << bad[1]->detail;
}

TEST_F(Faults, AManifestErrorNamesTheFileAndLine) {
  const fs::path m =
      l.dir.write("bad.yaml",
                  "format: terrainplanner-replay-manifest\nversion: 1\n"
                  "clouds:\n  - {t: 0.0, file: a.pcd}\n  - {t: zero, file: b.pcd}\n");
  try {
    readManifestLog(m);
    FAIL() << "no InputError";
  } catch (const InputError& e) {
    const std::string what = e.what();
    // The first cloud has no pose (no poses.csv, no pose:), which is reported first.
    EXPECT_NE(what.find(m.string() + ":4:"), std::string::npos) << what;
    EXPECT_NE(what.find("has no pose"), std::string::npos) << what;
  }
}

}  // namespace
}  // namespace tp::rgator
