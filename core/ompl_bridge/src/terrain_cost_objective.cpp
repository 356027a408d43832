#include "tp/ompl/terrain_cost_objective.hpp"

namespace tp::ompl_bridge {

namespace ob = ompl::base;

TerrainCostObjective::TerrainCostObjective(const ob::SpaceInformationPtr& si,
                                           std::shared_ptr<const MotionEvaluator> costs)
    : PathLengthOptimizationObjective(si), costs_(std::move(costs)) {
  description_ = "Terrain cost J(e)";
}

ob::Cost TerrainCostObjective::motionCost(const ob::State* s1, const ob::State* s2) const {
  const EdgeEvaluation e = costs_->evaluate(s1, s2);
  return e.admissible ? ob::Cost(e.cost) : infiniteCost();
}

ob::Cost TerrainCostObjective::motionCostHeuristic(const ob::State* s1, const ob::State* s2) const {
  return ob::Cost(si_->distance(s1, s2));
}

bool TerrainCostObjective::isSatisfied(ob::Cost c) const {
  return OptimizationObjective::isSatisfied(c) ||
         (lower_bound_ > 0.0 && c.value() <= lower_bound_ * (1.0 + 1e-9));
}

}  // namespace tp::ompl_bridge
