#pragma once

#include <ompl/geometric/PathGeometric.h>

#include <string>
#include <vector>

#include "tp/cost/edge_evaluator.hpp"
#include "tp/ompl/primitive_state_space.hpp"

namespace tp::plugins {

// An OMPL solution re-checked by us, independently of the planner's bookkeeping (SPEC §5: every
// returned path is re-checked before it is executed): each pair of consecutive states is joined
// by the steering primitive the state space drives between them, which must end on the next
// state, respect the turning radius and be admissible for the validity evaluator; the path must
// start on the start and end on the goal. OMPL planners have been seen to return paths that fail
// this (RRTXstatic checks the reverse of the edges it inserts).
struct CheckedPath {
  bool valid = false;
  std::string problem;  // why not, naming the edge and the evaluator's reason
  Path path;            // dense samples, every <= kSampleStep m
  std::vector<Primitive> edges;
  double length_m = 0.0;
  double terrain_cost = 0.0;  // J from the terrain evaluator; +inf where it rejects an edge
  bool terrain_admissible = true;

  static constexpr double kSampleStep = 0.05;  // m
};

struct PathCheckInputs {
  const ompl_bridge::PrimitiveStateSpace* space;
  const EdgeEvaluator* validity;  // decides valid / invalid
  const EdgeEvaluator* terrain;   // prices the path (may be the same)
  Pose2 start, goal;
};

CheckedPath checkPath(const ompl::geometric::PathGeometric& solution, const PathCheckInputs& in);

}  // namespace tp::plugins
