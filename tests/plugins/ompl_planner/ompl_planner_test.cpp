#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "obstacle_evaluator.hpp"
#include "sim_settings.hpp"
#include "test_pipeline.hpp"
#include "tp/config/pipeline_config.hpp"
#include "tp/geometry/arc_motion.hpp"
#include "tp/pipeline/pipeline_assembly.hpp"

namespace tp {
namespace {

using ::testing::HasSubstr;

constexpr double kRMin = 0.5;

// A flat 30 m x 30 m world; `planner` is spliced into the global_planner section.
std::string omplConfig(const std::string& planner, const std::string& primitives = "dubins",
                       const std::string& map_extra = "",
                       const std::string& terms = "{type: slope}", int seed = 5) {
  return "seed: " + std::to_string(seed) +
         "\nvehicle: {include: vehicle.yaml}\n"
         "map: {type: synthetic, cells_x: 300, cells_y: 300, resolution_m: 0.1, amplitude_m: 0.0, "
         "obstacle_density: 0.0" +
         map_extra + "}\ncost_terms: [" + terms + "]\nprimitives: {type: " + primitives +
         "}\nglobal_planner: {type: ompl_planner, " + planner + "}\n";
}

PlanRequest omplRequest(Pose2 start, Pose2 goal, std::uint64_t iterations = UINT64_MAX,
                        double seconds = 120.0) {
  PlanRequest r;
  r.start = start;
  r.goal = goal;
  r.budget = PlanBudget(seconds, iterations);
  return r;
}

// Re-checks a returned path independently of the planner and of the OMPL bridge: consecutive
// samples at most 0.1 m apart, joined by the arc of the sample's curvature (|kappa| <= 1/R_min);
// every such piece admissible for `check`; returns the pieces' J summed with `price`.
double recheckOmplPath(const PlanResult& r, const EdgeEvaluator& check,
                       const EdgeEvaluator& price) {
  double cost = 0.0;
  for (std::size_t i = 0; i + 1 < r.path.size(); ++i) {
    const PathSample& a = r.path[i];
    const double ds = r.path[i + 1].s - a.s;
    EXPECT_LE(ds, 0.1 + 1e-12);
    EXPECT_LE(std::abs(a.curvature), 1.0 / kRMin + 1e-9);
    const Pose2 end = advanceAlongArc(a.pose, a.curvature, a.reverse ? -ds : ds);
    EXPECT_NEAR(end.x, r.path[i + 1].pose.x, 1e-6);
    EXPECT_NEAR(end.y, r.path[i + 1].pose.y, 1e-6);
    const Primitive piece{a.pose, "piece", {{'S', a.curvature, a.reverse ? -ds : ds}}};
    const auto e = check.evaluate(piece);
    EXPECT_TRUE(e.admissible) << e.reason << " at s = " << a.s;
    cost += price.evaluate(piece).cost;
  }
  return cost;
}

void expectEndpoints(const PlanResult& r, const Pose2& start, const Pose2& goal) {
  ASSERT_FALSE(r.path.empty());
  EXPECT_NEAR(r.path.front().pose.x, start.x, 1e-9);
  EXPECT_NEAR(r.path.front().pose.y, start.y, 1e-9);
  EXPECT_NEAR(r.path.back().pose.x, goal.x, 1e-6);
  EXPECT_NEAR(r.path.back().pose.y, goal.y, 1e-6);
  EXPECT_NEAR(std::abs(wrapAngle(r.path.back().pose.yaw - goal.yaw)), 0.0, 1e-6);
  EXPECT_NEAR(r.path.back().s, r.length_m, 1e-9);
}

// Obstacle discs and boxes on the flat world (cell indices at 0.1 m).
void addObstacles(TerrainMap& m) {
  auto& occ = m.floatLayer(layers::kOccupancy);
  for (int iy = 0; iy < 300; ++iy)
    for (int ix = 0; ix < 300; ++ix) {
      const bool wall1 = ix >= 95 && ix < 105 && iy < 200;   // x = 9.5..10.5, y < 20
      const bool wall2 = ix >= 195 && ix < 205 && iy > 100;  // x = 19.5..20.5, y > 10
      const bool disc = std::hypot(ix - 150, iy - 150) < 25;
      if (wall1 || wall2 || disc) occ(ix, iy) = 1.0f;
    }
}

const Pose2 kStart{3, 3, 0}, kGoal{26, 26, 1.5};

// Every planner on the list returns a path that the evaluator and the sampler accept, and whose
// reported cost is the evaluator's J of it. OMPL 1.5's RRT* and RRTXstatic connect each new state
// to k = 2^(d+1) e (1 + 1/d) 1.1 ln n ~ 64 ln n neighbours in SE(2) — every state of a small tree —
// and price each with J, so they get small budgets here.
struct PlannerCase {
  const char* planner;
  const char* primitives;
  const char* extra;
  std::uint64_t iterations;
};

class EveryPlanner : public ::testing::TestWithParam<PlannerCase> {};

TEST_P(EveryPlanner, ReturnsARecheckedAdmissibleCurvatureFeasiblePath) {
  const PlannerCase& c = GetParam();
  test::TempDir dir;
  AssembledPipeline p = test::assembleTestPipeline(
      dir, omplConfig(std::string("planner: ") + c.planner + c.extra, c.primitives));
  const auto r = p.global_planner->plan(omplRequest(kStart, kGoal, c.iterations));
  ASSERT_TRUE(r.status.ok()) << r.status.message;
  expectEndpoints(r, kStart, kGoal);
  EXPECT_NEAR(recheckOmplPath(r, *p.evaluator, *p.evaluator), r.cost, 1e-6 * r.cost);
  EXPECT_GE(r.cost, p.primitives->distance(kStart, kGoal) - 1e-9);  // J >= shortest path
  EXPECT_EQ(r.stats.at("terrain_admissible"), 1.0);
  // OMPL's own iteration count may be 0: PRM* reported 0 once, on a heavily loaded machine (it
  // grows its roadmap in a thread of its own, whose progress the count is). Our termination
  // condition is asked in any case.
  EXPECT_GE(r.stats.at("iterations"), 0.0);
  EXPECT_GT(r.stats.at("termination_polls"), 0.0);
  EXPECT_THAT(r.status.message, HasSubstr("OMPL"));
}

INSTANTIATE_TEST_SUITE_P(
    OmplPlanners, EveryPlanner,
    ::testing::Values(PlannerCase{"RRTstar", "dubins", ", allow_asymmetric: true", 300},
                      PlannerCase{"InformedRRTstar", "dubins", ", allow_asymmetric: true", 300},
                      PlannerCase{"SORRTstar", "dubins", ", allow_asymmetric: true", 300},
                      PlannerCase{"BITstar", "dubins", "", 3000},
                      PlannerCase{"ABITstar", "dubins", "", 3000},
                      PlannerCase{"RRT", "dubins", "", 3000},
                      PlannerCase{"RRTstar", "reeds_shepp", "", 300},
                      PlannerCase{"RRTXstatic", "reeds_shepp", "", 300},
                      PlannerCase{"PRMstar", "reeds_shepp", "", 3000},
                      PlannerCase{"LazyPRMstar", "reeds_shepp", "", 3000}),
    [](const auto& info) { return std::string(info.param.planner) + "_" + info.param.primitives; });

TEST(OmplPlanner, PlansAroundObstaclesAndReportsTheTree) {
  test::TempDir dir;
  AssembledPipeline p =
      test::assembleTestPipeline(dir, omplConfig("planner: BITstar"), addObstacles);
  auto req = omplRequest(kStart, kGoal, 4000);
  req.record_tree = true;
  const auto r = p.global_planner->plan(req);
  ASSERT_TRUE(r.status.ok()) << r.status.message;
  expectEndpoints(r, kStart, kGoal);
  EXPECT_NEAR(recheckOmplPath(r, *p.evaluator, *p.evaluator), r.cost, 1e-6 * r.cost);
  // The walls force a detour far longer than the free-space distance.
  EXPECT_GT(r.length_m, 1.3 * p.primitives->distance(kStart, kGoal));
  ASSERT_GT(r.tree.size(), 10u);
  for (const Primitive& e : r.tree)
    for (const PrimitiveSegment& s : e.segments) EXPECT_LE(std::abs(s.curvature), 1 / kRMin + 1e-9);
}

TEST(OmplPlanner, BitStarReportsTheNameOmplUses) {
  test::TempDir dir;
  AssembledPipeline p = test::assembleTestPipeline(dir, omplConfig("planner: BITstar"));
  const auto r = p.global_planner->plan(omplRequest(kStart, kGoal, 500));
  ASSERT_TRUE(r.status.ok()) << r.status.message;
  EXPECT_EQ(r.stats.count("planner:kBITstar"), 1u);
  EXPECT_THAT(r.status.message, HasSubstr("kBITstar (configured as 'BITstar')"));
}

TEST(OmplPlanner, AnytimeCostNeverIncreasesAndEndsAtTheReturnedCost) {
  test::TempDir dir;
  AssembledPipeline p =
      test::assembleTestPipeline(dir, omplConfig("planner: BITstar"), addObstacles);
  auto req = omplRequest(kStart, kGoal, 6000);
  std::vector<double> costs;
  req.on_improvement = [&](double, double c) { costs.push_back(c); };
  const auto r = p.global_planner->plan(req);
  ASSERT_TRUE(r.status.ok()) << r.status.message;
  ASSERT_GE(costs.size(), 2u);
  for (std::size_t i = 1; i < costs.size(); ++i) EXPECT_LT(costs[i], costs[i - 1]);
  // With the terrain objective, OMPL's bookkeeping of J and our re-check of it agree.
  EXPECT_NEAR(costs.back(), r.cost, 1e-9 * r.cost);
  EXPECT_NEAR(r.stats.at("objective_cost"), r.cost, 1e-9 * r.cost);
  EXPECT_EQ(r.stats.at("first_solution_cost"), costs.front());
  EXPECT_EQ(r.stats.at("improvements"), double(costs.size()));
}

TEST(OmplPlanner, StopsAtTheFirstSolutionWhenAsked) {
  test::TempDir dir;
  for (const char* planner :
       {"planner: RRTstar, allow_asymmetric: true, objective: path_length", "planner: BITstar"}) {
    SCOPED_TRACE(planner);
    AssembledPipeline p = test::assembleTestPipeline(dir, omplConfig(planner), addObstacles);
    auto req = omplRequest(kStart, kGoal, 20000);
    req.stop_at_first_solution = true;
    const auto r = p.global_planner->plan(req);
    ASSERT_TRUE(r.status.ok()) << r.status.message;
    EXPECT_LT(r.stats.at("termination_polls"), 20000.0);
    EXPECT_EQ(r.stats.at("improvements"), 1.0);
  }
}

// --- Determinism ---------------------------------------------------------------------------

void expectSamePoses(const PlanResult& a, const PlanResult& b) {
  ASSERT_TRUE(a.status.ok() && b.status.ok()) << a.status.message << b.status.message;
  ASSERT_EQ(a.path.size(), b.path.size());
  EXPECT_EQ(a.cost, b.cost);
  for (std::size_t i = 0; i < a.path.size(); ++i) {
    EXPECT_EQ(a.path[i].pose.x, b.path[i].pose.x);
    EXPECT_EQ(a.path[i].pose.y, b.path[i].pose.y);
    EXPECT_EQ(a.path[i].pose.yaw, b.path[i].pose.yaw);
  }
}

TEST(OmplPlanner, TheSameSeedAndIterationBudgetGiveBitIdenticalPaths) {
  for (const char* planner :
       {"planner: RRTstar, allow_asymmetric: true, objective: path_length", "planner: BITstar"}) {
    SCOPED_TRACE(planner);
    test::TempDir dir;
    AssembledPipeline a = test::assembleTestPipeline(dir, omplConfig(planner), addObstacles);
    AssembledPipeline b = test::assembleTestPipeline(dir, omplConfig(planner), addObstacles);
    const auto ra = a.global_planner->plan(omplRequest(kStart, kGoal, 1500));
    const auto rb = b.global_planner->plan(omplRequest(kStart, kGoal, 1500));
    expectSamePoses(ra, rb);
    // A second query on the same instance starts from the same seed too.
    expectSamePoses(ra, a.global_planner->plan(omplRequest(kStart, kGoal, 1500)));
    // And the seed matters: another one samples another tree.
    AssembledPipeline c = test::assembleTestPipeline(
        dir, omplConfig(planner, "dubins", "", "{type: slope}", 6), addObstacles);
    const auto rc = c.global_planner->plan(omplRequest(kStart, kGoal, 1500));
    ASSERT_TRUE(rc.status.ok());
    EXPECT_NE(rc.cost, ra.cost);
  }
}

// --- Configuration errors ------------------------------------------------------------------

std::string configureError(const std::string& text) {
  test::TempDir dir;
  try {
    test::assembleTestPipeline(dir, text);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(OmplPlanner, RrtxStaticOnDubinsIsRefusedUnlessAllowed) {
  const std::string e = configureError(omplConfig("planner: RRTXstatic"));
  EXPECT_THAT(e, HasSubstr("RRTXstatic assumes that a motion valid one way is valid the other"));
  EXPECT_THAT(e, HasSubstr("allow_asymmetric"));
  EXPECT_EQ(configureError(omplConfig("planner: RRTXstatic, allow_asymmetric: true")), "");
  EXPECT_EQ(configureError(omplConfig("planner: RRTXstatic", "reeds_shepp")), "");  // symmetric
  EXPECT_THAT(configureError(omplConfig("planner: PRMstar")), HasSubstr("PRMstar assumes"));
}

TEST(OmplPlanner, UnknownPlannerNamesListTheKnownOnes) {
  // Through the config: the schema lists the choices.
  EXPECT_THAT(configureError(omplConfig("planner: RRTstr")),
              HasSubstr("one of: RRT, RRTstar, InformedRRTstar, SORRTstar, RRTXstatic, BITstar, "
                        "ABITstar, PRMstar, LazyPRMstar; did you mean 'RRTstar'?"));
  // Straight to configure(), past the schema: the plugin lists them itself.
  test::TempDir dir;
  AssembledPipeline p = test::assembleTestPipeline(dir, omplConfig("planner: BITstar"));
  PluginRegistry registry;
  registry.addDirectory(test::pluginDir());
  auto planner = registry.create<GlobalPlanner>("ompl_planner");
  PlannerContext c;
  c.params =
      ParamValues::defaultsOf(registry.find(PluginKind::global_planner, "ompl_planner")->params);
  c.params.set("planner", std::string("FancyRRT"));
  c.map = p.map.get(), c.primitives = p.primitives.get(), c.evaluator = p.evaluator.get();
  try {
    planner->configure(c);
    ADD_FAILURE() << "an unknown planner was accepted";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("unknown OMPL planner 'FancyRRT' (known: RRT, RRTstar"));
    EXPECT_THAT(e.what(), HasSubstr("LazyPRMstar"));
  }
}

TEST(OmplPlanner, UnknownOrBadPlannerParamsNameTheKeyAndListTheParameters) {
  const std::string unknown =
      configureError(omplConfig("planner: BITstar, planner_params: {samples_per_btch: 50}"));
  // (BIT* renames itself to kBITstar only in setup(), after its parameters are set.)
  EXPECT_THAT(unknown, HasSubstr("planner_params.samples_per_btch: BITstar has no parameter "
                                 "'samples_per_btch'; did you mean 'samples_per_batch'?"));
  EXPECT_THAT(unknown, HasSubstr("samples_per_batch (unsigned int, 1:1:1000000)"));
  EXPECT_THAT(unknown, HasSubstr("rewire_factor (number"));
  const std::string bad = configureError(
      omplConfig("planner: RRTstar, allow_asymmetric: true, planner_params: {range: 5m}"));
  EXPECT_THAT(bad, HasSubstr("planner_params.range: '5m' is not a valid number for RRTstar's "
                             "parameter 'range'"));
  EXPECT_THAT(bad, HasSubstr("delay_collision_checking (bool, 0,1)"));
  EXPECT_THAT(configureError(omplConfig(
                  "planner: RRTstar, allow_asymmetric: true, planner_params: {tree_pruning: 2}")),
              HasSubstr("'2' is not a valid bool"));
  EXPECT_THAT(configureError(omplConfig("planner: RRTstar, planner_params: {range: {a: 1}}")),
              HasSubstr("planner_params.range: expected a scalar value"));
  EXPECT_EQ(configureError(omplConfig("planner: RRTstar, allow_asymmetric: true, "
                                      "planner_params: {range: 2.5, tree_pruning: true}")),
            "");
}

TEST(OmplPlanner, PlannerParamsReachThePlanner) {
  test::TempDir dir;
  // A range of 0.3 m makes every extension short: many more states for the same distance.
  AssembledPipeline small = test::assembleTestPipeline(
      dir, omplConfig("planner: RRT, planner_params: {range: 0.3, goal_bias: 0.2}"));
  AssembledPipeline large =
      test::assembleTestPipeline(dir, omplConfig("planner: RRT, planner_params: {range: 8}"));
  const auto rs = small.global_planner->plan(omplRequest(kStart, kGoal, 20000));
  const auto rl = large.global_planner->plan(omplRequest(kStart, kGoal, 20000));
  ASSERT_TRUE(rs.status.ok() && rl.status.ok());
  EXPECT_GT(rs.stats.at("path_states"), 3 * rl.stats.at("path_states"));
}

TEST(OmplPlanner, TerrainObjectiveWithObstacleOnlyValidityIsRefused) {
  EXPECT_THAT(configureError(omplConfig("planner: BITstar, validity: obstacles_only")),
              HasSubstr("objective: path_length"));
}

// --- Outcomes ------------------------------------------------------------------------------

TEST(OmplPlanner, TypedOutcomesForBadEndpointsAndUnreachableGoals) {
  test::TempDir dir;
  AssembledPipeline p =
      test::assembleTestPipeline(dir, omplConfig("planner: BITstar"), test::boxInTheGoal);
  auto outcome = [&](Pose2 s, Pose2 g) {
    return p.global_planner->plan(omplRequest(s, g, 1500)).status.outcome;
  };
  EXPECT_EQ(outcome({-1, 3, 0}, {25, 24, 0}), PlanOutcome::start_off_map);
  EXPECT_EQ(outcome({3, 3, 0}, {25, 40, 0}), PlanOutcome::goal_off_map);
  EXPECT_EQ(outcome({5.05, 5.05, 0}, {25, 24, 0}), PlanOutcome::start_lethal);
  EXPECT_EQ(outcome({3, 3, 0}, {5.05, 5.05, 0}), PlanOutcome::goal_lethal);
  const auto r = p.global_planner->plan(omplRequest({3, 3, 0}, {22, 22, 0}, 1500));
  EXPECT_EQ(r.status.outcome, PlanOutcome::no_path) << r.status.message;
  EXPECT_THAT(r.status.message, HasSubstr("no path found within the budget of 1500 iterations"));
  const auto t = p.global_planner->plan(omplRequest({3, 3, 0}, {22, 22, 0}, UINT64_MAX, 0.2));
  EXPECT_EQ(t.status.outcome, PlanOutcome::timed_out) << t.status.message;
}

// RRTXstatic on Dubins, allowed: it marks the reverse of each edge it inserts as checked, and on
// this map that shows — its paths cross obstacles. The plugin's re-check catches that and
// reports no_path, never a success.
TEST(OmplPlanner, RrtxStaticOnDubinsNeverReportsAnInvalidPathAsSuccess) {
  int rejected = 0;
  for (int seed = 1; seed <= 4; ++seed) {
    SCOPED_TRACE(seed);
    test::TempDir dir;
    AssembledPipeline p =
        test::assembleTestPipeline(dir,
                                   omplConfig("planner: RRTXstatic, allow_asymmetric: true, "
                                              "objective: path_length, validity: obstacles_only",
                                              "dubins", "", "{type: slope}", seed),
                                   addObstacles);
    const auto r = p.global_planner->plan(omplRequest(kStart, kGoal, 3000));
    if (r.status.ok()) {
      recheckOmplPath(r, *p.evaluator, *p.evaluator);  // a success must be valid
    } else {
      EXPECT_EQ(r.status.outcome, PlanOutcome::no_path);
      EXPECT_TRUE(r.path.empty());
      EXPECT_THAT(r.status.message, HasSubstr("OMPL RRTXstatic returned a path that fails the "
                                              "re-check, so it is not used: edge "));
      EXPECT_THAT(r.status.message, HasSubstr("is not drivable: the body collides"));
      EXPECT_THAT(r.status.message, HasSubstr("allow_asymmetric is set"));
      ++rejected;
    }
  }
  // OMPL 1.5.2 does return invalid paths here (every seed, when this was written): the trap is
  // real, and the re-check is what stands between it and the vehicle.
  EXPECT_GT(rejected, 0);
}

// The same query with RRT* (directed in practice: it checks and prices each edge the way it is
// driven), for contrast: valid paths.
TEST(OmplPlanner, RrtStarOnDubinsReturnsValidPathsWhereRrtxStaticDoesNot) {
  test::TempDir dir;
  AssembledPipeline p =
      test::assembleTestPipeline(dir,
                                 omplConfig("planner: RRTstar, allow_asymmetric: true, objective: "
                                            "path_length, validity: obstacles_only",
                                            "dubins", "", "{type: slope}", 1),
                                 addObstacles);
  const auto r = p.global_planner->plan(omplRequest(kStart, kGoal, 3000));
  ASSERT_TRUE(r.status.ok()) << r.status.message;
  expectEndpoints(r, kStart, kGoal);
  EXPECT_NEAR(recheckOmplPath(r, *p.evaluator, *p.evaluator), r.cost, 1e-6 * r.cost);
}

// --- The geometric baseline against the terrain objective -----------------------------------

// Pavement everywhere, and a patch of gravel (soft for the Jackal-sized test car: C_soil ~0.67
// on the upper bound, not lethal) across the straight line from the start to the goal (x 10..20
// m, y 12..18 m): a detour around it is ~1.6 m longer than the 24 m straight line, while
// crossing it costs lambda_soil C_soil per metre over 10 m.
void softPatch(TerrainMap& m) {
  auto& labels = m.addLabelLayer(layers::kSoilLabel);
  labels.legend = {"pavement", "gravel"};
  for (int iy = 0; iy < 300; ++iy)
    for (int ix = 0; ix < 300; ++ix)
      labels(ix, iy) = (ix >= 100 && ix < 200 && iy >= 120 && iy < 180) ? 1 : 0;
}

bool insidePatch(const Pose2& p) { return p.x > 10 && p.x < 20 && p.y > 12 && p.y < 18; }

TEST(OmplPlanner, GeometricBaselineCrossesTheSoftPatchThatTheTerrainObjectiveAvoids) {
  const std::string soil = "{type: soil_bekker, table: " + test::sourceDir() +
                           "/configs/soils/paper.yaml}, {type: slope}";
  test::TempDir dir;
  AssembledPipeline terrain = test::assembleTestPipeline(
      dir, omplConfig("planner: BITstar", "dubins", "", soil), softPatch);
  AssembledPipeline geometric = test::assembleTestPipeline(
      dir,
      omplConfig("planner: BITstar, objective: path_length, validity: obstacles_only", "dubins", "",
                 soil),
      softPatch);
  // The crafted map is what the test says it is: soft (priced) but not lethal in the patch,
  // nearly free outside it.
  const auto metre = [&](double x, double y) {
    return terrain.evaluator->evaluate({{x, y, 0.0}, "S", {{'S', 0.0, 1.0}}});
  };
  ASSERT_TRUE(metre(15, 15).admissible) << metre(15, 15).reason;
  ASSERT_GT(metre(15, 15).cost, 1.3);
  ASSERT_LT(metre(5, 5).cost, 1.1);

  const Pose2 s{3, 15, 0}, g{27, 15, 0};
  const auto rt = terrain.global_planner->plan(omplRequest(s, g, 3000));
  const auto rg = geometric.global_planner->plan(omplRequest(s, g, 3000));
  ASSERT_TRUE(rt.status.ok()) << rt.status.message;
  ASSERT_TRUE(rg.status.ok()) << rg.status.message;
  const auto crossing = [](const PlanResult& r) {
    return std::count_if(r.path.begin(), r.path.end(),
                         [](const PathSample& q) { return insidePatch(q.pose); });
  };
  // Samples are 0.05 m apart: the baseline drives the patch's 10 m, the terrain path at most
  // clips a corner (< 0.5 m).
  EXPECT_GT(crossing(rg), 150);
  EXPECT_LE(crossing(rt), 10);
  EXPECT_LT(rg.length_m, rt.length_m);
  // Both costs are the terrain J of the path, so they compare: the baseline's is higher.
  EXPECT_GT(rg.cost, rt.cost);
  // Independent re-checks (the patch is not lethal, so both paths pass the terrain evaluator).
  EXPECT_NEAR(recheckOmplPath(rt, *terrain.evaluator, *terrain.evaluator), rt.cost, 1e-6 * rt.cost);
  EXPECT_NEAR(recheckOmplPath(rg, *geometric.evaluator, *geometric.evaluator), rg.cost,
              1e-6 * rg.cost);
}

// --- The shipped baseline configs ----------------------------------------------------------

TEST(OmplPlannerConfigs, BaselinesLoadWithTheirLabelsAndPlan) {
  struct Case {
    const char* file;
    const char* label;
  };
  for (const Case c : {Case{"rrt_star_geometric.yaml", "RRTstar geometric (OMPL)"},
                       Case{"rrtx.yaml", "RRTXstatic (OMPL)"}}) {
    SCOPED_TRACE(c.file);
    PluginRegistry registry;
    registry.addDirectory(test::pluginDir());
    // The shipped configs are tplan's: they carry the simulator's sections too.
    const PipelineConfig config = loadPipelineConfig(
        test::sourceDir() + "/configs/planners/" + c.file, registry, sim::simSections());
    ASSERT_TRUE(config.global_planner.has_value());
    EXPECT_EQ(config.global_planner->name, c.label);
    EXPECT_EQ(config.global_planner->params.string("validity"), "obstacles_only");
    EXPECT_EQ(config.global_planner->params.string("objective"), "path_length");
    EXPECT_EQ(config.primitives->type, "dubins");
    AssembledPipeline p = assemblePipeline(config, registry);
    const auto r = p.global_planner->plan(omplRequest(*config.start, *config.goal, 3000));
    // On the default world the baseline may or may not connect in 3000 iterations, but it must
    // end in a typed outcome, and a success must be a valid path — collision-free, which is all
    // the baseline checks (its terrain J may be +inf).
    if (r.status.ok()) {
      expectEndpoints(r, *config.start, *config.goal);
      EXPECT_GE(r.length_m, 83.0);
      plugins::ObstacleEvaluator obstacles(*p.map, config.vehicle);
      recheckOmplPath(r, obstacles.evaluator(), obstacles.evaluator());
    } else {
      EXPECT_TRUE(r.status.outcome == PlanOutcome::no_path) << r.status.message;
    }
  }
}

}  // namespace
}  // namespace tp
