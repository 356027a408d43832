#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "test_support.hpp"
#include "tp/geometry/arc_motion.hpp"
#include "tp/motion/path_primitive.hpp"
#include "tp/pipeline/hybrid_pipeline.hpp"

namespace tp {
namespace {

using ::testing::HasSubstr;

// A flat, obstacle-free 40 m x 24 m world, the Jackal, VD-RRT* on the Dubins lattice and
// VD-D* Lite: the paper's hybrid in miniature.
std::string config(const std::string& repairer_extra = "") {
  return "seed: 7\nvehicle: {include: " + test::sourceDir() +
         "/configs/vehicles/jackal.yaml}\n"
         "map: {type: synthetic, cells_x: 400, cells_y: 240, resolution_m: 0.1, amplitude_m: 0.0, "
         "obstacle_density: 0.0}\n"
         "cost_terms: [{type: slope}]\n"
         "primitives: {type: dubins, lattice_resolution_m: 0.5, heading_bins: 16}\n"
         "global_planner: {type: vd_rrt_star, max_iterations: 4000}\n"
         "local_repairer: {type: vd_dstar_lite" +
         repairer_extra + "}\n";
}

struct World {
  test::TempDir dir;
  AssembledPipeline p;
  explicit World(const std::string& text) {
    const auto file = dir.write("hybrid.yaml", text);
    PluginRegistry registry;
    registry.addDirectory(test::pluginDir());
    const PipelineConfig c = loadPipelineConfig(file, registry);
    p = assemblePipeline(c, registry);
  }
  // Marks the cells a post of `radius` at (x, y) overlaps occupied; returns the change.
  MapChange post(double x, double y, double radius) {
    const double h = 0.5 * p.map->geometry().resolution();
    return fill(layers::kOccupancy, [&](double cx, double cy) {
      const double dx = std::max(0.0, std::abs(cx - x) - h),
                   dy = std::max(0.0, std::abs(cy - y) - h);
      return std::hypot(dx, dy) <= radius ? 1.0f : NAN;
    });
  }
  // Writes f(x, y) into every cell of `layer` where it is not NaN.
  template <class F>
  MapChange fill(const std::string& layer, F&& f) {
    FloatLayer& l = p.map->floatLayer(layer);
    const GridGeometry& g = p.map->geometry();
    CellRegion touched;
    for (int iy = 0; iy < g.ny(); ++iy)
      for (int ix = 0; ix < g.nx(); ++ix) {
        const Eigen::Vector2d c = g.cellCenter({ix, iy});
        const float v = f(c.x(), c.y());
        if (std::isnan(v)) continue;
        l(ix, iy) = v;
        touched = touched.united(CellRegion::cell({ix, iy}));
      }
    return {layer, touched};
  }
};

const Pose2 kStart{3, 12, 0}, kGoal{37, 12, 0};

// The defaults, with budgets no test machine can run out of (the sanitizer build is ten times
// slower): what happens must not depend on the machine's speed.
// Budgets large enough that every repair finishes within its tick (tests of the slicing set
// their own).
HybridParams wholeRepairs() {
  HybridParams p;
  p.repair_time_s = p.reseed_time_s = p.repair_slice_s = 60.0;
  return p;
}
const HybridParams kParams = wholeRepairs();

// The committed path, independently of the pipeline: consecutive samples are joined by the arc
// of the sample's curvature (|kappa| <= 1/R_min), also across the splice points, and the
// edge evaluator accepts all of it.
void expectDrivable(const AssembledPipeline& p, const Path& path) {
  ASSERT_GE(path.size(), 2u);
  const double kappa_max = 1.0 / p.primitives->turningRadius() + 1e-9;
  for (std::size_t i = 0; i + 1 < path.size(); ++i) {
    const PathSample& a = path[i];
    const double ds = (path[i + 1].s - a.s) * (a.reverse ? -1.0 : 1.0);
    ASSERT_LE(std::abs(a.curvature), kappa_max) << "sample " << i;
    const Pose2 end = advanceAlongArc(a.pose, a.curvature, ds);
    ASSERT_NEAR(end.x, path[i + 1].pose.x, 1e-6) << "sample " << i;
    ASSERT_NEAR(end.y, path[i + 1].pose.y, 1e-6) << "sample " << i;
    ASSERT_NEAR(wrapAngle(end.yaw - path[i + 1].pose.yaw), 0.0, 1e-6) << "sample " << i;
  }
  const EdgeEvaluation e = p.evaluator->evaluate(primitiveAlong(path, 0, path.size() - 1));
  EXPECT_TRUE(e.admissible) << e.reason << " at s = " << e.at_s;
}

// The committed sample nearest arc length s.
const PathSample& at(const Path& path, double s) {
  std::size_t i = 0;
  while (i + 1 < path.size() && path[i].s < s) ++i;
  return path[i];
}

double minDistance(const Path& path, double x, double y) {
  double d = INFINITY;
  for (const auto& q : path) d = std::min(d, std::hypot(q.pose.x - x, q.pose.y - y));
  return d;
}

TEST(HybridPipeline, APostOnThePathIsRepairedAroundAndTheDetourRejoinsTheBackbone) {
  World w(config());
  HybridPipeline h(w.p, kParams);
  const TickResult seeded = h.start(kStart, kGoal);
  ASSERT_EQ(seeded.action, HybridAction::seeded) << seeded.status.message;
  const Path backbone = h.committed();
  expectDrivable(w.p, backbone);
  // The paper's vignette: a 10 cm post appears on the committed path, 10 m ahead.
  const PathSample& ahead = at(backbone, 10.0);
  const TickResult r = h.tick(0.01, kStart, {w.post(ahead.pose.x, ahead.pose.y, 0.05)});
  EXPECT_THAT(r.trigger, HasSubstr("lethal"));
  ASSERT_EQ(r.action, HybridAction::repaired) << r.status.message;
  EXPECT_TRUE(r.path_changed);
  EXPECT_GT(r.timing_ms.at("repair"), 0.0);
  EXPECT_GT(r.stats.at("expansions"), 0.0);
  const Path& repaired = h.committed();
  expectDrivable(w.p, repaired);
  EXPECT_GT(minDistance(repaired, ahead.pose.x, ahead.pose.y), 0.05);
  // It starts where the vehicle is and ends on the untouched tail of the backbone.
  EXPECT_NEAR(repaired.front().pose.x, kStart.x, 1e-9);
  EXPECT_NEAR(repaired.back().pose.x, backbone.back().pose.x, 1e-9);
  EXPECT_NEAR(repaired.back().pose.y, backbone.back().pose.y, 1e-9);
  // A tick without map changes changes nothing.
  EXPECT_EQ(h.tick(0.02, kStart, {}).action, HybridAction::none);
}

// A repair that does not fit in one tick's share goes on over the next ticks (the vehicle
// driving on meanwhile) and ends with the detour a whole repair finds.
TEST(HybridPipeline, ARepairSlicedOverTicksEndsWithTheDetourOfAWholeRepair) {
  Path whole;
  {
    World w(config());
    HybridPipeline h(w.p, kParams);
    ASSERT_EQ(h.start(kStart, kGoal).action, HybridAction::seeded);
    const PathSample& ahead = at(h.committed(), 10.0);
    ASSERT_EQ(h.tick(0.01, kStart, {w.post(ahead.pose.x, ahead.pose.y, 0.05)}).action,
              HybridAction::repaired);
    whole = h.committed();
  }
  World w(config());
  HybridParams sliced = kParams;
  sliced.repair_slice_iterations = 64;  // the repairer polls its budget every 64 expansions
  HybridPipeline h(w.p, sliced);
  ASSERT_EQ(h.start(kStart, kGoal).action, HybridAction::seeded);
  const PathSample& ahead = at(h.committed(), 10.0);
  TickResult r = h.tick(0.01, kStart, {w.post(ahead.pose.x, ahead.pose.y, 0.05)});
  int ticks = 1;
  for (; r.action == HybridAction::repairing && ticks < 1000; ++ticks) {
    EXPECT_FALSE(r.path_changed);
    EXPECT_TRUE(r.repair_failure.empty());
    r = h.tick(0.01 * (ticks + 1), kStart, {});
  }
  ASSERT_EQ(r.action, HybridAction::repaired) << r.repair_failure;
  EXPECT_GT(ticks, 2);
  ASSERT_EQ(h.committed().size(), whole.size());
  for (std::size_t i = 0; i < whole.size(); ++i) {
    ASSERT_EQ(h.committed()[i].pose.x, whole[i].pose.x) << i;
    ASSERT_EQ(h.committed()[i].pose.y, whole[i].pose.y) << i;
  }
}

TEST(HybridPipeline, TwoSuccessiveObstaclesAreRepairedOneAfterTheOther) {
  World w(config());
  HybridPipeline h(w.p, kParams);
  ASSERT_EQ(h.start(kStart, kGoal).action, HybridAction::seeded);
  // First a fence across the path, then a depression beside the detour: the second repair
  // squeezes through what is left (the paper's second vignette).
  const PathSample& a = at(h.committed(), 9.0);
  const Pose2 fence = a.pose;
  const TickResult first =
      h.tick(0.01, kStart, {w.fill(layers::kOccupancy, [&](double x, double y) {
               return std::abs(x - fence.x) < 0.1 && std::abs(y - fence.y) < 1.0 ? 1.0f : NAN;
             })});
  ASSERT_EQ(first.action, HybridAction::repaired) << first.status.message;
  expectDrivable(w.p, h.committed());
  const PathSample& b = at(h.committed(), 9.0);
  const Pose2 pit = b.pose;
  const TickResult second =
      h.tick(0.02, kStart, {w.fill(layers::kElevation, [&](double x, double y) {
               return std::hypot(x - pit.x, y - pit.y) < 0.6 ? -1.0f : NAN;
             })});
  ASSERT_EQ(second.action, HybridAction::repaired) << second.status.message;
  expectDrivable(w.p, h.committed());
  EXPECT_GT(minDistance(h.committed(), pit.x, pit.y), 0.6);
}

TEST(HybridPipeline, AWallBeyondTheRepairHorizonForcesAGlobalReseed) {
  World w(config(", horizon_m: 6"));
  HybridPipeline h(w.p, kParams);
  ASSERT_EQ(h.start(kStart, kGoal).action, HybridAction::seeded);
  // A wall across the corridor at x = 20 m with a gap only near the north edge, far outside
  // the 6 m repair window.
  const TickResult r = h.tick(0.01, kStart, {w.fill(layers::kOccupancy, [](double x, double y) {
                                return std::abs(x - 20.0) < 0.15 && y < 20.0 ? 1.0f : NAN;
                              })});
  // Beyond the 15 m lookahead it waits; once the vehicle has come within it, the trigger fires
  // without a new change.
  ASSERT_EQ(r.action, HybridAction::none) << r.trigger;
  Pose2 closer;
  for (const PathSample& q : h.committed())
    if (q.pose.x < 8.0) closer = q.pose;
  const TickResult r2 = h.tick(0.02, closer, {});
  ASSERT_EQ(r2.action, HybridAction::reseeded) << r2.status.message;
  EXPECT_THAT(r2.trigger, HasSubstr("lethal"));
  expectDrivable(w.p, h.committed());
  EXPECT_GT(at(h.committed(), 1e9).pose.x, 36.0);  // still reaches the goal
}

// A re-seed on a short iteration budget that finds nothing gets the planner's own budget
// before the vehicle is stopped.
TEST(HybridPipeline, AReseedThatFindsNothingOnItsShortBudgetRetriesWithThePlannersOwn) {
  World w(config(", horizon_m: 6"));
  HybridParams short_reseeds = kParams;
  short_reseeds.reseed_iterations = 1;  // one RRT* iteration cannot cross 34 m
  short_reseeds.lookahead_m = 1e3;
  HybridPipeline h(w.p, short_reseeds);
  ASSERT_EQ(h.start(kStart, kGoal).action, HybridAction::seeded);
  const TickResult r = h.tick(0.01, kStart, {w.fill(layers::kOccupancy, [](double x, double y) {
                                return std::abs(x - 20.0) < 0.15 && y < 20.0 ? 1.0f : NAN;
                              })});
  ASSERT_EQ(r.action, HybridAction::reseeded) << r.status.message;
  expectDrivable(w.p, h.committed());
  EXPECT_GT(at(h.committed(), 1e9).pose.x, 36.0);
}

TEST(HybridPipeline, AClosedBoxAroundTheGoalStopsTheVehicleWithTheReason) {
  World w(config());
  HybridParams whole_path = kParams;
  whole_path.lookahead_m = 1e3;  // the box is 30 m ahead
  HybridPipeline h(w.p, whole_path);
  ASSERT_EQ(h.start(kStart, kGoal).action, HybridAction::seeded);
  const TickResult r = h.tick(0.01, kStart, {w.fill(layers::kOccupancy, [](double x, double y) {
                                const double d =
                                    std::max(std::abs(x - kGoal.x), std::abs(y - kGoal.y));
                                return d > 1.5 && d < 1.8 ? 1.0f : NAN;
                              })});
  ASSERT_EQ(r.action, HybridAction::stopped);
  EXPECT_TRUE(h.stopped());
  EXPECT_EQ(r.status.outcome, PlanOutcome::no_path);
  EXPECT_THAT(r.status.message, HasSubstr("no repair and no global path"));
  EXPECT_EQ(h.committed().size(), 1u);  // stay where you are
}

// The vehicle drives 8 m along its path, observed every 10 cm, and then a pocket closes
// around it: walls 0.55 m to either side from 1.5 m behind it and one 0.9 m ahead, too
// narrow for the forward-only Dubins vehicle (R_min 0.5 m, 0.43 m wide) to turn in.
struct Pocket {
  Pose2 vehicle;
  TickResult result;
};

// Ticks the vehicle along the committed path 10 cm a tick up to `metres` of it, expecting
// nothing to happen; returns where it is. `t` is the clock, advanced 10 ms a tick.
Pose2 driveAlongTheSeed(HybridPipeline& h, double metres, double& t) {
  const Path seed = h.committed();
  Pose2 vehicle = seed.front().pose;
  for (double s = 0.1; s <= metres; s += 0.1) {
    vehicle = at(seed, s).pose;
    EXPECT_EQ(h.tick(t += 0.01, vehicle, {}).action, HybridAction::none) << "at s = " << s;
  }
  return vehicle;
}

Pocket driveIntoAPocket(World& w, HybridPipeline& h) {
  double t = 0;
  const Pose2 vehicle = driveAlongTheSeed(h, 8.0, t);
  const Eigen::Vector2d o = vehicle.position();
  const Eigen::Vector2d f(std::cos(vehicle.yaw), std::sin(vehicle.yaw)), l(-f.y(), f.x());
  const MapChange walls = w.fill(layers::kOccupancy, [&](double x, double y) {
    const Eigen::Vector2d d = Eigen::Vector2d(x, y) - o;
    const double along = d.dot(f), side = std::abs(d.dot(l));
    const bool sides = along > -1.5 && along < 1.05 && side > 0.55 && side < 0.75;
    const bool front = along > 0.9 && along < 1.05 && side < 0.75;
    return sides || front ? 1.0f : NAN;
  });
  return {vehicle, h.tick(t + 0.01, vehicle, {walls})};
}

TEST(HybridPipeline, AVehicleInAPocketBacksUpAlongItsTrailAndReseedsFromThere) {
  World w(config());
  HybridPipeline h(w.p, kParams);
  ASSERT_EQ(h.start(kStart, kGoal).action, HybridAction::seeded);
  const Pocket pocket = driveIntoAPocket(w, h);
  const TickResult& r = pocket.result;
  ASSERT_EQ(r.action, HybridAction::reseeded) << r.status.message;
  EXPECT_THAT(r.trigger, HasSubstr("backtrack"));
  const Path& path = h.committed();
  expectDrivable(w.p, path);
  // From the vehicle, about 3 m in reverse along the way it came, then forward to the goal.
  EXPECT_NEAR(path.front().pose.x, pocket.vehicle.x, 1e-9);
  EXPECT_NEAR(path.front().pose.y, pocket.vehicle.y, 1e-9);
  std::size_t cusp = 0;
  while (cusp < path.size() && path[cusp].reverse) ++cusp;
  ASSERT_GT(cusp, 0u);
  ASSERT_LT(cusp, path.size());
  EXPECT_NEAR(path[cusp].s, 3.0, 0.15);
  for (std::size_t i = cusp; i < path.size(); ++i) ASSERT_FALSE(path[i].reverse) << i;
  EXPECT_GT(path.back().pose.x, 36.0);
}

// The belief turns the ground under the vehicle and ahead of it lethal 2.5 m after the seed
// (a soil label seen, a slope mapped: here a ramp of gradient 2) while the start stays fine. No
// repair and no plan leave from the vehicle; it backs out along the 2.5 m it drove (less than
// backtrack_m), which was drivable moments ago and is checked for obstacles only, and
// drives the lead-in without tripping over its terrain again.
TEST(HybridPipeline, AVehicleOnGroundTurnedLethalBacksOutAlongItsShortTrail) {
  World w(config());
  HybridParams params = kParams;
  params.backtrack_m = 6.0;  // more than the trail: all of it is taken
  HybridPipeline h(w.p, params);
  ASSERT_EQ(h.start(kStart, kGoal).action, HybridAction::seeded);
  double t = 0;
  const Pose2 vehicle = driveAlongTheSeed(h, 2.5, t);
  const double x0 = vehicle.x - 0.4;
  const MapChange ramp = w.fill(layers::kElevation, [&](double x, double y) {
    return x > x0 && x < vehicle.x + 1.5 && std::abs(y - vehicle.y) < 0.8 ? float(2.0 * (x - x0))
                                                                          : NAN;
  });
  const TickResult r = h.tick(t += 0.01, vehicle, {ramp});
  ASSERT_EQ(r.action, HybridAction::reseeded) << r.status.message;
  EXPECT_THAT(r.trigger, HasSubstr("backtrack"));
  const Path& path = h.committed();
  std::size_t cusp = 0;
  while (cusp < path.size() && path[cusp].reverse) ++cusp;
  ASSERT_GT(cusp, 0u);
  ASSERT_LT(cusp, path.size());
  EXPECT_NEAR(path[cusp].s, 2.5, 0.3);
  const EdgeEvaluator& ev = *w.p.evaluator;
  EXPECT_FALSE(ev.evaluate(primitiveAlong(path, 0, cusp)).admissible);  // the belief's verdict
  EXPECT_TRUE(ev.evaluateObstaclesOnly(primitiveAlong(path, 0, cusp)).admissible);
  expectDrivable(w.p, Path(path.begin() + std::ptrdiff_t(cusp), path.end()));
  for (std::size_t i = 1; i < cusp; ++i) {
    const TickResult back = h.tick(t += 0.01, path[i].pose, {});
    ASSERT_EQ(back.action, HybridAction::none) << "sample " << i << ": " << back.status.message;
  }
}

TEST(HybridPipeline, WithoutBacktrackingAVehicleInAPocketStops) {
  World w(config());
  HybridParams no_backtrack = kParams;
  no_backtrack.backtrack_m = 0.0;
  HybridPipeline h(w.p, no_backtrack);
  ASSERT_EQ(h.start(kStart, kGoal).action, HybridAction::seeded);
  const TickResult r = driveIntoAPocket(w, h).result;
  ASSERT_EQ(r.action, HybridAction::stopped);
  EXPECT_THAT(r.status.message, HasSubstr("no repair and no global path"));
}

// A delivery fused in shares of 5000 cells a tick: part of it after the first tick, all of it
// after enough ticks, and then the cost layers are those of a whole fusion, bit for bit.
TEST(HybridPipeline, AMapDeliveryFusedInSharesEndsAsAWholeFusion) {
  World sliced(config()), whole(config());
  HybridParams shares = kParams;
  shares.fusion_cells_per_tick = 5000;
  HybridPipeline hs(sliced.p, shares), hw(whole.p, kParams);
  ASSERT_EQ(hs.start(kStart, kGoal).action, HybridAction::seeded);
  ASSERT_EQ(hw.start(kStart, kGoal).action, HybridAction::seeded);
  // A gentle ridge over 24 m x 6 m, far from the path: 14 400 cells of new elevation.
  const auto ridge = [](double x, double y) {
    return x > 8.0 && x < 32.0 && y > 17.0 && y < 23.0 ? float(0.05 * (x - 8.0)) : NAN;
  };
  hw.tick(0.01, kStart, {whole.fill(layers::kElevation, ridge)});
  const FloatLayer& want = whole.p.map->floatLayer(layers::kCTotal);
  const FloatLayer& got = sliced.p.map->floatLayer(layers::kCTotal);
  hs.tick(0.01, kStart, {sliced.fill(layers::kElevation, ridge)});
  EXPECT_NE(got.data(), want.data());  // a share of it only
  for (int k = 2; k <= 4; ++k) hs.tick(0.01 * k, kStart, {});
  EXPECT_EQ(got.data(), want.data());
  EXPECT_EQ(sliced.p.map->floatLayer(kLethalLayer).data(),
            whole.p.map->floatLayer(kLethalLayer).data());
}

TEST(HybridPipeline, ACostRiseAboveEpsilonTriggersARepairWithoutAnyLethalCell) {
  World w(config());
  HybridPipeline h(w.p, kParams);
  ASSERT_EQ(h.start(kStart, kGoal).action, HybridAction::seeded);
  // A 0.3-slope ridge across the whole map: c_slope = 0.3 over 10 m of a ~34 m path.
  const TickResult r =
      h.tick(0.01, kStart, {w.fill(layers::kElevation, [](double x, double) {
               return x > 10.0 && x < 20.0 ? float(0.3 * std::min(x - 10.0, 20.0 - x)) : NAN;
             })});
  EXPECT_EQ(r.trigger, "cost");
  EXPECT_NE(r.action, HybridAction::stopped) << r.status.message;
  expectDrivable(w.p, h.committed());
}

TEST(HybridPipeline, ABackboneFromElsewhereIsRecheckedBeforeItIsDriven) {
  World w(config());
  HybridPipeline h(w.p, kParams);
  ASSERT_EQ(h.start(kStart, kGoal).action, HybridAction::seeded);
  const Path backbone = h.committed();
  const PathSample& mid = at(backbone, 12.0);
  w.p.map->floatLayer(layers::kOccupancy).fill(0.0f);
  const MapChange c = w.post(mid.pose.x, mid.pose.y, 0.3);
  w.p.map->markDirty(c.layer, c.region);
  applyMapChanges(w.p);
  // The same path again, now through an obstacle: refused, and the vehicle stays.
  const TickResult r = h.startWith(backbone, kGoal, kStart);
  EXPECT_EQ(r.action, HybridAction::stopped);
  EXPECT_THAT(r.status.message, HasSubstr("not drivable"));
}

// A path of constant-curvature legs {curvature, signed length} from `start`, a sample every
// 5 cm (as the pipeline's paths), each sample with the leg's curvature and direction.
Path legs(Pose2 start, const std::vector<std::pair<double, double>>& pieces) {
  Path path{{start, 0.0, pieces.front().first, pieces.front().second < 0}};
  for (const auto& [kappa, length] : pieces) {
    path.back().curvature = kappa;
    path.back().reverse = length < 0;
    const int n = int(std::lround(std::abs(length) / 0.05));
    for (int k = 1; k <= n; ++k)
      path.push_back({advanceAlongArc(start, kappa, length * k / n),
                      path.back().s + std::abs(length) / n, kappa, length < 0});
    start = path.back().pose;
  }
  return path;
}

// Drives the vehicle through `path`'s samples (offset by `offset`) one tick each; returns, per
// tick, the sample the pipeline's progress is on.
std::vector<std::size_t> progressWhileDriving(HybridPipeline& h, const Path& path,
                                              Eigen::Vector2d offset) {
  std::vector<std::size_t> at;
  for (std::size_t i = 0; i < path.size(); ++i) {
    const Pose2 v{path[i].pose.x + offset.x(), path[i].pose.y + offset.y(), path[i].pose.yaw};
    (void)h.tick(0.01 * double(i), v, {});
    at.push_back(h.progress());
  }
  return at;
}

// A detour that loops 360 degrees passes its own entry again: the vehicle entering the loop is
// as near the samples after it as to those it is on, and the progress must stay with the
// vehicle (the soak's t = 2630.6 s: it jumped over the loop, which was then not re-checked).
TEST(HybridPipeline, TheProgressFollowsTheVehicleThroughALoopThatCrossesItself) {
  World w(config());
  HybridPipeline h(w.p, kParams);
  const Path path = legs(kStart, {{0.0, 4.0}, {2.0, M_PI}, {0.0, 6.0}});  // R 0.5 m: the Jackal's
  ASSERT_EQ(h.startWith(path, Pose2{13, 12, 0}, kStart).action, HybridAction::seeded);
  ASSERT_EQ(h.committed().size(), path.size());
  // 1 cm to the right: entering the loop, the straight on after it is nearer than the loop.
  const std::vector<std::size_t> at = progressWhileDriving(h, path, {0.0, -0.01});
  for (std::size_t i = 0; i < at.size(); ++i)
    ASSERT_NEAR(path[at[i]].s, path[i].s, 0.1) << "tick " << i;
}

// A stretch in reverse that comes back close to the way forward (a backtrack): until the
// vehicle has reached the cusp, the progress stays before it.
TEST(HybridPipeline, TheProgressDoesNotPassACuspBeforeTheVehicle) {
  World w(config());
  HybridPipeline h(w.p, kParams);
  const Path path = legs(kStart, {{0.0, 4.0}, {0.2, -3.0}});
  std::size_t cusp = 0;
  while (!path[cusp + 1].reverse) ++cusp;
  ASSERT_EQ(h.startWith(path, Pose2{6, 12.9, 0}, kStart).action, HybridAction::seeded);
  // 1 cm towards the reverse arc: near the cusp its samples are nearer than the forward ones.
  const std::vector<std::size_t> at = progressWhileDriving(h, path, {0.0, 0.01});
  for (std::size_t i = 0; i < at.size(); ++i) {
    if (i <= cusp) {
      ASSERT_LE(at[i], cusp) << "tick " << i;
    }
    ASSERT_NEAR(path[at[i]].s, path[i].s, 0.1) << "tick " << i;
  }
}

}  // namespace
}  // namespace tp
