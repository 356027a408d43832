#include "tp/ompl/terrain_problem.hpp"

#include <ompl/base/ScopedState.h>
#include <ompl/base/goals/GoalState.h>

#include <stdexcept>

#include "tp/ompl/evaluator_motion_validator.hpp"
#include "tp/ompl/evaluator_validity_checker.hpp"
#include "tp/ompl/steering_length_objective.hpp"
#include "tp/ompl/terrain_cost_objective.hpp"

namespace tp::ompl_bridge {

namespace ob = ompl::base;

namespace {

std::shared_ptr<PrimitiveStateSpace> spaceOver(const TerrainMap& map, const PrimitiveSet& set) {
  // The host owns the primitive set and outlives every problem: a non-owning pointer.
  auto space = std::make_shared<PrimitiveStateSpace>(
      std::shared_ptr<const PrimitiveSet>(&set, [](const PrimitiveSet*) {}));
  const GridGeometry& g = map.geometry();
  ob::RealVectorBounds bounds(2);
  bounds.setLow(0, g.origin().x());
  bounds.setLow(1, g.origin().y());
  bounds.setHigh(0, g.origin().x() + g.size().x());
  bounds.setHigh(1, g.origin().y() + g.size().y());
  space->setBounds(bounds);
  return space;
}

// `lower_bound`: no path from start to goal is shorter (cheaper) than the steering distance.
ob::OptimizationObjectivePtr objectiveFor(const TerrainProblemSpec& spec, const TerrainProblem& p,
                                          double lower_bound) {
  ob::OptimizationObjectivePtr o;
  if (spec.objective == ObjectiveKind::terrain_cost) {
    auto j = std::make_shared<TerrainCostObjective>(p.si, p.cost);
    j->setLowerBound(lower_bound);
    o = j;
  } else {
    auto length = std::make_shared<SteeringLengthObjective>(p.si);
    length->setLowerBound(lower_bound);
    o = length;
  }
  // Costs are positive, so a threshold of 0 is never met and optimisation runs to the budget.
  o->setCostThreshold(spec.stop_at_first_solution ? o->infiniteCost() : ob::Cost(0.0));
  return o;
}

}  // namespace

TerrainProblem makeTerrainProblem(const TerrainProblemSpec& spec, const Pose2& start,
                                  const Pose2& goal) {
  if (!spec.map || !spec.primitives || !spec.validity || !spec.cost)
    throw std::invalid_argument("makeTerrainProblem: map, primitives and evaluators are needed");
  TerrainProblem p;
  p.space = spaceOver(*spec.map, *spec.primitives);
  p.si = std::make_shared<ob::SpaceInformation>(p.space);
  p.validity = std::make_shared<MotionEvaluator>(p.space, *spec.validity);
  p.cost = spec.cost == spec.validity ? p.validity
                                      : std::make_shared<MotionEvaluator>(p.space, *spec.cost);
  p.si->setStateValidityChecker(std::make_shared<EvaluatorValidityChecker>(p.si, p.validity));
  p.si->setMotionValidator(std::make_shared<EvaluatorMotionValidator>(p.si, p.validity));
  p.si->setup();
  p.pdef = std::make_shared<ob::ProblemDefinition>(p.si);
  ob::ScopedState<> s(p.space), g(p.space);
  PrimitiveStateSpace::setPose(s.get(), start);
  PrimitiveStateSpace::setPose(g.get(), goal);
  p.pdef->setStartAndGoalStates(s, g, TerrainProblem::kGoalTolerance);
  p.pdef->setOptimizationObjective(objectiveFor(spec, p, p.space->distance(s.get(), g.get())));
  return p;
}

}  // namespace tp::ompl_bridge
