#pragma once

#include <optional>

#include "tp/cost/edge_evaluator.hpp"
#include "tp/plan/plan_outcome.hpp"

namespace tp {

// The typed failures every global planner gives for a query's endpoints (tplan plan's
// `outcome`): start or goal off the map, or not drivable for `evaluator` (with its reason).
std::optional<PlanStatus> checkPlanEndpoints(const EdgeEvaluator& evaluator, const Pose2& start,
                                             const Pose2& goal);

}  // namespace tp
