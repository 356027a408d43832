#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <ompl/base/ScopedState.h>
#include <ompl/util/Console.h>

#include "solver_primitive_set.hpp"
#include "tp/diagnostics.hpp"
#include "tp/ompl/planner_factory.hpp"
#include "tp/ompl/planner_params.hpp"

namespace tp {
namespace {

namespace ob = ompl::base;
using ::testing::HasSubstr;

ob::ProblemDefinitionPtr problemOn(std::shared_ptr<const PrimitiveSet> set) {
  ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
  auto space = test::boundedSpace(std::move(set));
  auto si = std::make_shared<ob::SpaceInformation>(space);
  si->setStateValidityChecker([](const ob::State*) { return true; });
  si->setup();
  auto pdef = std::make_shared<ob::ProblemDefinition>(si);
  ob::ScopedState<> s(space), g(space);
  ompl_bridge::PrimitiveStateSpace::setPose(s.get(), {10, 10, 0});
  ompl_bridge::PrimitiveStateSpace::setPose(g.get(), {80, 70, 1});
  pdef->setStartAndGoalStates(s, g);
  return pdef;
}

auto dubins() { return problemOn(std::make_shared<test::DubinsPrimitiveSet>(1.0)); }
auto reedsShepp() { return problemOn(std::make_shared<test::ReedsSheppPrimitiveSet>(1.0)); }

TEST(PlannerFactory, MakesEveryKnownPlanner) {
  for (const std::string& name : ompl_bridge::knownPlannerNames()) {
    const auto made = ompl_bridge::makePlanner(name, reedsShepp(), {}, "p", true);
    ASSERT_TRUE(made.planner) << name;
    EXPECT_TRUE(made.planner->isSetup()) << name;
  }
  const auto names = ompl_bridge::knownPlannerNames();
  for (const char* required :
       {"RRTstar", "RRTXstatic", "BITstar", "InformedRRTstar", "PRMstar", "LazyPRMstar"})
    EXPECT_NE(std::find(names.begin(), names.end(), required), names.end()) << required;
}

TEST(PlannerFactory, UnknownNamesListTheKnownOnes) {
  try {
    ompl_bridge::makePlanner("BITstr", dubins(), {}, "p", true);
    ADD_FAILURE() << "accepted";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("unknown OMPL planner 'BITstr' (known: RRT, RRTstar,"));
    EXPECT_THAT(e.what(), HasSubstr("did you mean 'BITstar'?"));
  }
}

TEST(PlannerFactory, KdTreeGoesWhereThePlannerTakesIt) {
  EXPECT_TRUE(ompl_bridge::makePlanner("RRTstar", dubins(), {}, "p", true).kd_tree_nn);
  EXPECT_TRUE(ompl_bridge::makePlanner("RRTXstatic", dubins(), {}, "p", true).kd_tree_nn);
  EXPECT_FALSE(ompl_bridge::makePlanner("RRTstar", dubins(), {}, "p", false).kd_tree_nn);
  EXPECT_FALSE(ompl_bridge::makePlanner("BITstar", dubins(), {}, "p", true).kd_tree_nn);
  EXPECT_FALSE(ompl_bridge::makePlanner("PRMstar", dubins(), {}, "p", true).kd_tree_nn);
}

TEST(PlannerFactory, BitStarRenamesItself) {
  EXPECT_EQ(ompl_bridge::makePlanner("BITstar", dubins(), {}, "p", true).planner->getName(),
            "kBITstar");
  // Its r-disc mode keeps the name.
  EXPECT_EQ(ompl_bridge::makePlanner("BITstar", dubins(), {{"use_k_nearest", "false"}}, "p", true)
                .planner->getName(),
            "BITstar");
}

TEST(PlannerFactory, UndirectedPlannersOnAnAsymmetricSpaceAreFlagged) {
  const auto rrtx = ompl_bridge::makePlanner("RRTXstatic", dubins(), {}, "p", true);
  EXPECT_THAT(ompl_bridge::asymmetryProblem(*rrtx.planner),
              HasSubstr("RRTXstatic assumes that a motion valid one way is valid the other way"));
  EXPECT_NE(ompl_bridge::asymmetryProblem(
                *ompl_bridge::makePlanner("PRMstar", dubins(), {}, "p", true).planner),
            "");
  // Directed planners, and any planner on a symmetric space, are fine.
  EXPECT_EQ(ompl_bridge::asymmetryProblem(
                *ompl_bridge::makePlanner("BITstar", dubins(), {}, "p", true).planner),
            "");
  EXPECT_EQ(ompl_bridge::asymmetryProblem(
                *ompl_bridge::makePlanner("RRT", dubins(), {}, "p", true).planner),
            "");
  EXPECT_EQ(ompl_bridge::asymmetryProblem(
                *ompl_bridge::makePlanner("RRTXstatic", reedsShepp(), {}, "p", true).planner),
            "");
}

}  // namespace
}  // namespace tp
