#include "tp/ompl/planner_factory.hpp"

#include <ompl/base/SpaceInformation.h>
#include <ompl/geometric/planners/informedtrees/ABITstar.h>
#include <ompl/geometric/planners/informedtrees/BITstar.h>
#include <ompl/geometric/planners/prm/LazyPRMstar.h>
#include <ompl/geometric/planners/prm/PRMstar.h>
#include <ompl/geometric/planners/rrt/InformedRRTstar.h>
#include <ompl/geometric/planners/rrt/RRT.h>
#include <ompl/geometric/planners/rrt/RRTXstatic.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>
#include <ompl/geometric/planners/rrt/SORRTstar.h>

#include <functional>
#include <utility>

#include "tp/config/schema_validation.hpp"
#include "tp/diagnostics.hpp"
#include "tp/ompl/kd_tree_nearest_neighbors.hpp"
#include "tp/ompl/planner_params.hpp"

namespace tp::ompl_bridge {

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace {

struct Request {
  const ob::ProblemDefinitionPtr& pdef;
  const std::map<std::string, std::string>& params;
  const std::string& where;
  bool kd_tree;
};
using Maker = std::function<MadePlanner(const Request&)>;

template <class P>
std::shared_ptr<P> configured(const Request& r) {
  auto p = std::make_shared<P>(r.pdef->getSpaceInformation());
  p->setProblemDefinition(r.pdef);
  applyPlannerParams(*p, r.params, r.where);
  return p;
}

// Planners whose nearest-neighbour structure can take ours (its elements hold `->state`).
// setNearestNeighbors() clears the planner and runs setup().
template <class P>
MadePlanner withKdTree(const Request& r) {
  auto p = configured<P>(r);
  if (r.kd_tree)
    p->template setNearestNeighbors<KdTreeNearestNeighbors>();
  else
    p->setup();
  return {p, r.kd_tree};
}

// Planners whose graph vertices are not states (BIT*, PRM's boost graph): OMPL's default.
template <class P>
MadePlanner plain(const Request& r) {
  auto p = configured<P>(r);
  p->setup();
  return {p, false};
}

const std::vector<std::pair<std::string, Maker>>& table() {
  static const std::vector<std::pair<std::string, Maker>> t = {
      {"RRT", withKdTree<og::RRT>},
      {"RRTstar", withKdTree<og::RRTstar>},
      {"InformedRRTstar", withKdTree<og::InformedRRTstar>},
      {"SORRTstar", withKdTree<og::SORRTstar>},
      {"RRTXstatic", withKdTree<og::RRTXstatic>},
      {"BITstar", plain<og::BITstar>},
      {"ABITstar", plain<og::ABITstar>},
      {"PRMstar", plain<og::PRMstar>},
      {"LazyPRMstar", plain<og::LazyPRMstar>},
  };
  return t;
}

}  // namespace

std::vector<std::string> knownPlannerNames() {
  std::vector<std::string> names;
  for (const auto& [name, make] : table()) names.push_back(name);
  return names;
}

MadePlanner makePlanner(const std::string& name, const ob::ProblemDefinitionPtr& pdef,
                        const std::map<std::string, std::string>& params, const std::string& where,
                        bool kd_tree_nn) {
  for (const auto& [n, make] : table())
    if (n == name) return make({pdef, params, where, kd_tree_nn});
  std::string msg =
      "unknown OMPL planner '" + name + "' (known: " + joinedNames(knownPlannerNames()) + ")";
  const std::string near = closestMatch(name, knownPlannerNames());
  if (!near.empty()) msg += "; did you mean '" + near + "'?";
  throw InputError(msg);
}

std::string asymmetryProblem(const ob::Planner& planner) {
  const auto& space = *planner.getSpaceInformation()->getStateSpace();
  const bool symmetric = space.hasSymmetricDistance() && space.hasSymmetricInterpolate();
  if (symmetric || planner.getSpecs().directed) return "";
  return planner.getName() +
         " assumes that a motion valid one way is valid the other way (its OMPL specs say it "
         "is not directed), but the state space '" +
         space.getName() +
         "' has an asymmetric distance or interpolation (a forward-only primitive set such as "
         "Dubins): it may return paths whose edges were only checked in reverse";
}

}  // namespace tp::ompl_bridge
