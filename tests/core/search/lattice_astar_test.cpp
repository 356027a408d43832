#include "tp/search/lattice_astar.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <random>

#include "test_pipeline.hpp"
#include "tp/motion/lattice_generator.hpp"

namespace tp::search {
namespace {

constexpr double kBlocked = std::numeric_limits<double>::infinity();

// Integer edge costs >= the Euclidean length (so the heuristic is admissible and every g is an
// exact integer: the two searches' optima compare with ==): ceil(length) plus the weight of the
// position the edge ends on; +inf is an obstacle.
struct IntegerCosts {
  std::map<std::pair<int, int>, double> weight;
  double operator()(const LatticeState& s, const LatticePrimitive& p) const {
    auto it = weight.find({s.ix + p.dx, s.iy + p.dy});
    return std::ceil(p.length() - 1e-9) + (it == weight.end() ? 0.0 : it->second);
  }
};

// The path is a chain of the lattice's own edges from the start to the goal it names, and its
// edges sum to the cost reported (the goal's terminal added).
void expectConsistentPath(const LatticeOracleResult& r, const LatticeEdgeCost& cost,
                          const std::vector<LatticeGoal>& goals, const LatticeState& start) {
  ASSERT_EQ(r.states.size(), r.primitives.size() + 1);
  EXPECT_EQ(r.states.front(), start);
  double sum = 0.0;
  for (std::size_t i = 0; i < r.primitives.size(); ++i) {
    const LatticePrimitive& p = *r.primitives[i];
    ASSERT_EQ(p.start_heading, r.states[i].heading);
    ASSERT_EQ((LatticeState{r.states[i].ix + p.dx, r.states[i].iy + p.dy, p.end_heading}),
              r.states[i + 1]);
    sum += cost(r.states[i], p);
  }
  ASSERT_LT(r.goal, goals.size());
  EXPECT_EQ(r.states.back(), goals[r.goal].state);
  EXPECT_DOUBLE_EQ(sum + goals[r.goal].terminal, r.cost);
}

TEST(LatticeAStar, FindsTheBoostDijkstraOptimumOnRandomLatticesWithObstaclesAndTerminals) {
  std::mt19937 rng(77);
  int found = 0, unreachable = 0;
  for (int trial = 0; trial < 40; ++trial) {
    const StateLattice lattice = generateLattice({1.0, trial % 3 ? 16 : 8, 1}, 2.0, trial % 4 == 0);
    std::uniform_int_distribution<int> coord(-8, 8), heading(0, lattice.headings().size() - 1);
    auto randomState = [&] { return LatticeState{coord(rng), coord(rng), heading(rng)}; };
    IntegerCosts cost;
    for (int k = 0; k < 25; ++k) cost.weight[{coord(rng), coord(rng)}] = rng() % 3 ? kBlocked : 5.0;
    const LatticeState start = randomState();
    std::vector<LatticeGoal> goals;
    for (int k = 1 + trial % 3; k > 0; --k) goals.push_back({randomState(), double(rng() % 12)});
    const LatticeRegion region = [](const LatticeState& s) {
      return std::abs(s.ix) <= 14 && std::abs(s.iy) <= 14;
    };
    const auto reference = latticeDijkstra(lattice, std::cref(cost), start, goals, region);
    const auto astar = latticeAStar(lattice, std::cref(cost), start, goals, region);
    const auto plain = latticeAStar(lattice, std::cref(cost), start, goals, region, 0.0);
    ASSERT_EQ(astar.found(), reference.found()) << "trial " << trial;
    if (!reference.found()) {
      ++unreachable;
      continue;
    }
    ++found;
    EXPECT_EQ(astar.cost, reference.cost) << "trial " << trial;
    EXPECT_EQ(plain.cost, reference.cost) << "trial " << trial;
    expectConsistentPath(astar, std::cref(cost), goals, start);
  }
  EXPECT_GT(found, 20);       // the comparison ran on many reachable cases
  EXPECT_GT(unreachable, 0);  // ... and on some where the obstacles wall the goals off
}

TEST(LatticeAStar, MatchesTheDijkstraOracleWithTheEdgeEvaluatorOnPerlinTerrain) {
  const test::TempDir dir;
  const AssembledPipeline p = test::assembleTestPipeline(
      dir,
      "seed: 5\nvehicle: {include: vehicle.yaml}\n"
      "map: {type: synthetic, cells_x: 200, cells_y: 200, resolution_m: 0.1, amplitude_m: 0.5, "
      "wavelength_m: 8.0, obstacle_density: 0.03}\n"
      "cost_terms: [{type: slope}, {type: attitude}]\nprimitives: {type: dubins}\n");
  const StateLattice& l = p.primitives->lattice();
  const LatticeState start = l.nearestState({3.0, 3.0, 0.5});
  const std::vector<LatticeGoal> goals{{l.nearestState({16.0, 15.0, 1.2}), 0.0}};
  const LatticeRegion region = [&](const LatticeState& s) {
    const Pose2 q = l.pose(s);
    return q.x > 1.0 && q.y > 1.0 && q.x < 19.0 && q.y < 19.0;
  };
  const auto reference = latticeDijkstra(l, *p.evaluator, start, goals, region);
  const auto astar = latticeAStar(l, *p.evaluator, start, goals, region);
  ASSERT_TRUE(reference.found());
  ASSERT_TRUE(astar.found());
  // Real-valued J: the same optimum up to the order the sums were formed in.
  EXPECT_NEAR(astar.cost, reference.cost, 1e-9 * reference.cost);
  expectConsistentPath(
      astar,
      [&](const LatticeState& s, const LatticePrimitive& q) {
        return p.evaluator->evaluate(l.motion(s, q)).cost;
      },
      goals, start);
  EXPECT_LT(astar.edges, reference.edges);  // the point of it: fewer edges priced
}

TEST(LatticeAStar, NothingWhenTheStartIsOutsideTheRegionOrThereAreNoGoals) {
  const StateLattice lattice = generateLattice({1.0, 16, 1}, 2.0, false);
  IntegerCosts cost;
  const LatticeRegion small = [](const LatticeState& s) { return std::abs(s.ix) <= 2; };
  EXPECT_FALSE(
      latticeAStar(lattice, std::cref(cost), {5, 0, 0}, {{{0, 0, 0}, 0.0}}, small).found());
  EXPECT_FALSE(latticeAStar(lattice, std::cref(cost), {0, 0, 0}, {}, small).found());
  const auto here = latticeAStar(lattice, std::cref(cost), {0, 0, 0}, {{{0, 0, 0}, 3.0}}, small);
  ASSERT_TRUE(here.found());
  EXPECT_EQ(here.cost, 3.0);  // the start is a goal: only its terminal
  EXPECT_EQ(here.states.size(), 1u);
}

}  // namespace
}  // namespace tp::search
