#pragma once

#include <random>

#include "rrt_tree.hpp"
#include "terrain_sampler.hpp"
#include "tp/cost/edge_evaluator.hpp"
#include "tp/plugins/global_planner.hpp"

namespace tp::plugins {

// VD-RRT* (paper Algorithm 1, SPEC §5): an RRT* whose nodes are lattice states, whose samples are
// drawn by roulette on 1 / (1 + c_total) with a goal bias, whose edges are the exact steering
// primitives of the configured primitive set, priced and checked by the shared edge evaluator,
// with the rewiring radius r(n) = gamma sqrt(log n / n). Anytime: it keeps improving until its
// budget and reports each improvement. Deterministic for a seed.
class VdRrtStar final : public GlobalPlanner {
 public:
  static ParamSchema schema();

  void configure(const PlannerContext& context) override;
  PlanResult plan(const PlanRequest& request) override;
  void onMapUpdate(const std::vector<CellRegion>& changed) override;

 private:
  struct Search;  // the state of one plan() call
  std::optional<PlanStatus> checkEndpoints(const PlanRequest& request) const;
  Pose2 sample(const Pose2& start, const Pose2& goal, double best);
  std::optional<Eigen::Vector2d> sampleInformed(const Pose2& start, const Pose2& goal, double best);
  double sampleHeading(const Pose2& from, const Pose2& q);
  double radius(std::size_t n) const;
  double uniform();

  PlannerContext context_;
  double goal_bias_ = 0.05;
  double gamma_ = 0.0;
  double max_edge_ = 5.0;
  std::size_t max_neighbours_ = 100;
  bool snap_ = true;
  std::uint64_t max_iterations_ = 0;
  bool informed_ = true;
  double tree_heading_ = 0.5;
  std::mt19937_64 rng_;
  rrt::TerrainSampler sampler_;
};

}  // namespace tp::plugins
