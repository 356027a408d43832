#include "planner_tree.hpp"

#include <ompl/base/PlannerData.h>

#include <set>
#include <utility>

namespace tp::plugins {

std::vector<Primitive> plannerTree(const ompl::base::Planner& planner,
                                   const ompl_bridge::PrimitiveStateSpace& space) {
  ompl::base::PlannerData data(planner.getSpaceInformation());
  planner.getPlannerData(data);
  const bool directed = planner.getSpecs().directed;
  std::vector<Primitive> tree;
  std::set<std::pair<unsigned, unsigned>> seen;
  std::vector<unsigned> targets;
  for (unsigned v = 0; v < data.numVertices(); ++v) {
    data.getEdges(v, targets);
    for (unsigned w : targets) {
      if (!directed && !seen.insert({std::min(v, w), std::max(v, w)}).second) continue;
      tree.push_back(
          space.drivenPrimitive(data.getVertex(v).getState(), data.getVertex(w).getState()));
    }
  }
  return tree;
}

}  // namespace tp::plugins
