#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>

#include "obstacle_evaluator.hpp"
#include "tp/ompl/planner_factory.hpp"
#include "tp/ompl/terrain_problem.hpp"
#include "tp/plugins/global_planner.hpp"

namespace tp::plugins {

// Any OMPL geometric planner, by name, on our terrain (issue 5, item 2): the state space over
// the configured primitive set, validity and motion checks from the edge evaluator (or from an
// obstacle-only evaluator for geometric baselines), and the objective J(e) or path length.
// Every path OMPL returns is re-checked edge by edge before it is reported as a success.
// Deterministic for a seed under an iteration budget (single-threaded planners).
class OmplPlanner final : public GlobalPlanner {
 public:
  static ParamSchema schema();

  void configure(const PlannerContext& context) override;
  PlanResult plan(const PlanRequest& request) override;
  void onMapUpdate(const std::vector<CellRegion>& changed) override;

 private:
  struct Run;  // one plan() call's OMPL objects and bookkeeping

  ompl_bridge::TerrainProblemSpec problemSpec(bool stop_at_first_solution) const;
  ompl_bridge::MadePlanner makePlanner(const ompl_bridge::TerrainProblem& problem) const;
  const EdgeEvaluator& validity() const;
  std::optional<PlanStatus> checkEndpoints(const PlanRequest& request) const;
  PlanResult finish(Run& run, const PlanRequest& request) const;
  std::string plannerLabel(const ompl::base::Planner& planner) const;

  PlannerContext context_;
  std::string planner_name_;  // as configured
  ompl_bridge::ObjectiveKind objective_ = ompl_bridge::ObjectiveKind::terrain_cost;
  StringMap planner_params_;
  bool kd_tree_ = true;
  bool quiet_setup_ = false;  // an allowed asymmetric space: OMPL's setup warning is known
  std::uint64_t max_iterations_ = 0;
  std::unique_ptr<ObstacleEvaluator> obstacles_;  // validity: obstacles_only
};

}  // namespace tp::plugins
