#include <gtest/gtest.h>

#include <cmath>

#include "backbone_goals.hpp"
#include "lattice_dstar_lite.hpp"
#include "test_pipeline.hpp"
#include "test_support.hpp"
#include "tp/motion/primitive_sampler.hpp"
#include "tp/pipeline/pipeline_assembly.hpp"
#include "tp/search/lattice_oracle.hpp"

namespace tp {
namespace {

constexpr double kHorizon = 7.0;

// A 30 m x 30 m synthetic world with gentle Perlin relief (so J varies from edge to edge), the
// slope cost term, Dubins primitives on the default 0.5 m x 16 heading lattice, VD-D* Lite.
std::string repairConfig(const std::string& repairer_extra = "") {
  return "seed: 3\nvehicle: {include: vehicle.yaml}\n"
         "map: {type: synthetic, cells_x: 300, cells_y: 300, resolution_m: 0.1, amplitude_m: 0.4, "
         "wavelength_m: 12.0, obstacle_density: 0.0}\n"
         "cost_terms: [{type: slope}]\nprimitives: {type: dubins}\n"
         "local_repairer: {type: vd_dstar_lite, horizon_m: " +
         std::to_string(kHorizon) + repairer_extra + "}\n";
}

// The backbone: a straight line along +x at y = 15 m, sampled every 5 cm, so that every 0.5 m
// it passes a lattice state (heading 0).
Path straightBackbone(double x0, double x1) {
  return samplePrimitive({{x0, 15.0, 0.0}, "S", {{'S', 0.0, x1 - x0}}, 0.0}, 0.05);
}

// Places obstacles (occupancy 1) on the cells of [x0, x1] x [y0, y1] and lets the pipeline
// recompute the costs; returns the changed regions as the repairer receives them.
std::vector<CellRegion> addObstacle(AssembledPipeline& p, double x0, double y0, double x1,
                                    double y1, float value = 1.0f) {
  const GridGeometry& g = p.map->geometry();
  const CellRegion r = g.regionOf({x0, y0}, {x1, y1});
  auto& occ = p.map->floatLayer(layers::kOccupancy);
  for (int iy = r.iy0; iy < r.iy1; ++iy)
    for (int ix = r.ix0; ix < r.ix1; ++ix) occ(ix, iy) = value;
  p.map->markDirty(layers::kOccupancy, r);
  std::vector<CellRegion> changed = distinctRegions(applyMapChanges(p));
  changed.push_back(r);
  return changed;
}

// J of the straight backbone from x to its end, priced independently of the repairer.
double backboneToGo(const AssembledPipeline& p, double x, double x_end) {
  if (x_end - x < 1e-9) return 0.0;
  return p.evaluator->evaluate({{x, 15.0, 0.0}, "S", {{'S', 0.0, x_end - x}}, 0.0}).cost;
}

// The oracle's answer for a repair from `start` with the window of the repairer's search
// (centred on `centre`): every backbone lattice state at or ahead of the vehicle is a goal.
search::LatticeOracleResult oracle(const AssembledPipeline& p, const LatticeState& start,
                                   const Pose2& centre, double x_vehicle, double x_end) {
  const StateLattice& l = p.primitives->lattice();
  std::vector<search::LatticeGoal> goals;
  for (int ix = int(std::ceil(x_vehicle / l.resolution() - 1e-9));
       ix * l.resolution() <= x_end + 1e-9; ++ix) {
    const double to_go = backboneToGo(p, ix * l.resolution(), x_end);
    if (to_go < INFINITY)
      goals.push_back({{ix, int(std::lround(15.0 / l.resolution())), 0}, to_go});
  }
  return search::latticeDijkstra(l, *p.evaluator, start, goals, [&](const LatticeState& s) {
    return std::hypot(s.ix * l.resolution() - centre.x, s.iy * l.resolution() - centre.y) <=
           kHorizon;
  });
}

// Re-checks a detour independently: consecutive samples joined by the arc of the sample's
// curvature (|kappa| <= 1/R_min), every piece admissible for the evaluator; returns their J.
double recheckRepairedPath(const AssembledPipeline& p, const Path& path) {
  double cost = 0.0;
  for (std::size_t i = 0; i + 1 < path.size(); ++i) {
    const PathSample& a = path[i];
    const double ds = path[i + 1].s - a.s;
    EXPECT_LE(ds, 0.1 + 1e-12);
    EXPECT_LE(std::abs(a.curvature), 1.0 / 0.5 + 1e-9);
    const double u = a.reverse ? -ds : ds;
    const Pose2 end = advanceAlongArc(a.pose, a.curvature, u);
    EXPECT_NEAR(end.x, path[i + 1].pose.x, 1e-6);
    EXPECT_NEAR(end.y, path[i + 1].pose.y, 1e-6);
    EXPECT_NEAR(wrapAngle(end.yaw - path[i + 1].pose.yaw), 0.0, 1e-6);
    const auto e = p.evaluator->evaluate({a.pose, "piece", {{'S', a.curvature, u}}, 0.0});
    EXPECT_TRUE(e.admissible) << e.reason << " at s = " << a.s;
    cost += e.cost;
  }
  return cost;
}

void expectSamePose(const Pose2& a, const Pose2& b, const char* what) {
  EXPECT_NEAR(a.x, b.x, 1e-6) << what;
  EXPECT_NEAR(a.y, b.y, 1e-6) << what;
  EXPECT_NEAR(wrapAngle(a.yaw - b.yaw), 0.0, 1e-6) << what;
}

RepairRequest at(const Pose2& vehicle) {
  RepairRequest r;
  r.vehicle = vehicle;
  return r;
}

// restart_fraction 1: the search is reused whatever the change (the incremental path).
const std::string kIncremental = ", restart_fraction: 1";

TEST(VdDStarLite, DetourAroundANewObstacleIsOptimalAdmissibleAndRejoinsTheBackbone) {
  test::TempDir dir;
  AssembledPipeline p = test::assembleTestPipeline(dir, repairConfig(kIncremental));
  const Path backbone = straightBackbone(3.0, 27.0);
  ASSERT_TRUE(std::isfinite(backboneToGo(p, 3.0, 27.0))) << "the backbone must start drivable";
  p.local_repairer->setBackbone(backbone, backbone.back().pose);
  const Pose2 vehicle{6.0, 15.0, 0.0};
  const RepairResult before = p.local_repairer->repair(at(vehicle));
  ASSERT_TRUE(before.status.ok()) << before.status.message;

  // A 0.3 m post on the backbone 4 m ahead.
  const auto changed = addObstacle(p, 9.85, 14.85, 10.15, 15.15);
  ASSERT_FALSE(std::isfinite(backboneToGo(p, 6.0, 27.0)));
  p.local_repairer->onMapUpdate(changed);
  const RepairResult r = p.local_repairer->repair(at(vehicle));
  ASSERT_TRUE(r.status.ok()) << r.status.message;
  EXPECT_GT(r.stats.at("updated_edges"), 0.0);
  EXPECT_EQ(r.stats.at("restarted"), 0.0);

  const StateLattice& l = p.primitives->lattice();
  const auto o = oracle(p, l.nearestState(vehicle), vehicle, vehicle.x, 27.0);
  ASSERT_TRUE(o.found());
  EXPECT_NEAR(r.stats.at("total_cost"), o.cost, 1e-9 * o.cost);
  // The detour itself: admissible everywhere, curvature-feasible, J as reported.
  const double j = recheckRepairedPath(p, r.detour);
  EXPECT_NEAR(j, r.cost, 1e-9 * r.cost);
  // Splice points: it starts on the vehicle and ends on the backbone beyond the post, with the
  // backbone's heading.
  expectSamePose(r.detour.front().pose, vehicle, "start");
  ASSERT_LT(r.rejoin_index, backbone.size());
  expectSamePose(r.detour.back().pose, backbone[r.rejoin_index].pose, "rejoin");
  EXPECT_GT(backbone[r.rejoin_index].pose.x, 10.15);
  EXPECT_NEAR(r.stats.at("rejoin_cost_to_go"),
              backboneToGo(p, backbone[r.rejoin_index].pose.x, 27.0), 1e-9 * o.cost);
}

TEST(VdDStarLite, SuccessiveRepairsReuseTheSearchAndStayOptimal) {
  test::TempDir dir;
  AssembledPipeline p = test::assembleTestPipeline(dir, repairConfig(kIncremental));
  const Path backbone = straightBackbone(3.0, 27.0);
  p.local_repairer->setBackbone(backbone, backbone.back().pose);
  const Pose2 centre{6.0, 15.0, 0.0};
  p.local_repairer->onMapUpdate(addObstacle(p, 9.85, 14.85, 10.15, 15.15));
  RepairResult r = p.local_repairer->repair(at(centre));
  ASSERT_TRUE(r.status.ok()) << r.status.message;
  const StateLattice& l = p.primitives->lattice();
  // Drive along the detour for a few lattice states; a second post appears beside the first.
  Pose2 vehicle = r.detour[std::min<std::size_t>(20, r.detour.size() - 1)].pose;
  vehicle = l.pose(l.nearestState(vehicle));
  p.local_repairer->onMapUpdate(addObstacle(p, 9.85, 15.35, 10.15, 15.9));
  const double first_expansions = r.stats.at("expansions");
  r = p.local_repairer->repair(at(vehicle));
  ASSERT_TRUE(r.status.ok()) << r.status.message;
  EXPECT_EQ(r.stats.at("restarted"), 0.0);
  EXPECT_LT(r.stats.at("expansions"), first_expansions);
  const auto o = oracle(p, l.nearestState(vehicle), centre, vehicle.x, 27.0);
  ASSERT_TRUE(o.found());
  EXPECT_NEAR(r.stats.at("total_cost"), o.cost, 1e-9 * o.cost);
  EXPECT_NEAR(recheckRepairedPath(p, r.detour), r.cost, 1e-9 * r.cost);
  expectSamePose(r.detour.back().pose, backbone[r.rejoin_index].pose, "rejoin");
  // The obstacle goes away again: the repair finds the backbone itself (an empty detour costs
  // nothing more than the backbone from the nearest state ahead).
  p.local_repairer->onMapUpdate(addObstacle(p, 9.85, 14.85, 10.15, 15.9, 0.0f));
  r = p.local_repairer->repair(at(vehicle));
  ASSERT_TRUE(r.status.ok());
  const auto o2 = oracle(p, l.nearestState(vehicle), centre, vehicle.x, 27.0);
  EXPECT_NEAR(r.stats.at("total_cost"), o2.cost, 1e-9 * o2.cost);
}

// A change under most of the searched vertices: re-pricing them would cost more than a fresh
// search, which is then what the repair does, with the same optimum.
TEST(VdDStarLite, AChangeUnderMostOfTheSearchRestartsItAndStaysOptimal) {
  for (const char* fraction : {"0.0", "1.0"}) {
    test::TempDir dir;
    AssembledPipeline p = test::assembleTestPipeline(
        dir, repairConfig(std::string(", restart_fraction: ") + fraction));
    const Path backbone = straightBackbone(3.0, 27.0);
    p.local_repairer->setBackbone(backbone, backbone.back().pose);
    const Pose2 vehicle{6.0, 15.0, 0.0};
    ASSERT_TRUE(p.local_repairer->repair(at(vehicle)).status.ok());
    p.local_repairer->onMapUpdate(addObstacle(p, 9.85, 14.85, 10.15, 15.15));
    const RepairResult r = p.local_repairer->repair(at(vehicle));
    ASSERT_TRUE(r.status.ok()) << r.status.message;
    EXPECT_EQ(r.stats.at("restarted"), fraction[0] == '0' ? 1.0 : 0.0) << fraction;
    const StateLattice& l = p.primitives->lattice();
    const auto o = oracle(p, l.nearestState(vehicle), vehicle, vehicle.x, 27.0);
    ASSERT_TRUE(o.found());
    EXPECT_NEAR(r.stats.at("total_cost"), o.cost, 1e-9 * o.cost) << fraction;
  }
}

// A blockage of the backbone beyond the window cannot be passed inside it: the repair still
// rejoins (before it, at the least J), and leaves the blockage to a later repair.
TEST(VdDStarLite, ABlockageBeyondTheWindowLeavesTheNodesBeforeItAsGoals) {
  test::TempDir dir;
  AssembledPipeline p = test::assembleTestPipeline(dir, repairConfig());
  const Path backbone = straightBackbone(3.0, 27.0);
  p.local_repairer->setBackbone(backbone, backbone.back().pose);
  p.local_repairer->onMapUpdate(addObstacle(p, 9.85, 14.85, 10.15, 15.15));   // 4 m ahead
  p.local_repairer->onMapUpdate(addObstacle(p, 21.85, 14.85, 22.15, 15.15));  // 16 m ahead
  const Pose2 vehicle{6.0, 15.0, 0.0};
  const RepairResult r = p.local_repairer->repair(at(vehicle));
  ASSERT_TRUE(r.status.ok()) << r.status.message;
  const double x = backbone[r.rejoin_index].pose.x;
  EXPECT_GT(x, 10.15);  // behind the post inside the window
  EXPECT_LT(x, 21.85);  // before the one beyond it
  EXPECT_NEAR(recheckRepairedPath(p, r.detour), r.cost, 1e-9 * r.cost);
  // The same detour as when the far post is not there: the ranking of the rejoins is by J.
  addObstacle(p, 21.85, 14.85, 22.15, 15.15, 0.0f);
  const StateLattice& l = p.primitives->lattice();
  const auto o = oracle(p, l.nearestState(vehicle), vehicle, vehicle.x, 27.0);
  ASSERT_TRUE(o.found());
  const double x_oracle = o.states.back().ix * l.resolution();
  EXPECT_NEAR(x, x_oracle, 1e-9);
  EXPECT_NEAR(r.cost, o.cost - backboneToGo(p, x_oracle, 27.0), 1e-6 * o.cost);
}

TEST(VdDStarLite, TypedOutcomes) {
  test::TempDir dir;
  AssembledPipeline p = test::assembleTestPipeline(dir, repairConfig());
  EXPECT_EQ(p.local_repairer->repair(at({6, 15, 0})).status.outcome, PlanOutcome::invalid_input);
  const Path backbone = straightBackbone(3.0, 27.0);
  p.local_repairer->setBackbone(backbone, backbone.back().pose);
  EXPECT_EQ(p.local_repairer->repair(at({-1, 15, 0})).status.outcome, PlanOutcome::start_off_map);
  p.local_repairer->onMapUpdate(addObstacle(p, 4.9, 19.9, 5.1, 20.1));
  EXPECT_EQ(p.local_repairer->repair(at({5, 20, 0})).status.outcome, PlanOutcome::start_lethal);
  // A wall across the whole world: no rejoin exists inside the horizon.
  p.local_repairer->onMapUpdate(addObstacle(p, 10.0, 0.0, 10.3, 30.0));
  const RepairResult r = p.local_repairer->repair(at({6, 15, 0}));
  EXPECT_EQ(r.status.outcome, PlanOutcome::no_path) << r.status.message;
  EXPECT_NE(r.status.message.find("horizon"), std::string::npos);
}

TEST(VdDStarLite, BadParametersAreOneClearInputError) {
  test::TempDir dir;
  try {
    test::assembleTestPipeline(dir, repairConfig(", sample_step_m: 0.5"));
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("sample_step_m"), std::string::npos) << e.what();
  }
}

// The reverse index must be conservative: whenever a new obstacle cell changes an edge's J or
// admissibility, the sweep of that edge's primitive contains the cell.
TEST(VdDStarLite, SweepIndexCoversEveryCellThatChangesAnEdge) {
  test::TempDir dir;
  AssembledPipeline p = test::assembleTestPipeline(dir, repairConfig());
  const StateLattice& l = p.primitives->lattice();
  const GridGeometry& g = p.map->geometry();
  const FootprintTable fp(0.5, 0.43, g.resolution());
  const dstar::LatticeSweepIndex index(l, g, fp);
  int changed_edges = 0;
  for (int h : {0, 3, 6}) {
    for (const LatticePrimitive* prim : l.departing(h)) {
      const LatticeState s{30, 30, h};  // (15 m, 15 m)
      const Primitive m = l.motion(s, *prim);
      const double before = p.evaluator->evaluate(m).cost;
      const CellIndex c0 = g.cellAtUnchecked(l.pose(s).position());
      for (int dy = -16; dy <= 16; dy += 2)
        for (int dx = -16; dx <= 16; dx += 2) {
          const CellIndex c{c0.ix + dx, c0.iy + dy};
          const Eigen::Vector2d w = g.cellCenter(c);
          addObstacle(p, w.x() - 0.01, w.y() - 0.01, w.x() + 0.01, w.y() + 0.01);
          const double after = p.evaluator->evaluate(m).cost;
          addObstacle(p, w.x() - 0.01, w.y() - 0.01, w.x() + 0.01, w.y() + 0.01, 0.0f);
          if (after == before) continue;
          ++changed_edges;
          EXPECT_TRUE(index.sweeps(*prim, dx, dy))
              << "primitive " << prim->id << " misses cell (" << dx << ", " << dy << ")";
        }
    }
  }
  EXPECT_GT(changed_edges, 50);
}

// D* Lite's point: after a local change near the vehicle the incremental search expands a small
// fraction of what a search from scratch on the changed map does.
TEST(VdDStarLite, IncrementalRepairExpandsAFractionOfAFreshSearch) {
  test::TempDir dir;
  AssembledPipeline p = test::assembleTestPipeline(dir, repairConfig());
  const StateLattice& l = p.primitives->lattice();
  const EdgeEvaluator& ev = *p.evaluator;
  auto cost = [&](const LatticeState& s, const LatticePrimitive& prim) {
    return ev.evaluate(l.motion(s, prim)).cost;
  };
  const dstar::SearchWindow window{15.0, 15.0, 12.0};
  const LatticeState goal{52, 30, 0};  // (26 m, 15 m)
  const FootprintTable fp(0.5, 0.43, p.map->geometry().resolution());
  const dstar::LatticeSweepIndex index(l, p.map->geometry(), fp);
  dstar::LatticeDStarLite d(l, cost, window, {8, 30, 0}, 1.0);
  d.setGoal(goal, 0.0);
  d.compute();
  ASSERT_LT(d.cost(), INFINITY);
  // The vehicle drives 2 m and sees a post 1.5 m ahead of it on its path.
  const dstar::LatticeRoute route = d.route();
  ASSERT_GT(route.states.size(), 4u);
  const LatticeState moved = route.states[3];
  ASSERT_TRUE(d.moveStart(moved));
  const Pose2 m = l.pose(moved);
  const double post_x = m.x + 1.5 * std::cos(m.yaw), post_y = m.y + 1.5 * std::sin(m.yaw);
  const auto changed = addObstacle(p, post_x - 0.1, post_y - 0.1, post_x + 0.1, post_y + 0.1);
  const std::uint64_t e0 = d.engine().expansions();
  EXPECT_GT(d.onCellsChanged(changed, index), 0u);
  d.compute();
  const double incremental = double(d.engine().expansions() - e0);
  dstar::LatticeDStarLite fresh(l, cost, window, moved, 1.0);
  fresh.setGoal(goal, 0.0);
  fresh.compute();
  EXPECT_NEAR(d.cost(), fresh.cost(), 1e-9 * fresh.cost());
  const double scratch = double(fresh.engine().expansions());
  EXPECT_GT(incremental, 0.0);
  EXPECT_LE(incremental, scratch / 5.0) << incremental << " vs " << scratch;
  const auto o = search::latticeDijkstra(l, ev, moved, {{goal, 0.0}}, [&](const LatticeState& s) {
    return window.contains(s.ix * l.resolution(), s.iy * l.resolution());
  });
  EXPECT_NEAR(d.cost(), o.cost, 1e-9 * o.cost);
}

}  // namespace
}  // namespace tp
