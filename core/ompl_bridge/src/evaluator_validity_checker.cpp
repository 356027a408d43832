#include "tp/ompl/evaluator_validity_checker.hpp"

namespace tp::ompl_bridge {

EvaluatorValidityChecker::EvaluatorValidityChecker(const ompl::base::SpaceInformationPtr& si,
                                                   std::shared_ptr<const MotionEvaluator> motions)
    : StateValidityChecker(si), motions_(std::move(motions)) {}

bool EvaluatorValidityChecker::isValid(const ompl::base::State* state) const {
  return motions_->checkPose(state).admissible;
}

}  // namespace tp::ompl_bridge
