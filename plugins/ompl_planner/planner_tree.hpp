#pragma once

#include <ompl/base/Planner.h>

#include <vector>

#include "tp/ompl/primitive_state_space.hpp"

namespace tp::plugins {

// The edges an OMPL planner explored (its PlannerData), each as the primitive driven from the
// edge's source to its target, for pictures (PlanRequest::record_tree). An undirected planner's
// edge that OMPL lists both ways is drawn once.
std::vector<Primitive> plannerTree(const ompl::base::Planner& planner,
                                   const ompl_bridge::PrimitiveStateSpace& space);

}  // namespace tp::plugins
