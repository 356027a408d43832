#include <gtest/gtest.h>

#include <cmath>

#include "test_pipeline.hpp"
#include "tp/geometry/arc_motion.hpp"
#include "tp/pipeline/pipeline_assembly.hpp"

namespace tp {
namespace {

// A flat, cost-free 30 m x 30 m world (no soil term, slope 0, no obstacles) unless `extra`
// changes the map.
std::string rrtStarConfig(const std::string& planner_extra = "",
                          const std::string& map_extra = "") {
  return "seed: 5\nvehicle: {include: vehicle.yaml}\n"
         "map: {type: synthetic, cells_x: 300, cells_y: 300, resolution_m: 0.1, amplitude_m: 0.0, "
         "obstacle_density: 0.0" +
         map_extra +
         "}\n"
         "cost_terms: [{type: slope}]\nprimitives: {type: dubins}\n"
         "global_planner: {type: vd_rrt_star" +
         planner_extra + "}\n";
}

PlanRequest rrtStarRequest(Pose2 start, Pose2 goal, double seconds,
                           std::uint64_t iterations = UINT64_MAX) {
  PlanRequest r;
  r.start = start;
  r.goal = goal;
  r.budget = PlanBudget(seconds, iterations);
  return r;
}

// Re-checks a returned path independently of the planner: consecutive samples must be joined by
// the arc of the sample's curvature (|kappa| <= 1/R_min), and every such piece must be
// admissible for the edge evaluator; the pieces' J adds up to the reported cost.
double recheckRrtStarPath(const AssembledPipeline& p, const PlanResult& r) {
  double cost = 0.0;
  for (std::size_t i = 0; i + 1 < r.path.size(); ++i) {
    const PathSample& a = r.path[i];
    const double ds = r.path[i + 1].s - a.s;
    EXPECT_LE(std::abs(a.curvature), 1.0 / 0.5 + 1e-9);
    const Pose2 end = advanceAlongArc(a.pose, a.curvature, ds);
    EXPECT_NEAR(end.x, r.path[i + 1].pose.x, 1e-6);
    EXPECT_NEAR(end.y, r.path[i + 1].pose.y, 1e-6);
    const auto e = p.evaluator->evaluate({a.pose, "piece", {{'S', a.curvature, ds}}});
    EXPECT_TRUE(e.admissible) << e.reason << " at s = " << a.s;
    cost += e.cost;
  }
  return cost;
}

TEST(VdRrtStar, FindsAnAdmissibleCurvatureFeasiblePath) {
  test::TempDir dir;
  AssembledPipeline p = test::assembleTestPipeline(dir, rrtStarConfig(", max_iterations: 3000"));
  const auto r = p.global_planner->plan(rrtStarRequest({3, 3, 0}, {25, 24, 1.5}, 60.0));
  ASSERT_TRUE(r.status.ok()) << r.status.message;
  EXPECT_NEAR(r.path.front().pose.x, 3.0, 1e-9);
  EXPECT_NEAR(r.path.back().pose.x, 25.0, 1e-6);
  EXPECT_NEAR(r.path.back().pose.y, 24.0, 1e-6);
  EXPECT_NEAR(recheckRrtStarPath(p, r), r.cost, 1e-6 * r.cost);
}

// Off the lattice (continuous states), RRT*'s asymptotic optimality shows: on flat cost-free
// ground the cost approaches the exact Dubins distance. On the lattice the optimum is the best
// lattice path, which can be a few percent longer (test below).
TEST(VdRrtStar, AnytimeCostNeverIncreasesAndApproachesTheDubinsDistance) {
  test::TempDir dir;
  AssembledPipeline p = test::assembleTestPipeline(
      dir, rrtStarConfig(", snap_to_lattice: false, max_iterations: 10000"));
  auto req = rrtStarRequest({3, 3, 0}, {25, 24, 1.5}, 60.0);
  std::vector<double> costs;
  req.on_improvement = [&](double, double c) { costs.push_back(c); };
  const auto r = p.global_planner->plan(req);
  ASSERT_TRUE(r.status.ok());
  for (std::size_t i = 1; i < costs.size(); ++i) EXPECT_LE(costs[i], costs[i - 1]);
  const double dubins = p.primitives->distance({3, 3, 0}, {25, 24, 1.5});
  EXPECT_GE(r.cost, dubins - 1e-9);  // J >= length >= the shortest curvature-bounded path
  EXPECT_LE(r.cost, 1.02 * dubins) << "after " << r.stats.at("iterations") << " iterations";
  ASSERT_GE(costs.size(), 2u);
  EXPECT_LT(costs.back(), costs.front());
}

TEST(VdRrtStar, TheSameSeedGivesTheSamePath) {
  test::TempDir dir;
  AssembledPipeline a = test::assembleTestPipeline(dir, rrtStarConfig(", max_iterations: 3000"));
  AssembledPipeline b = test::assembleTestPipeline(dir, rrtStarConfig(", max_iterations: 3000"));
  const auto ra = a.global_planner->plan(rrtStarRequest({3, 3, 0}, {25, 24, 1.5}, 30.0));
  const auto rb = b.global_planner->plan(rrtStarRequest({3, 3, 0}, {25, 24, 1.5}, 30.0));
  ASSERT_TRUE(ra.status.ok());
  ASSERT_EQ(ra.path.size(), rb.path.size());
  EXPECT_EQ(ra.cost, rb.cost);
  for (std::size_t i = 0; i < ra.path.size(); ++i) EXPECT_EQ(ra.path[i].pose.x, rb.path[i].pose.x);
}

TEST(VdRrtStar, TypedOutcomesForBadEndpointsAndUnreachableGoals) {
  test::TempDir dir;
  // A closed box of obstacles around the goal.
  AssembledPipeline p =
      test::assembleTestPipeline(dir, rrtStarConfig(", max_iterations: 2000"), test::boxInTheGoal);
  EXPECT_EQ(p.global_planner->plan(rrtStarRequest({-1, 3, 0}, {25, 24, 0}, 1)).status.outcome,
            PlanOutcome::start_off_map);
  EXPECT_EQ(p.global_planner->plan(rrtStarRequest({3, 3, 0}, {25, 40, 0}, 1)).status.outcome,
            PlanOutcome::goal_off_map);
  EXPECT_EQ(p.global_planner->plan(rrtStarRequest({5.05, 5.05, 0}, {25, 24, 0}, 1)).status.outcome,
            PlanOutcome::start_lethal);
  const auto r = p.global_planner->plan(rrtStarRequest({3, 3, 0}, {22, 22, 0}, 30.0));
  EXPECT_EQ(r.status.outcome, PlanOutcome::no_path) << r.status.message;
}

}  // namespace
}  // namespace tp
