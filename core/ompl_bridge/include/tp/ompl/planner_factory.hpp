#pragma once

#include <ompl/base/Planner.h>
#include <ompl/base/ProblemDefinition.h>

#include <map>
#include <string>
#include <vector>

namespace tp::ompl_bridge {

// OMPL's geometric planners by the names of their classes ("RRTstar", "BITstar", ...).
std::vector<std::string> knownPlannerNames();  // in a fixed order

struct MadePlanner {
  ompl::base::PlannerPtr planner;
  bool kd_tree_nn = false;  // whether our KdTreeNearestNeighbors was installed
};

// Makes the planner called `name` for the problem `pdef`, passes `params` to its ParamSet
// (applyPlannerParams; `where` names the config key in messages) and sets it up. With
// `kd_tree_nn`, planners whose nearest-neighbour structure stores motions with a state (RRT,
// RRT*, informed RRT*, SORRT*, RRTXstatic) get KdTreeNearestNeighbors; the others (BIT*'s and
// PRM's graphs) keep OMPL's default, which MadePlanner::kd_tree_nn reports. An unknown name is an
// InputError listing the known ones. Its getName() may differ from `name`: BIT* calls itself
// "kBITstar" in its default k-nearest mode.
//
// The order matters in OMPL 1.5.2: setNearestNeighbors() runs setup(), and RRTXstatic's setup()
// dereferences the objective, which exists only once the problem definition is set.
MadePlanner makePlanner(const std::string& name, const ompl::base::ProblemDefinitionPtr& pdef,
                        const std::map<std::string, std::string>& params, const std::string& where,
                        bool kd_tree_nn);

// Why `planner` must not run on its space, or "" when it may: a planner whose specs say it is
// not directed (it assumes a motion valid one way is valid the other way, as roadmaps and
// RRTXstatic do) on a space whose distance or interpolation is asymmetric (Dubins).
std::string asymmetryProblem(const ompl::base::Planner& planner);

}  // namespace tp::ompl_bridge
