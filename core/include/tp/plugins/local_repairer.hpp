#pragma once

#include <map>
#include <string>
#include <vector>

#include "tp/geometry/pose.hpp"
#include "tp/map/cell_region.hpp"
#include "tp/plan/plan_budget.hpp"
#include "tp/plan/plan_outcome.hpp"
#include "tp/plugins/plugin_context.hpp"

namespace tp {

struct RepairRequest {
  Pose2 vehicle;  // where the repair starts (the vehicle's state)
  PlanBudget budget;
};

struct RepairResult {
  PlanStatus status;
  Path detour;  // from the vehicle back onto the backbone
  double cost = 0.0;
  std::size_t rejoin_index = 0;         // sample of the backbone where the detour rejoins
  std::map<std::string, double> stats;  // expansions, updated_edges, ms
};

// An incremental planner that keeps a backbone path valid as the map changes (D* Lite family).
// Lifecycle: configure() once; setBackbone() for each new global path; onMapUpdate() with the
// cells whose cost changed; repair() when the pipeline's trigger fires.
class LocalRepairer {
 public:
  virtual ~LocalRepairer();  // out of line: the vtable lives in tp_core

  virtual void configure(const PlannerContext& context) = 0;
  virtual void setBackbone(const Path& backbone, const Pose2& goal) = 0;
  virtual void onMapUpdate(const std::vector<CellRegion>& changed) = 0;
  virtual RepairResult repair(const RepairRequest& request) = 0;
};

}  // namespace tp
