#pragma once

#include <ompl/base/objectives/PathLengthOptimizationObjective.h>

namespace tp::ompl_bridge {

// OMPL's path-length objective (the length of the steering primitives, via the state space's
// distance), also satisfied by a cost within 1e-9 (relative) of a lower bound no path can beat,
// for the reason given at TerrainCostObjective::setLowerBound.
class SteeringLengthObjective : public ompl::base::PathLengthOptimizationObjective {
 public:
  using PathLengthOptimizationObjective::PathLengthOptimizationObjective;

  void setLowerBound(double lower_bound) { lower_bound_ = lower_bound; }
  bool isSatisfied(ompl::base::Cost c) const override {
    return OptimizationObjective::isSatisfied(c) ||
           (lower_bound_ > 0.0 && c.value() <= lower_bound_ * (1.0 + 1e-9));
  }

 private:
  double lower_bound_ = 0.0;
};

}  // namespace tp::ompl_bridge
