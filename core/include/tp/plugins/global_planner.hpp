#pragma once

#include <functional>
#include <map>
#include <string>
#include <vector>

#include "tp/geometry/pose.hpp"
#include "tp/map/cell_region.hpp"
#include "tp/plan/plan_budget.hpp"
#include "tp/plan/plan_outcome.hpp"
#include "tp/plugins/plugin_context.hpp"
#include "tp/plugins/primitive_set.hpp"

namespace tp {

// One query: start and goal, the budget, and an optional callback for anytime planners, called
// after each improvement with (elapsed seconds, cost).
struct PlanRequest {
  Pose2 start;
  Pose2 goal;
  PlanBudget budget;
  bool stop_at_first_solution = false;
  bool record_tree = false;  // fill PlanResult::tree (for pictures; costs memory)
  std::function<void(double, double)> on_improvement;
};

struct PlanResult {
  PlanStatus status;
  Path path;          // dense samples of the returned path
  double cost = 0.0;  // J of the path
  double length_m = 0.0;
  std::map<std::string, double> stats;  // iterations, nodes, first_solution_s, ...
  // The edges the search explored (each from its parent node), when request.record_tree.
  std::vector<Primitive> tree;
};

// A planner from start to goal on the shared map and cost (Nav2's GlobalPlanner is the model):
// configure() once, then any number of plan() calls, with onMapUpdate() between them whenever
// the cost model has changed the map.
class GlobalPlanner {
 public:
  virtual ~GlobalPlanner();  // out of line: the vtable lives in tp_core

  virtual void configure(const PlannerContext& context) = 0;
  virtual PlanResult plan(const PlanRequest& request) = 0;
  // The cost model changed these regions (fused cost or lethal cells). A planner that caches
  // something derived from the map (VD-RRT*'s sampling table) refreshes it here; the default
  // caches nothing.
  virtual void onMapUpdate(const std::vector<CellRegion>& changed);
};

}  // namespace tp
