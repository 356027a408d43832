#include "tp/ompl/evaluator_motion_validator.hpp"

#include <algorithm>

#include <ompl/base/SpaceInformation.h>

namespace tp::ompl_bridge {

namespace ob = ompl::base;

EvaluatorMotionValidator::EvaluatorMotionValidator(const ob::SpaceInformationPtr& si,
                                                   std::shared_ptr<const MotionEvaluator> motions)
    : MotionValidator(si), motions_(std::move(motions)) {}

bool EvaluatorMotionValidator::checkMotion(const ob::State* s1, const ob::State* s2) const {
  const bool ok = motions_->evaluate(s1, s2).admissible;
  ok ? ++valid_ : ++invalid_;
  return ok;
}

bool EvaluatorMotionValidator::checkMotion(const ob::State* s1, const ob::State* s2,
                                           std::pair<ob::State*, double>& last_valid) const {
  if (checkMotion(s1, s2)) return true;
  // at_s is measured along the motion as driven from s1, so evaluate that one (rare path).
  const Primitive driven = motions_->space().drivenPrimitive(s1, s2);
  const EdgeEvaluation e = motions_->evaluator().evaluate(driven);
  const double length = driven.length();
  const double t = length > 0.0 ? std::clamp((e.at_s - 1e-6) / length, 0.0, 1.0) : 0.0;
  last_valid.second = t;
  if (last_valid.first) si_->getStateSpace()->interpolate(s1, s2, t, last_valid.first);
  return false;
}

}  // namespace tp::ompl_bridge
