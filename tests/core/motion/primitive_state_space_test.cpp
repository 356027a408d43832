#include <gtest/gtest.h>

#include <ompl/base/ScopedState.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/geometric/planners/rrt/RRTXstatic.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>
#include <ompl/util/Console.h>

#include "../ompl_bridge/solver_primitive_set.hpp"
#include "motion_test_pairs.hpp"
#include "tp/motion/dubins_solver.hpp"
#include "tp/motion/lattice_generator.hpp"
#include "tp/motion/primitive_sampler.hpp"
#include "tp/motion/reeds_shepp_solver.hpp"
#include "tp/ompl/primitive_state_space.hpp"

namespace tp {
namespace {

namespace ob = ompl::base;
namespace og = ompl::geometric;

using DubinsSet = test::DubinsPrimitiveSet;
using ReedsSheppSet = test::ReedsSheppPrimitiveSet;

std::shared_ptr<ompl_bridge::PrimitiveStateSpace> spaceOf(std::shared_ptr<const PrimitiveSet> set) {
  return test::boundedSpace(std::move(set));
}

TEST(PrimitiveStateSpace, FlagsAreHonest) {
  auto dubins = spaceOf(std::make_shared<DubinsSet>(1.5));
  EXPECT_FALSE(dubins->hasSymmetricDistance());
  EXPECT_FALSE(dubins->hasSymmetricInterpolate());
  EXPECT_FALSE(dubins->isMetricSpace());
  auto rs = spaceOf(std::make_shared<ReedsSheppSet>(1.5));
  EXPECT_TRUE(rs->hasSymmetricDistance());
  EXPECT_TRUE(rs->hasSymmetricInterpolate());
  EXPECT_TRUE(rs->isMetricSpace());
  EXPECT_NO_THROW(dubins->sanityChecks());
  EXPECT_NO_THROW(rs->sanityChecks());
}

TEST(PrimitiveStateSpace, DistanceAndInterpolationFollowThePrimitives) {
  for (bool reverse : {false, true}) {
    std::shared_ptr<const PrimitiveSet> set;
    if (reverse)
      set = std::make_shared<ReedsSheppSet>(1.5);
    else
      set = std::make_shared<DubinsSet>(1.5);
    auto space = spaceOf(set);
    ob::ScopedState<> a(space), b(space), m(space), n(space);
    for (const auto& p : test::randomPairs(300, 1.5, 21)) {
      ompl_bridge::PrimitiveStateSpace::setPose(a.get(), p.from);
      ompl_bridge::PrimitiveStateSpace::setPose(b.get(), p.to);
      const double d = space->distance(a.get(), b.get());
      EXPECT_NEAR(d,
                  set->distance(ompl_bridge::PrimitiveStateSpace::pose(a.get()),
                                ompl_bridge::PrimitiveStateSpace::pose(b.get())),
                  1e-9 * std::max(1.0, d));
      space->interpolate(a.get(), b.get(), 1.0, m.get());
      EXPECT_TRUE(space->equalStates(m.get(), b.get()));
      space->interpolate(a.get(), b.get(), 0.3, m.get());
      // The state 30% along the primitive: its distances to both ends add up.
      EXPECT_NEAR(space->distance(a.get(), m.get()) + space->distance(m.get(), b.get()), d,
                  1e-6 * std::max(1.0, d));
      if (reverse) {
        EXPECT_EQ(space->distance(a.get(), b.get()), space->distance(b.get(), a.get()));
        space->interpolate(b.get(), a.get(), 0.7, n.get());  // 1 - 0.7 is 0.3 up to rounding
        const Pose2 pm = ompl_bridge::PrimitiveStateSpace::pose(m.get());
        const Pose2 pn = ompl_bridge::PrimitiveStateSpace::pose(n.get());
        EXPECT_NEAR(pm.x, pn.x, 1e-12);
        EXPECT_NEAR(pm.y, pn.y, 1e-12);
        EXPECT_NEAR(wrapAngle(pm.yaw - pn.yaw), 0.0, 1e-12);
      }
    }
  }
}

// OMPL planners run on our steering only: the pair from issue 4, where OMPL 1.5.2's own
// spaces may assert, and RRTXstatic, which checks reversed edges, on the symmetric space.
template <class Planner>
void planIssuePair(std::shared_ptr<const PrimitiveSet> set) {
  ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
  auto space = spaceOf(set);
  og::SimpleSetup ss(space);
  ss.setStateValidityChecker([](const ob::State*) { return true; });
  ob::ScopedState<> start(space), goal(space);
  ompl_bridge::PrimitiveStateSpace::setPose(start.get(), {51.7337, 69.9635, -1.00543});
  ompl_bridge::PrimitiveStateSpace::setPose(goal.get(), {84.6670, 22.6961, 2.98928});
  ss.setStartAndGoalStates(start, goal, 1e-6);
  ss.setPlanner(std::make_shared<Planner>(ss.getSpaceInformation()));
  ss.getSpaceInformation()->setStateValidityCheckingResolution(0.005);
  ASSERT_TRUE(ss.solve(0.5));
  const double direct = space->distance(start.get(), goal.get());
  EXPECT_GE(ss.getSolutionPath().length(), direct * (1 - 1e-9));
}

TEST(PrimitiveStateSpace, RrtStarPlansOnDubinsPrimitives) {
  planIssuePair<og::RRTstar>(std::make_shared<DubinsSet>(1.5));
}
TEST(PrimitiveStateSpace, RrtStarPlansOnReedsSheppPrimitives) {
  planIssuePair<og::RRTstar>(std::make_shared<ReedsSheppSet>(1.5));
}
TEST(PrimitiveStateSpace, RrtxStaticPlansOnReedsSheppPrimitives) {
  planIssuePair<og::RRTXstatic>(std::make_shared<ReedsSheppSet>(1.5));
}

}  // namespace
}  // namespace tp
