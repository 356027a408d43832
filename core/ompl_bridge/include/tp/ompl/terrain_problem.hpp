#pragma once

#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/SpaceInformation.h>

#include <memory>

#include "tp/cost/edge_evaluator.hpp"
#include "tp/map/terrain_map.hpp"
#include "tp/ompl/motion_evaluator.hpp"
#include "tp/ompl/primitive_state_space.hpp"

namespace tp::ompl_bridge {

enum class ObjectiveKind { terrain_cost, path_length };

// What an OMPL planning problem on our terrain is made of. `validity` decides which states and
// motions are valid; `cost` prices motions for the terrain objective (they are usually the same
// evaluator; a geometric baseline checks only obstacles). Everything is borrowed and must
// outlive the problem.
struct TerrainProblemSpec {
  const TerrainMap* map = nullptr;
  const PrimitiveSet* primitives = nullptr;
  const EdgeEvaluator* validity = nullptr;
  const EdgeEvaluator* cost = nullptr;
  ObjectiveKind objective = ObjectiveKind::terrain_cost;
  // The objective is satisfied by any solution, so optimising planners stop at the first one.
  bool stop_at_first_solution = false;
};

// One query, ready for a planner: the primitive state space over the map's extent, validity
// checker and motion validator backed by the evaluator, the start, the goal (a GoalState met
// within kGoalTolerance of steering distance — reached by goal samples, which are exact) and the
// objective. Fresh OMPL objects per query: with seedOmpl() before, a query is reproducible.
struct TerrainProblem {
  std::shared_ptr<PrimitiveStateSpace> space;
  ompl::base::SpaceInformationPtr si;
  ompl::base::ProblemDefinitionPtr pdef;
  std::shared_ptr<const MotionEvaluator> validity;
  std::shared_ptr<const MotionEvaluator> cost;  // the same object when spec.cost == validity

  static constexpr double kGoalTolerance = 1e-6;  // m of steering distance
};

TerrainProblem makeTerrainProblem(const TerrainProblemSpec& spec, const Pose2& start,
                                  const Pose2& goal);

}  // namespace tp::ompl_bridge
