#include "tp/search/repair_oracle.hpp"
#include "tp/motion/path_on_lattice.hpp"

#include <algorithm>
#include <cmath>

#include "tp/motion/path_primitive.hpp"

namespace tp::search {

namespace {

// Backbone samples after `from` on lattice states, with the backbone's J to its end.
std::vector<LatticeGoal> backboneGoals(const StateLattice& lattice, const EdgeEvaluator& evaluator,
                                       const Path& backbone, std::size_t from) {
  std::vector<std::size_t> marks;
  for (std::size_t i = from + 1; i < backbone.size(); ++i)
    if (onLatticeState(lattice, backbone[i].pose)) marks.push_back(i);
  std::vector<LatticeGoal> goals(marks.size());
  if (marks.empty()) return goals;
  // The backbone's goal need not be a lattice state: the stretch after the last one counts too.
  double to_go =
      marks.back() + 1 < backbone.size()
          ? evaluator.evaluate(primitiveAlong(backbone, marks.back(), backbone.size() - 1)).cost
          : 0.0;
  for (std::size_t k = marks.size(); k-- > 0;) {
    if (k + 1 < marks.size())
      to_go += evaluator.evaluate(primitiveAlong(backbone, marks[k], marks[k + 1])).cost;
    goals[k] = {lattice.nearestState(backbone[marks[k]].pose), to_go};
  }
  goals.erase(std::remove_if(goals.begin(), goals.end(),
                             [](const LatticeGoal& g) { return !std::isfinite(g.terminal); }),
              goals.end());
  return goals;
}

}  // namespace

LatticeOracleResult repairOracle(const StateLattice& lattice, const EdgeEvaluator& evaluator,
                                 const Path& backbone, std::size_t from, double horizon_m,
                                 double bound) {
  const LatticeState start = lattice.nearestState(backbone.at(from).pose);
  const std::vector<LatticeGoal> goals = backboneGoals(lattice, evaluator, backbone, from);
  const Pose2 centre = lattice.pose(start);
  std::vector<Pose2> goal_poses;
  for (const auto& g : goals) goal_poses.push_back(lattice.pose(g.state));
  const double limit = bound * (1.0 + 1e-9);
  const LatticeRegion region = [&](const LatticeState& s) {
    const Pose2 q = lattice.pose(s);
    const double from_start = std::hypot(q.x - centre.x, q.y - centre.y);
    if (from_start > horizon_m) return false;
    if (!std::isfinite(limit)) return true;
    double to_goal = INFINITY;
    for (std::size_t k = 0; k < goals.size(); ++k)
      to_goal = std::min(
          to_goal, std::hypot(q.x - goal_poses[k].x, q.y - goal_poses[k].y) + goals[k].terminal);
    return from_start + to_goal <= limit;
  };
  return latticeDijkstra(lattice, evaluator, start, goals, region);
}

}  // namespace tp::search
