#include "simulation.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>

#include "run_summary.hpp"
#include "sensor_log.hpp"
#include "sim_settings.hpp"
#include "test_support.hpp"
#include "tp/io/synthetic_terrain.hpp"

namespace tp::sim {
namespace {

// A 30 m x 16 m world of loam, the Jackal and the paper's hybrid. Budgets are iteration caps
// and generous clocks, so that a run is the same on a loaded machine or under ASan.
std::string scenarioConfig(const std::string& extra = "") {
  return test::smallJackalScenario("0.3", "{oracle: true}") + extra;
}

struct Loaded {
  test::TempDir dir;
  PluginRegistry registry;
  PipelineConfig config;
  explicit Loaded(const std::string& text) {
    registry.addDirectory(test::pluginDir());
    config = loadPipelineConfig(dir.write("sim.yaml", text), registry, simSections());
  }
};

std::string withoutMeasured(nlohmann::json j) {
  for (const auto& f : measuredSummaryFields()) j.erase(f);
  return j.dump();
}

TEST(Simulation, ReachesTheGoalOnOpenGround) {
  Loaded l(scenarioConfig());
  const Simulation sim(l.config, l.registry);
  const RunResult r = sim.run(*l.config.start, *l.config.goal, 3);
  ASSERT_EQ(r.outcome, Outcome::success) << r.reason;
  EXPECT_GT(r.path_length_m, 23.0 - 0.5);  // at least the straight line, less the tolerance
  EXPECT_LT(r.path_length_m, 30.0);
  ASSERT_TRUE(r.feasible);
  ASSERT_TRUE(r.path_cost && r.oracle_cost);
  // The oracle is a lower bound up to the lattice's snapping of start and goal (< 0.5 m each).
  EXPECT_GT(*r.path_cost, *r.oracle_cost - 1.0);
  EXPECT_FALSE(r.trajectory.empty());
  EXPECT_FALSE(r.plans.empty());
  EXPECT_EQ(r.plans.front().action, "seeded");
}

TEST(Simulation, SameSeedSameSummaryAndTrajectory) {
  Loaded l(scenarioConfig());
  test::TempDir out;
  std::string summaries[2], csv[2];
  for (int i = 0; i < 2; ++i) {
    const Simulation sim(l.config, l.registry);
    const RunResult r = sim.run(*l.config.start, *l.config.goal, 3);
    summaries[i] = withoutMeasured(runSummary(r, "test"));
    writeTrajectoryCsv(r, out / ("t" + std::to_string(i) + ".csv"));
    csv[i] = test::fileText(out / ("t" + std::to_string(i) + ".csv"));
  }
  EXPECT_EQ(summaries[0], summaries[1]);
  EXPECT_EQ(csv[0], csv[1]);
  EXPECT_GT(csv[0].size(), 1000u);
}

// `--record`: the log holds every scan the mapping took (the initial look-around and one per
// LiDAR period), the pose of every tick as the trajectory has it, bit for bit, and a sighting
// of soil per scan; a second run into the same directory is refused before it starts.
TEST(Simulation, RecordsItsSensorDataForReplay) {
  Loaded l(scenarioConfig());
  test::TempDir out;
  const Simulation sim(l.config, l.registry);
  RunOptions options;
  options.record_dir = out / "log";
  options.record_meta = {{"seed", 3}};
  const RunResult r = sim.run(*l.config.start, *l.config.goal, 3, options);
  ASSERT_EQ(r.outcome, Outcome::success) << r.reason;
  const perception::SensorLogReader log(out / "log");
  const std::size_t initial = std::size_t(sim.settings().simulation.initial_scans);
  const double period = 1.0 / sim.settings().lidar.rate_hz;
  ASSERT_GT(log.scanCount(), initial + 100);
  for (std::size_t i = 0; i < log.scanCount(); ++i) {
    const double expect = i < initial ? 0.0 : double(i - initial + 1) * period;
    ASSERT_NEAR(log.scan(i).stamp_s, expect, 1e-9) << i;
  }
  // The last scan is of the last tick (the one that arrived, which has no trajectory sample).
  EXPECT_NEAR(log.scan(log.scanCount() - 1).stamp_s, r.trajectory.back().t, period);
  EXPECT_GT(log.scan(log.scanCount() - 1).cloud.size(), 1000u);
  // The look-around's sightings share stamp 0 and read back as one.
  EXPECT_EQ(log.soil().size(), log.scanCount() - (initial - 1));
  ASSERT_EQ(log.poses().size(), r.trajectory.size());
  for (std::size_t i = 0; i < r.trajectory.size(); ++i) {
    ASSERT_EQ(log.poses()[i].x, r.trajectory[i].pose.x) << i;
    ASSERT_EQ(log.poses()[i].yaw, r.trajectory[i].pose.yaw) << i;
    ASSERT_EQ(log.poses()[i].stamp_s, r.trajectory[i].t) << i;
  }
  EXPECT_EQ(log.meta().at("seed"), 3);
  EXPECT_THROW(sim.run(*l.config.start, *l.config.goal, 3, options), InputError);
}

// A boulder the prior does not show stands on the straight line, 13 m from the start and beyond
// the 8 m the LiDAR reaches there: the seed goes through it, the LiDAR finds it on the way and
// the pipeline repairs around it.
TEST(Simulation, AnObstacleHiddenFromThePriorIsFoundAndAvoided) {
  Loaded l(
      scenarioConfig("prior: {obstacle_fraction: 0.0}\nlidar: {max_range_m: 8}\n"
                     "mapping: {max_range_m: 8, clearing_range_m: 8}\n"));
  TerrainMap truth = buildMap(l.config.map, l.config.seed);
  FloatLayer& occ = truth.floatLayer(layers::kOccupancy);
  FloatLayer& height = truth.addFloatLayer(layers::kObstacleHeight, 0.0f);
  const GridGeometry& g = truth.geometry();
  const Eigen::Vector2d post(16.0, 8.0);
  constexpr double kRadius = 0.8;  // a boulder: no path near the straight line misses it
  for (int iy = 0; iy < g.ny(); ++iy)
    for (int ix = 0; ix < g.nx(); ++ix)
      if ((g.cellCenter({ix, iy}) - post).norm() <= kRadius) {
        occ(ix, iy) = 1.0f;
        height(ix, iy) = 1.2f;
      }
  const Simulation sim(l.config, l.registry, truth);
  const RunResult r = sim.run(*l.config.start, *l.config.goal, 3);
  ASSERT_EQ(r.outcome, Outcome::success) << r.reason;
  ASSERT_FALSE(r.plans.empty());
  const Path& seed = r.plans.front().path;
  double seed_closest = INFINITY;
  for (const auto& q : seed)
    seed_closest = std::min(seed_closest, (q.pose.position() - post).norm());
  EXPECT_LT(seed_closest, kRadius);  // the seed did not know
  EXPECT_GE(r.repairs + r.reseeds, 1);
  // A repair carries its own figures, summed over its slices; a seed does not.
  EXPECT_FALSE(r.plans.front().repair_ms);
  int repaired = 0;
  for (const PlanSnapshot& p : r.plans)
    if (p.action == "repaired") {
      ++repaired;
      ASSERT_TRUE(p.repair_ms && p.expansions);
      EXPECT_GT(*p.repair_ms, 0.0);
      EXPECT_GE(*p.expansions, 1.0);
    }
  EXPECT_EQ(repaired, r.repairs);
  double closest = INFINITY;
  for (const auto& s : r.trajectory) closest = std::min(closest, (s.pose.position() - post).norm());
  EXPECT_GT(closest, kRadius + 0.2);  // clear by about the Jackal's half width
}

TEST(Simulation, AnUnreachableGoalIsAPlannerFailureWithItsReason) {
  Loaded l(scenarioConfig());
  TerrainMap truth = buildMap(l.config.map, l.config.seed);
  FloatLayer& occ = truth.floatLayer(layers::kOccupancy);
  for (int iy = 0; iy < truth.geometry().ny(); ++iy) occ(200, iy) = 1.0f;  // a wall at x = 20 m
  Loaded known(scenarioConfig("prior: {obstacle_fraction: 1.0}\n"));
  const Simulation sim(known.config, known.registry, truth);
  const RunResult r = sim.run(*known.config.start, *known.config.goal, 3);
  EXPECT_EQ(r.outcome, Outcome::planner_failed);
  EXPECT_FALSE(r.reason.empty());
  EXPECT_FALSE(r.feasible);
}

}  // namespace
}  // namespace tp::sim
