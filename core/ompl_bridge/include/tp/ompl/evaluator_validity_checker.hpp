#pragma once

#include <ompl/base/StateValidityChecker.h>

#include <memory>

#include "tp/ompl/motion_evaluator.hpp"

namespace tp::ompl_bridge {

// A state is valid when the edge evaluator admits its pose (on the map, footprint clear of
// lethal terrain and obstacles, no pose term lethal): the same test every planner's edges get.
class EvaluatorValidityChecker : public ompl::base::StateValidityChecker {
 public:
  EvaluatorValidityChecker(const ompl::base::SpaceInformationPtr& si,
                           std::shared_ptr<const MotionEvaluator> motions);

  bool isValid(const ompl::base::State* state) const override;

 private:
  std::shared_ptr<const MotionEvaluator> motions_;
};

}  // namespace tp::ompl_bridge
