#pragma once

#include <ompl/base/Planner.h>

#include <map>
#include <string>

namespace tp::ompl_bridge {

// Passes `values` (key -> YAML text) to the planner's ParamSet, after checking each one, since
// OMPL itself only logs a warning and carries on: a key the planner does not declare, or a
// value that does not parse completely as the parameter's type (OMPL would read "5abc" as 5 and
// anything but "true"/"1" as false), is an InputError naming the key and listing the planner's
// parameters with their types and OMPL's suggested ranges. `where` prefixes the messages (e.g.
// "global_planner.planner_params").
void applyPlannerParams(ompl::base::Planner& planner,
                        const std::map<std::string, std::string>& values, const std::string& where);

// "name (type, suggested range)" for each parameter the planner declares, comma-separated.
std::string describePlannerParams(const ompl::base::Planner& planner);

}  // namespace tp::ompl_bridge
