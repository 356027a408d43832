#include <gtest/gtest.h>

#include <ompl/base/ScopedState.h>

#include "solver_primitive_set.hpp"
#include "test_support.hpp"
#include "tp/config/vehicle_file.hpp"
#include "tp/ompl/evaluator_motion_validator.hpp"
#include "tp/ompl/evaluator_validity_checker.hpp"
#include "tp/ompl/terrain_cost_objective.hpp"
#include "tp/ompl/terrain_problem.hpp"

namespace tp {
namespace {

namespace ob = ompl::base;
using ompl_bridge::PrimitiveStateSpace;

// A 20 m x 20 m map at 0.1 m with a wall across x = 10 m (y 5..15 m) and no cost terms, so J is
// the length (integrated per cell, equal to the steering length up to rounding).
class EvaluatorGlue : public ::testing::Test {
 protected:
  EvaluatorGlue() : map_(GridGeometry({0, 0}, 0.1, 200, 200)) {
    auto& occ = map_.addFloatLayer(layers::kOccupancy, 0.0f);
    auto& lethal = map_.addFloatLayer(kLethalLayer, 0.0f);
    for (int iy = 50; iy < 150; ++iy)
      for (int ix = 98; ix < 102; ++ix) occ(ix, iy) = lethal(ix, iy) = 1.0f;
    vehicle_ = loadVehicleFile(test::sourceDir() + "/configs/vehicles/jackal.yaml");
    evaluator_ = std::make_unique<EdgeEvaluator>(map_, model_, vehicle_);
    set_ = std::make_shared<test::DubinsPrimitiveSet>(0.5);
    spec_ = {&map_, set_.get(), evaluator_.get(), evaluator_.get()};
  }

  ompl_bridge::TerrainProblem problem() {
    return makeTerrainProblem(spec_, {1, 1, 0}, {19, 19, 0});
  }

  TerrainMap map_;
  CostModel model_;
  Vehicle vehicle_;
  std::unique_ptr<EdgeEvaluator> evaluator_;
  std::shared_ptr<test::DubinsPrimitiveSet> set_;
  ompl_bridge::TerrainProblemSpec spec_;
};

TEST_F(EvaluatorGlue, StatesAndMotionsAreValidExactlyWhenTheEvaluatorSaysSo) {
  auto p = problem();
  ob::ScopedState<> a(p.space), b(p.space), c(p.space);
  PrimitiveStateSpace::setPose(a.get(), {8, 10, 0});
  PrimitiveStateSpace::setPose(b.get(), {12, 10, 0});  // straight through the wall
  PrimitiveStateSpace::setPose(c.get(), {8, 17, 0});   // clear of it
  EXPECT_TRUE(p.si->isValid(a.get()));
  EXPECT_TRUE(p.si->isValid(c.get()));
  ob::ScopedState<> in(p.space);
  PrimitiveStateSpace::setPose(in.get(), {10, 10, 0});
  EXPECT_FALSE(p.si->isValid(in.get()));
  EXPECT_FALSE(p.si->checkMotion(a.get(), b.get()));
  EXPECT_TRUE(p.si->checkMotion(a.get(), c.get()));  // a loop clear of the wall
  EXPECT_TRUE(evaluator_->evaluate(*set_->steer({8, 10, 0}, {8, 17, 0})).admissible);
  // The last valid state lies before the wall, on the motion.
  std::pair<ob::State*, double> last{p.space->allocState(), 0.0};
  EXPECT_FALSE(p.si->getMotionValidator()->checkMotion(a.get(), b.get(), last));
  const Pose2 l = PrimitiveStateSpace::pose(last.first);
  EXPECT_GT(last.second, 0.1);
  EXPECT_LT(last.second, 0.5);
  EXPECT_LT(l.x, 9.8 - vehicle_.footprint_length_m / 2 + 0.2);
  EXPECT_NEAR(l.y, 10.0, 1e-9);
  EXPECT_TRUE(evaluator_->checkPose(l).admissible);
  p.space->freeState(last.first);
}

TEST_F(EvaluatorGlue, TheObjectiveIsTheEvaluatorsJAndIsMemoised) {
  auto p = problem();
  ob::ScopedState<> a(p.space), b(p.space);
  PrimitiveStateSpace::setPose(a.get(), {2, 3, 0.2});
  PrimitiveStateSpace::setPose(b.get(), {7, 6, 1.1});
  const auto& objective = *p.pdef->getOptimizationObjective();
  const double j = evaluator_->evaluate(*set_->steer({2, 3, 0.2}, {7, 6, 1.1})).cost;
  EXPECT_DOUBLE_EQ(objective.motionCost(a.get(), b.get()).value(), j);
  EXPECT_NEAR(j, p.space->distance(a.get(), b.get()), 1e-12 * j);
  const std::size_t before = p.validity->evaluations();
  EXPECT_TRUE(p.si->checkMotion(a.get(), b.get()));  // same motion: from the memo
  objective.motionCost(a.get(), b.get());
  EXPECT_EQ(p.validity->evaluations(), before);
  // Lower bounds used by informed planners stay below J.
  EXPECT_LE(objective.motionCostHeuristic(a.get(), b.get()).value(), j + 1e-12);
  // An inadmissible motion costs +inf.
  ob::ScopedState<> c(p.space), d(p.space);
  PrimitiveStateSpace::setPose(c.get(), {8, 10, 0});
  PrimitiveStateSpace::setPose(d.get(), {12, 10, 0});
  EXPECT_FALSE(std::isfinite(objective.motionCost(c.get(), d.get()).value()));
}

TEST_F(EvaluatorGlue, PathLengthObjectiveIsTheSteeringLength) {
  spec_.objective = ompl_bridge::ObjectiveKind::path_length;
  auto p = problem();
  ob::ScopedState<> a(p.space), b(p.space);
  PrimitiveStateSpace::setPose(a.get(), {2, 3, 0.2});
  PrimitiveStateSpace::setPose(b.get(), {7, 6, 1.1});
  EXPECT_DOUBLE_EQ(p.pdef->getOptimizationObjective()->motionCost(a.get(), b.get()).value(),
                   set_->distance({2, 3, 0.2}, {7, 6, 1.1}));
}

// Optimisation runs to the budget unless a path provably cannot be beaten (its cost is the
// steering distance from start to goal, up to rounding) or any solution will do.
TEST_F(EvaluatorGlue, SatisfiedAtTheLowerBoundOrByAnySolutionWhenAsked) {
  for (auto kind :
       {ompl_bridge::ObjectiveKind::terrain_cost, ompl_bridge::ObjectiveKind::path_length}) {
    spec_.objective = kind;
    spec_.stop_at_first_solution = false;
    auto p = problem();
    const double bound = set_->distance({1, 1, 0}, {19, 19, 0});
    const auto& o = *p.pdef->getOptimizationObjective();
    EXPECT_FALSE(o.isSatisfied(ob::Cost(bound * (1 + 1e-6))));
    EXPECT_TRUE(o.isSatisfied(ob::Cost(bound * (1 + 1e-12))));
    spec_.stop_at_first_solution = true;
    auto q = problem();
    EXPECT_TRUE(q.pdef->getOptimizationObjective()->isSatisfied(ob::Cost(1e9)));
  }
}

}  // namespace
}  // namespace tp
