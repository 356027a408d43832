#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <ompl/base/SpaceInformation.h>
#include <ompl/geometric/planners/informedtrees/BITstar.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>
#include <ompl/util/Console.h>

#include "solver_primitive_set.hpp"
#include "tp/diagnostics.hpp"
#include "tp/ompl/planner_params.hpp"

namespace tp {
namespace {

namespace ob = ompl::base;
namespace og = ompl::geometric;
using ::testing::HasSubstr;

ob::SpaceInformationPtr spaceInformation() {
  ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
  auto si = std::make_shared<ob::SpaceInformation>(
      test::boundedSpace(std::make_shared<test::DubinsPrimitiveSet>(1.0)));
  si->setStateValidityChecker([](const ob::State*) { return true; });
  si->setup();
  return si;
}

std::string error(ob::Planner& p, const std::map<std::string, std::string>& v) {
  try {
    ompl_bridge::applyPlannerParams(p, v, "gp.planner_params");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(PlannerParams, ValuesReachTheParamSet) {
  og::RRTstar rrt(spaceInformation());
  ompl_bridge::applyPlannerParams(
      rrt, {{"range", "2.5"}, {"tree_pruning", "true"}, {"number_sampling_attempts", "40"}}, "p");
  EXPECT_EQ(rrt.getRange(), 2.5);
  EXPECT_TRUE(rrt.getTreePruning());
  EXPECT_EQ(rrt.getNumSamplingAttempts(), 40u);
  ompl_bridge::applyPlannerParams(rrt, {{"tree_pruning", "False"}}, "p");
  EXPECT_FALSE(rrt.getTreePruning());
}

TEST(PlannerParams, UnknownKeysNameTheKeyAndListTheParameters) {
  og::BITstar bit(spaceInformation());
  const std::string e = error(bit, {{"samples_per_btch", "100"}});
  // (Named BITstar until setup() renames it.)
  EXPECT_THAT(e, HasSubstr("gp.planner_params.samples_per_btch: BITstar has no parameter "
                           "'samples_per_btch'; did you mean 'samples_per_batch'?"));
  EXPECT_THAT(e, HasSubstr("BITstar's parameters: delay_rewiring_to_first_solution (bool, 0,1)"));
  EXPECT_THAT(e, HasSubstr("samples_per_batch (unsigned int, 1:1:1000000)"));
}

// OMPL's own parsing would take these silently: "3.5x" as 3.5, "maybe" as false, "-3" wrapped
// around as an unsigned.
TEST(PlannerParams, BadValuesAreErrors) {
  og::RRTstar rrt(spaceInformation());
  rrt.setRange(7.0);
  EXPECT_THAT(error(rrt, {{"range", "3.5x"}}),
              HasSubstr("gp.planner_params.range: '3.5x' is not a valid number for RRTstar's "
                        "parameter 'range'; RRTstar's parameters:"));
  EXPECT_THAT(error(rrt, {{"range", "nan"}}), HasSubstr("not a valid number"));
  EXPECT_THAT(error(rrt, {{"tree_pruning", "maybe"}}), HasSubstr("not a valid bool"));
  EXPECT_THAT(error(rrt, {{"number_sampling_attempts", "-3"}}),
              HasSubstr("not a valid unsigned int"));
  EXPECT_THAT(error(rrt, {{"number_sampling_attempts", "4.5"}}),
              HasSubstr("not a valid unsigned int"));
  EXPECT_EQ(rrt.getRange(), 7.0);  // checked before OMPL sees it: nothing half-applied
}

}  // namespace
}  // namespace tp
