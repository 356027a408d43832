#include <gtest/gtest.h>

#include <ompl/base/ScopedState.h>

#include <random>

#include "solver_primitive_set.hpp"
#include "tp/motion/primitive_sampler.hpp"
#include "tp/ompl/primitive_reversal.hpp"

namespace tp {
namespace {

using ompl_bridge::PrimitiveStateSpace;

void expectPose(const Pose2& a, const Pose2& b, double tol) {
  EXPECT_NEAR(a.x, b.x, tol);
  EXPECT_NEAR(a.y, b.y, tol);
  EXPECT_NEAR(wrapAngle(a.yaw - b.yaw), 0.0, tol);
}

TEST(PrimitiveReversal, DrivesTheSameCurveBackwards) {
  const test::ReedsSheppPrimitiveSet set(1.5);
  const Primitive p = *set.steer({1, 2, 0.3}, {6, -1, 2.5});
  const Primitive r = ompl_bridge::reversedPrimitive(p);
  expectPose(r.start, primitiveEnd(p), 0.0);
  expectPose(primitiveEnd(r), p.start, 1e-9);
  EXPECT_NEAR(r.length(), p.length(), 1e-12);
  // Every pose of one is a pose of the other, at the mirrored arc length.
  for (double f : {0.1, 0.37, 0.5, 0.81})
    expectPose(primitivePoseAt(r, f * r.length()), primitivePoseAt(p, (1 - f) * p.length()), 1e-9);
  EXPECT_EQ(ompl_bridge::reversedPrimitive(*set.steer({0, 0, 0}, {3, 0, 0})).word, "S-");
}

// The driven primitive starts on `from` and ends on `to` in both steering directions of a set
// that reverses (PrimitiveStateSpace steers it from the lexicographically smaller pose).
TEST(PrimitiveReversal, DrivenPrimitivesRunFromTheFirstStateToTheSecond) {
  auto space = test::boundedSpace(std::make_shared<test::ReedsSheppPrimitiveSet>(1.0));
  ompl::base::ScopedState<> a(space), b(space);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> pos(0, 20), yaw(-M_PI, M_PI);
  int reversed = 0;
  for (int i = 0; i < 200; ++i) {
    const Pose2 pa{pos(rng), pos(rng), yaw(rng)}, pb{pos(rng), pos(rng), yaw(rng)};
    PrimitiveStateSpace::setPose(a.get(), pa);
    PrimitiveStateSpace::setPose(b.get(), pb);
    const Primitive d = space->drivenPrimitive(a.get(), b.get());
    expectPose(d.start, PrimitiveStateSpace::pose(a.get()), 0.0);
    expectPose(primitiveEnd(d), PrimitiveStateSpace::pose(b.get()), 1e-9);
    EXPECT_NEAR(d.length(), space->distance(a.get(), b.get()), 1e-9);
    reversed += space->primitive(a.get(), b.get()).start.x != pa.x;
  }
  EXPECT_GT(reversed, 50);  // both directions were exercised
}

}  // namespace
}  // namespace tp
