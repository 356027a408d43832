// Plugins that throw, overrun or return NaN inside the hybrid pipeline: every fault ends in a
// typed outcome with a message that names it, and the vehicle is stopped where nothing
// trustworthy is left to drive (docs/reliability.md, the fault table).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "fault_world.hpp"
#include "tp/motion/path_primitive.hpp"

namespace tp::fault {
namespace {

using ::testing::HasSubstr;

const char* const kStraightPlanner = "global_planner: {type: fault_planner}\n";
const char* const kNoRepairs = "local_repairer: {type: fault_repairer}\n";
const char* const kRrtStar = "global_planner: {type: vd_rrt_star, max_iterations: 4000}\n";

// A stopped pipeline leaves the vehicle one sample to hold: it is commanded to stand still.
void expectStopped(const HybridPipeline& h, const TickResult& r) {
  EXPECT_EQ(r.action, HybridAction::stopped);
  EXPECT_EQ(r.status.outcome, PlanOutcome::plugin_failed) << r.status.message;
  EXPECT_TRUE(h.stopped());
  EXPECT_LE(h.committed().size(), 1u);
}

TEST(PluginFaults, ACostTermThrowingInConfigureFailsTheAssemblyNamingItsSection) {
  try {
    FaultWorld w("cost_terms: [{type: fault_cost_term, fault: throw_configure}]\n" +
                 std::string(kStraightPlanner) + kNoRepairs);
    FAIL() << "assembled";
  } catch (const PluginError& e) {
    EXPECT_THAT(e.what(), HasSubstr("fault.yaml:"));
    EXPECT_THAT(e.what(), HasSubstr("cost_term 'fault_cost_term' (fault_cost_term) configure "
                                    "failed: fault_cost_term: injected fault"));
  }
}

TEST(PluginFaults, AGlobalPlannerThrowingInPlanStopsAtTheStartWithTheReason) {
  FaultWorld w("global_planner: {type: fault_planner, fault: throw_plan}\n" +
               std::string(kNoRepairs));
  HybridPipeline h(w.p, generousBudgets());
  const TickResult r = h.start(kStart, kGoal);
  expectStopped(h, r);
  EXPECT_THAT(r.status.message, HasSubstr("the global planner threw in plan(): fault_planner: "
                                          "injected fault"));
}

TEST(PluginFaults, AGlobalPlannerThrowingInOnMapUpdateStopsTheVehicle) {
  FaultWorld w("global_planner: {type: fault_planner, fault: throw_map_update}\n" +
               std::string(kNoRepairs));
  HybridPipeline h(w.p, generousBudgets());
  ASSERT_EQ(h.start(kStart, kGoal).action, HybridAction::seeded);
  ASSERT_GT(h.committed().size(), 100u);
  const TickResult r = h.tick(0.01, kStart, {w.post(20.0, 20.0, 0.2)});
  expectStopped(h, r);
  EXPECT_THAT(r.status.message, HasSubstr("the global planner's onMapUpdate failed: "
                                          "fault_planner: injected fault in onMapUpdate"));
  // Stopped stays stopped: later ticks plan nothing.
  EXPECT_EQ(h.tick(0.02, kStart, {}).action, HybridAction::none);
  EXPECT_TRUE(h.stopped());
}

TEST(PluginFaults, ALocalRepairerThrowingInOnMapUpdateStopsTheVehicle) {
  FaultWorld w(std::string(kStraightPlanner) +
               "local_repairer: {type: fault_repairer, fault: throw_map_update}\n");
  HybridPipeline h(w.p, generousBudgets());
  ASSERT_EQ(h.start(kStart, kGoal).action, HybridAction::seeded);
  const TickResult r = h.tick(0.01, kStart, {w.post(20.0, 20.0, 0.2)});
  expectStopped(h, r);
  EXPECT_THAT(r.status.message, HasSubstr("the local repairer's onMapUpdate failed"));
}

TEST(PluginFaults, ACostTermThrowingOnAMapChangeStopsTheVehicleNamingTheTerm) {
  FaultWorld w("cost_terms: [{type: fault_cost_term, fault: throw_map_change}]\n" +
               std::string(kStraightPlanner) + kNoRepairs);
  HybridPipeline h(w.p, generousBudgets());
  ASSERT_EQ(h.start(kStart, kGoal).action, HybridAction::seeded);
  const TickResult r = h.tick(0.01, kStart, {w.bump(100, 100)});
  expectStopped(h, r);
  EXPECT_THAT(r.status.message, HasSubstr("cost term 'fault_cost_term' update failed: "
                                          "fault_cost_term: injected fault on a map change"));
}

// A repairer is an optimisation: when it throws, the global planner re-seeds around what
// blocked the path, and that path is re-checked like any other.
TEST(PluginFaults, ALocalRepairerThrowingInRepairFallsBackToAGlobalReseed) {
  FaultWorld w(std::string(kRrtStar) +
               "local_repairer: {type: fault_repairer, fault: throw_repair}\n");
  HybridPipeline h(w.p, generousBudgets());
  ASSERT_EQ(h.start(kStart, kGoal).action, HybridAction::seeded);
  const PathSample ahead = h.committed()[h.committed().size() / 3];
  const TickResult r = h.tick(0.01, kStart, {w.post(ahead.pose.x, ahead.pose.y, 0.1)});
  EXPECT_THAT(r.trigger, HasSubstr("lethal"));
  ASSERT_EQ(r.action, HybridAction::reseeded) << r.status.message;
  EXPECT_THAT(r.repair_failure,
              HasSubstr("plugin_failed: the local repairer threw in repair(): fault_repairer: "
                        "injected fault in repair"));
  EXPECT_FALSE(h.stopped());
  EXPECT_GT(minDistance(h.committed(), ahead.pose.x, ahead.pose.y), 0.1);
}

// A repairer that ignores its clock is not pre-empted (plugins run in the pipeline's thread),
// but the time it takes is charged to the repair's budget: once repair_time_s is used up the
// pipeline re-seeds instead of waiting on it again.
TEST(PluginFaults, ALocalRepairerOverrunningItsBudgetIsGivenUpForAReseed) {
  FaultWorld w(std::string(kRrtStar) +
               "local_repairer: {type: fault_repairer, fault: overrun, overrun_s: 0.03}\n");
  HybridParams params = generousBudgets();
  params.repair_time_s = 0.05;  // two overruns of 0.03 s use it up, on any machine
  params.repair_slice_s = 0.001;
  params.brake_distance_m = 0.0;
  HybridPipeline h(w.p, params);
  ASSERT_EQ(h.start(kStart, kGoal).action, HybridAction::seeded);
  const PathSample ahead = h.committed()[h.committed().size() / 3];  // within the lookahead
  std::vector<MapChange> changes{w.post(ahead.pose.x, ahead.pose.y, 0.1)};
  std::vector<HybridAction> actions;
  TickResult r;
  for (int i = 0; i < 5 && (actions.empty() || actions.back() == HybridAction::repairing); ++i) {
    r = h.tick(0.01 * (i + 1), kStart, changes);
    changes.clear();
    actions.push_back(r.action);
  }
  ASSERT_GE(actions.size(), 2u) << toString(actions.front()) << " " << r.trigger << " / "
                                << r.repair_failure << " / " << r.status.message;
  EXPECT_EQ(actions.front(), HybridAction::repairing);
  ASSERT_EQ(actions.back(), HybridAction::reseeded) << r.status.message;
  EXPECT_LE(actions.size(), 2u);  // 2 x 0.03 s > 0.05 s
  EXPECT_THAT(r.repair_failure, HasSubstr("timed_out: fault_repairer: overran its budget"));
  EXPECT_GT(minDistance(h.committed(), ahead.pose.x, ahead.pose.y), 0.1);
}

// NaN in a cost raster means "unknown" (SPEC §2): the cell costs unknown_cost (0.5 by
// default) in c_total and in J(e), so that J of the straight 34 m path is (1 + 0.5) * 34.
TEST(PluginFaults, NanRasterCostsArePricedAsUnknownCells) {
  FaultWorld w("cost_terms: [{type: fault_cost_term, fault: nan_cost}]\n" +
               std::string(kStraightPlanner) + kNoRepairs);
  EXPECT_TRUE(std::isnan(w.p.map->floatLayer("c_fault")(10, 10)));
  EXPECT_FLOAT_EQ(w.p.map->floatLayer(layers::kCTotal)(10, 10), 0.5f);
  HybridPipeline h(w.p, generousBudgets());
  ASSERT_EQ(h.start(kStart, kGoal).action, HybridAction::seeded);
  const Path& path = h.committed();
  const EdgeEvaluation e = w.p.evaluator->evaluate(primitiveAlong(path, 0, path.size() - 1));
  ASSERT_TRUE(e.admissible) << e.reason;
  EXPECT_NEAR(e.cost, 1.5 * 34.0, 1e-6);
}

// Found by this test (docs/reliability.md): a pose term's NaN cost entered J(e) unchecked, so
// the edge was admissible at cost NaN, every comparison with it false and the cost trigger
// blind. EdgeEvaluator::poseIntegrand now prices such a pose as unknown (unknown_cost).
TEST(PluginFaults, ANanPoseCostIsPricedAsUnknown) {
  FaultWorld w("cost_terms: [{type: fault_cost_term, fault: nan_pose_cost}]\n" +
               std::string(kStraightPlanner) + kNoRepairs);
  HybridPipeline h(w.p, generousBudgets());
  const TickResult r = h.start(kStart, kGoal);
  if (r.action != HybridAction::seeded) {
    EXPECT_EQ(r.action, HybridAction::stopped);
    return;
  }
  const Path& path = h.committed();
  const EdgeEvaluation e = w.p.evaluator->evaluate(primitiveAlong(path, 0, path.size() - 1));
  ASSERT_TRUE(e.admissible) << e.reason;
  EXPECT_TRUE(std::isfinite(e.cost)) << e.cost;
  EXPECT_GE(e.cost, e.length);
}

}  // namespace
}  // namespace tp::fault
