#include "trial_list.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <set>

#include "bench_test_configs.hpp"
#include "expect_input_error.hpp"
#include "simulation.hpp"
#include "test_support.hpp"
#include "tp/pipeline/pipeline_assembly.hpp"

namespace tp::bench {
namespace {

using ::testing::HasSubstr;

class TrialListTest : public ::testing::Test {
 protected:
  void SetUp() override { registry_.addDirectory(test::pluginDir()); }
  BenchConfig load(const std::string& text) {
    return loadBenchConfig(dir_.write("bench.yaml", text), registry_);
  }
  test::TempDir dir_;
  PluginRegistry registry_;
};

TEST(DrawMaps, SeedsAreConsecutiveAndDensitiesInsideTheRange) {
  MapsSpec m;
  m.count = 200;
  m.seed = 40;
  m.density_min = 0.02;
  m.density_max = 0.06;
  const auto maps = drawMaps(m);
  ASSERT_EQ(maps.size(), 200u);
  double lo = 1, hi = 0, mean = 0;
  for (const MapDraw& d : maps) {
    EXPECT_EQ(d.seed, 40u + std::uint64_t(d.index));
    lo = std::min(lo, d.obstacle_density), hi = std::max(hi, d.obstacle_density);
    mean += d.obstacle_density / 200.0;
  }
  EXPECT_GE(lo, 0.02);
  EXPECT_LE(hi, 0.06);
  EXPECT_LT(lo, 0.025);  // uniform: 200 draws reach near both ends
  EXPECT_GT(hi, 0.055);
  EXPECT_NEAR(mean, 0.04, 0.004);  // sd of the mean: 0.04 / sqrt(12 * 200) = 0.0008
  EXPECT_EQ(drawMaps(m)[17].obstacle_density, maps[17].obstacle_density);
}

TEST(DrawPairs, DistancesMarginsHeadingsAndTheAdmissibilityTest) {
  PairsSpec p;
  p.per_map = 50;
  p.min_distance_m = 15;
  p.max_distance_m = 20;
  p.margin_m = 2;
  const MapDraw map{0, 5, 0.03};
  // Reject the western half: every admitted pose must lie east of x = 12.8.
  const auto pairs = drawPairs(p, map, 25.6, 25.6, [](const Pose2& q) { return q.x >= 12.8; });
  ASSERT_EQ(pairs.size(), 50u);
  for (const PosePair& q : pairs) {
    const double d = (q.goal.position() - q.start.position()).norm();
    EXPECT_GE(d, 15.0 - 1e-9);
    EXPECT_LE(d, 20.0 + 1e-9);
    for (const Pose2& e : {q.start, q.goal}) {
      EXPECT_GE(e.x, 12.8);
      EXPECT_LE(e.x, 23.6);
      EXPECT_GE(e.y, 2.0);
      EXPECT_LE(e.y, 23.6);
    }
    const double bearing = std::atan2(q.goal.y - q.start.y, q.goal.x - q.start.x);
    EXPECT_DOUBLE_EQ(q.start.yaw, bearing);
    EXPECT_DOUBLE_EQ(q.goal.yaw, bearing);
  }
  const auto again = drawPairs(p, map, 25.6, 25.6, [](const Pose2& q) { return q.x >= 12.8; });
  EXPECT_EQ(again[49].goal.x, pairs[49].goal.x);
  EXPECT_NE(drawPairs(p, {0, 6, 0.03}, 25.6, 25.6, [](const Pose2&) { return true; })[0].start.x,
            pairs[0].start.x);
}

TEST(DrawPairs, GivesUpWithAClearMessage) {
  PairsSpec p;
  p.per_map = 3;
  p.max_attempts = 100;
  test::expectInputError(
      [&] {
        drawPairs(p, {2, 9, 0.03}, 50, 50, [](const Pose2&) { return false; });
      },
      {"map 2 (seed 9)", "placed only 0 of 3", "pairs.max_attempts"});
}

// The pairs are checked against the simulator's own truth (Simulation::world()), not the map
// the bench drew them on: the start and goal cells are free, and the truth's edge evaluator
// admits both poses.
TEST_F(TrialListTest, PairsAreOnNonLethalCellsOfTheTrueWorld) {
  const BenchConfig b = load(test::tinyBench("", 2, 4));  // 8 pairs on two 12 m maps
  const auto maps = drawMaps(b.maps);
  for (const MapDraw& m : maps) {
    const auto pairs = drawAdmissiblePairs(b, m, registry_);
    ASSERT_EQ(pairs.size(), 4u);
    PipelineConfig c = trialConfig(b.base, b.maps, m);
    const sim::Simulation sim(c, registry_);
    const TerrainMap& truth = sim.world().map();
    EXPECT_EQ(truth.geometry().nx(), 120);
    PipelineConfig costs = c;
    costs.global_planner.reset();
    costs.local_repairer.reset();
    costs.primitives.reset();
    const AssembledPipeline p = assemblePipeline(costs, registry_, TerrainMap(truth));
    const FloatLayer& occ = truth.floatLayer(layers::kOccupancy);
    for (const PosePair& q : pairs)
      for (const Pose2& e : {q.start, q.goal}) {
        const auto cell = truth.geometry().cellAt(e.position());
        ASSERT_TRUE(cell);
        EXPECT_LT(occ(cell->ix, cell->iy), 0.5f);
        EXPECT_TRUE(p.evaluator->checkPose(e).admissible) << e.x << " " << e.y;
      }
  }
}

TEST_F(TrialListTest, TrialOrderIsMapPairRowAndDeterministic) {
  const BenchConfig b = load(test::tinyBench("", 2, 3));
  const auto maps = drawMaps(b.maps);
  std::vector<std::vector<PosePair>> pairs;
  for (const MapDraw& m : maps) pairs.push_back(drawAdmissiblePairs(b, m, registry_));
  const auto trials = trialList(b, maps, pairs);
  ASSERT_EQ(trials.size(), 2u * 3u * 2u);
  for (std::size_t k = 0; k < trials.size(); ++k) {
    const TrialSpec& t = trials[k];
    EXPECT_EQ(t.index, k);
    EXPECT_EQ(t.row, k % 2);
    EXPECT_EQ(std::size_t(t.pair), k / 2 % 3);
    EXPECT_EQ(std::size_t(t.map.index), k / 6);
    EXPECT_EQ(t.run_seed, runSeed(t.map, t.pair));
    EXPECT_EQ(trialIndex(b, parseTrialKey(t.key(b), b)), k);
  }
  // Both rows of a pair share the trial: poses and sensors' seed.
  EXPECT_EQ(trials[4].poses.start.x, trials[5].poses.start.x);
  EXPECT_EQ(trials[4].run_seed, trials[5].run_seed);
  EXPECT_NE(trials[4].run_seed, trials[6].run_seed);
  EXPECT_EQ(trials[7].key(b), "1:0:rrt_star_geom");
  EXPECT_EQ(trials[7].id(b), "1-0-rrt_star_geom");
  std::vector<std::vector<PosePair>> again;
  for (const MapDraw& m : maps) again.push_back(drawAdmissiblePairs(b, m, registry_));
  EXPECT_EQ(again[1][2].goal.y, pairs[1][2].goal.y);
}

TEST(Shards, EveryTrialBelongsToExactlyOneShard) {
  std::vector<TrialSpec> trials(37);
  for (std::size_t k = 0; k < trials.size(); ++k) trials[k].index = k;
  for (int n = 1; n <= 6; ++n) {
    std::vector<int> seen(trials.size(), 0);
    for (int i = 0; i < n; ++i)
      for (const TrialSpec& t :
           shardOf(trials, parseShard(std::to_string(i) + "/" + std::to_string(n)))) {
        ++seen[t.index];
        EXPECT_EQ(t.index % std::size_t(n), std::size_t(i));
      }
    for (int s : seen) EXPECT_EQ(s, 1) << "N = " << n;
  }
}

TEST(Shards, MalformedShardsAreRejected) {
  for (const char* bad : {"2/2", "-1/2", "0/0", "a/b", "1", "1/2x", "1/"})
    test::expectInputError([&] { parseShard(bad); }, {"--shard"});
  EXPECT_EQ(parseShard("3/4").index, 3);
  EXPECT_EQ(parseShard("3/4").count, 4);
}

TEST_F(TrialListTest, TrialKeysAreCheckedAgainstTheConfig) {
  const BenchConfig b = load(test::tinyBench());
  test::expectInputError([&] { parseTrialKey("0:2:hybrid", b); }, {"pair 2 is not in 0..1"});
  test::expectInputError([&] { parseTrialKey("1:0:hybrid", b); }, {"map 1 is not in 0..0"});
  test::expectInputError([&] { parseTrialKey("0:0:rrtx", b); },
                         {"no planner 'rrtx'", "hybrid, rrt_star_geom"});
  test::expectInputError([&] { parseTrialKey("0-0-hybrid", b); }, {"MAP:PAIR:PLANNER"});
  const TrialKey k = parseTrialKey("0:1:rrt_star_geom", b);
  EXPECT_EQ(trialIndex(b, k), 3u);
}

}  // namespace
}  // namespace tp::bench
