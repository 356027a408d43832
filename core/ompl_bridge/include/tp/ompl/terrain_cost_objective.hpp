#pragma once

#include <ompl/base/objectives/PathLengthOptimizationObjective.h>

#include <memory>

#include "tp/ompl/motion_evaluator.hpp"

namespace tp::ompl_bridge {

// OMPL's optimisation objective for the terrain cost: motionCost(s1, s2) = J(e) of the steering
// primitive from the edge evaluator (+inf when the evaluator rejects it), state costs 0.
//
// It derives from the path-length objective on purpose: J(e) >= length(e) >= the straight line
// (SPEC §3), so what that objective derives from length stays a valid lower bound for J — the
// cost-to-go (steering distance to the goal) and the informed sampler's ellipse in (x, y) that
// BIT* and informed RRT* use. The motion-cost heuristic must be restated: OMPL's path-length
// version returns motionCost() itself, which here is J (+inf through an obstacle), not a lower
// bound — BIT* then sees no possible solution and stops before its first iteration.
class TerrainCostObjective : public ompl::base::PathLengthOptimizationObjective {
 public:
  TerrainCostObjective(const ompl::base::SpaceInformationPtr& si,
                       std::shared_ptr<const MotionEvaluator> costs);

  ompl::base::Cost motionCost(const ompl::base::State* s1,
                              const ompl::base::State* s2) const override;
  // The steering length: J >= length, and no evaluation.
  ompl::base::Cost motionCostHeuristic(const ompl::base::State* s1,
                                       const ompl::base::State* s2) const override;
  // Also satisfied by a cost within 1e-9 (relative) of `lower_bound`, a bound no path can beat
  // (the steering distance from start to goal): such a path is optimal. Without it BIT*, whose
  // heuristic is that bound, keeps sampling the informed set between the bound and a solution
  // that matches it up to rounding — a set of measure zero, where OMPL's rejection sampler never
  // returns.
  void setLowerBound(double lower_bound) { lower_bound_ = lower_bound; }
  bool isSatisfied(ompl::base::Cost c) const override;

 private:
  std::shared_ptr<const MotionEvaluator> costs_;
  double lower_bound_ = 0.0;
};

}  // namespace tp::ompl_bridge
