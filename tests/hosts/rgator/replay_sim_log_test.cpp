// The key property of the RGator host's replay: a log the simulator recorded replays to the
// very run the simulator made — the same repairs, re-seeds and committed paths, bit for bit.
#include <gtest/gtest.h>

#include <bit>
#include <cstdint>

#include "replay.hpp"
#include "replay_fixtures.hpp"
#include "replay_manifest.hpp"
#include "sensor_log.hpp"
#include "simulation.hpp"
#include "test_support.hpp"
#include "tp/io/map_source.hpp"

namespace tp::rgator {
namespace {

void expectSamePlans(const std::vector<onboard::PlanSnapshot>& got,
                     const std::vector<onboard::PlanSnapshot>& want) {
  ASSERT_EQ(got.size(), want.size());
  for (std::size_t i = 0; i < want.size(); ++i) {
    SCOPED_TRACE("plan " + std::to_string(i) + " (" + want[i].action +
                 " at t = " + std::to_string(want[i].t) + ")");
    EXPECT_TRUE(test::sameBits(got[i].t, want[i].t)) << got[i].t;
    EXPECT_EQ(got[i].action, want[i].action);
    EXPECT_EQ(got[i].trigger, want[i].trigger);
    EXPECT_EQ(got[i].expansions.has_value(), want[i].expansions.has_value());
    if (got[i].expansions && want[i].expansions) {
      EXPECT_EQ(*got[i].expansions, *want[i].expansions);
    }
    ASSERT_EQ(got[i].path.size(), want[i].path.size());
    for (std::size_t k = 0; k < want[i].path.size(); ++k) {
      const Pose2 &a = got[i].path[k].pose, &b = want[i].path[k].pose;
      ASSERT_TRUE(test::sameBits(a.x, b.x) && test::sameBits(a.y, b.y) &&
                  test::sameBits(a.yaw, b.yaw))
          << "sample " << k << ": (" << a.x << ", " << a.y << ", " << a.yaw << ") vs (" << b.x
          << ", " << b.y << ", " << b.yaw << ")";
    }
  }
}

// A boulder the prior does not show stands on the straight line beyond the LiDAR's 8 m at the
// start: the seed runs through it, the mapping finds it and the pipeline repairs — so the
// replay has repairs to reproduce, not only a seed.
TEST(ReplayOfASimulatorLog, ReproducesTheLiveRunsRepairsAndPathsBitForBit) {
  // Three soils seen with confusion over several look-around scans: the order of the soil
  // votes matters (a replay once merged the look-around's sightings, which share a stamp).
  test::Loaded l(tp::test::smallJackalScenario(
                     "0.3", "{oracle: false, initial_scans: 4, soil_confusion: 0.3}",
                     "soil_labels: [loam, grass, gravel], soil_fractions: [0.4, 0.3, 0.3]") +
                 "prior: {obstacle_fraction: 0.0}\nlidar: {max_range_m: 8}\n"
                 "mapping: {max_range_m: 8, clearing_range_m: 8}\n");
  const TerrainMap truth = test::truthWithBoulder(l.config);
  const sim::Simulation sim(l.config, l.registry, truth);
  sim::RunOptions options;
  options.record_dir = l.dir / "log";
  const sim::RunResult live = sim.run(*l.config.start, *l.config.goal, 3, options);
  ASSERT_EQ(live.outcome, sim::Outcome::success) << live.reason;
  ASSERT_GE(live.repairs + live.reseeds, 1);  // something to reproduce beyond the seed

  Replay replay(l.config, l.registry, readNativeLog(l.dir / "log"));
  const ReplayResult r = replay.run();
  EXPECT_EQ(r.outcome, "completed") << r.reason;
  EXPECT_EQ(r.prior, "log");
  EXPECT_TRUE(r.events.empty()) << r.events.front().kind << ": " << r.events.front().detail;
  EXPECT_EQ(r.record.repairs, live.repairs);
  EXPECT_EQ(r.record.reseeds, live.reseeds);
  EXPECT_EQ(r.record.repair_failures, live.repair_failures);
  expectSamePlans(r.record.plans, live.plans);
  // Every tick the simulator made (the seed's included), no more.
  EXPECT_EQ(r.record.tick_ms.at("total").size(), live.tick_ms.at("total").size());
  const perception::SensorLogReader log(l.dir / "log");
  EXPECT_EQ(r.clouds.integrated, log.scanCount());
  EXPECT_EQ(r.clouds.non_finite, 0u);
  // The belief the replay mapped is the simulator's, cell for cell.
  const FloatLayer& a = r.belief->floatLayer(layers::kElevation);
  const FloatLayer& b = live.belief->floatLayer(layers::kElevation);
  ASSERT_EQ(a.data().size(), b.data().size());
  for (std::size_t i = 0; i < a.data().size(); ++i)
    ASSERT_EQ(std::bit_cast<std::uint32_t>(a.data()[i]), std::bit_cast<std::uint32_t>(b.data()[i]))
        << "cell " << i;
  const LabelLayer& sa = r.belief->labelLayer(layers::kSoilLabel);
  const LabelLayer& sb = live.belief->labelLayer(layers::kSoilLabel);
  EXPECT_TRUE(sa.data() == sb.data()) << "the soil labels differ";
}

// The same log with the config's map as the prior (not the one the simulator planned on):
// the replay still runs it through, but it is a different run.
TEST(ReplayOfASimulatorLog, ThePriorCanComeFromTheMapSourceInstead) {
  test::Loaded l(test::worldConfig("replay: {prior: map}\n"));
  const sim::Simulation sim(l.config, l.registry);
  sim::RunOptions options;
  options.record_dir = l.dir / "log";
  const sim::RunResult live = sim.run(*l.config.start, *l.config.goal, 3, options);
  ASSERT_EQ(live.outcome, sim::Outcome::success) << live.reason;
  Replay replay(l.config, l.registry, readNativeLog(l.dir / "log"));
  const ReplayResult r = replay.run();
  EXPECT_EQ(r.prior, "map");
  EXPECT_EQ(r.outcome, "completed") << r.reason;
  ASSERT_FALSE(r.record.plans.empty());
  EXPECT_EQ(r.record.plans.front().action, "seeded");
}

TEST(ReplayOfASimulatorLog, ALogWithoutAPriorCannotBeReplayedWithPriorLog) {
  test::Loaded l(test::worldConfig("replay: {prior: log}\n"));
  const auto log = test::writeDrivingLog(l.dir / "m", 1.0, {0.0});
  try {
    Replay(l.config, l.registry, readManifestLog(log.manifest)).run();
    FAIL() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("carries no prior"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace tp::rgator
