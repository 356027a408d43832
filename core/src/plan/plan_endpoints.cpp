#include "tp/plan/plan_endpoints.hpp"

namespace tp {

std::optional<PlanStatus> checkPlanEndpoints(const EdgeEvaluator& evaluator, const Pose2& start,
                                             const Pose2& goal) {
  const GridGeometry& g = evaluator.map().geometry();
  if (!g.containsWorld(start.position()))
    return PlanStatus{PlanOutcome::start_off_map, "the start is off the map"};
  if (!g.containsWorld(goal.position()))
    return PlanStatus{PlanOutcome::goal_off_map, "the goal is off the map"};
  const auto s = evaluator.checkPose(start);
  if (!s.admissible)
    return PlanStatus{PlanOutcome::start_lethal, "the start is not drivable: " + s.reason};
  const auto e = evaluator.checkPose(goal);
  if (!e.admissible)
    return PlanStatus{PlanOutcome::goal_lethal, "the goal is not drivable: " + e.reason};
  return std::nullopt;
}

}  // namespace tp
