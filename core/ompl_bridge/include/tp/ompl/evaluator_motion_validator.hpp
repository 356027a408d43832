#pragma once

#include <ompl/base/MotionValidator.h>

#include <memory>

#include "tp/ompl/motion_evaluator.hpp"

namespace tp::ompl_bridge {

// A motion is valid when the edge evaluator admits the steering primitive between the two
// states, checked exactly on the grid (every cell the path crosses, every heading bin it
// sweeps) rather than at OMPL's sampled resolution.
class EvaluatorMotionValidator : public ompl::base::MotionValidator {
 public:
  EvaluatorMotionValidator(const ompl::base::SpaceInformationPtr& si,
                           std::shared_ptr<const MotionEvaluator> motions);

  bool checkMotion(const ompl::base::State* s1, const ompl::base::State* s2) const override;
  // On failure, `last_valid` gets the state just before the point of rejection and its fraction
  // of the motion (the evaluator checks every pose before that point).
  bool checkMotion(const ompl::base::State* s1, const ompl::base::State* s2,
                   std::pair<ompl::base::State*, double>& last_valid) const override;

 private:
  std::shared_ptr<const MotionEvaluator> motions_;
};

}  // namespace tp::ompl_bridge
