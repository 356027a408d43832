#include <gtest/gtest.h>

#include <cmath>

#include "tp/geometry/arc_motion.hpp"
#include "tp/motion/primitive_sampler.hpp"
#include "tp/pipeline/driven_trail.hpp"

namespace tp {
namespace {

// The vehicle drives forward `length` m on an arc of curvature kappa from `from`, observed
// every centimetre (a 100 Hz tick at 1 m/s); returns where it ends.
Pose2 drive(DrivenTrail& trail, const Pose2& from, double kappa, double length) {
  Pose2 p = from;
  for (double u = 0.01; u <= length + 1e-9; u += 0.01) {
    p = advanceAlongArc(from, kappa, u);
    trail.observe(p);
  }
  return p;
}

TEST(DrivenTrail, BacktrackingRetracesTheArcTheVehicleDrove) {
  DrivenTrail trail(6.0);
  const Pose2 start{2, 3, 0.4};
  const double kappa = 0.5;  // a 2 m radius
  const Pose2 end = drive(trail, start, kappa, 5.0);
  const auto back = trail.backtrack(end, 3.0);
  ASSERT_TRUE(back);
  double driven = 0;
  for (const PrimitiveSegment& s : back->segments) {
    EXPECT_LT(s.length, 0.0);               // all in reverse
    EXPECT_NEAR(s.curvature, kappa, 1e-6);  // on the same circle
    driven -= s.length;
  }
  EXPECT_NEAR(driven, 3.0, 0.1);  // to the knot at or just past 3 m
  // It ends where the vehicle was `driven` m before the end, facing the way it drove.
  const Pose2 expected = advanceAlongArc(start, kappa, 5.0 - driven);
  const Pose2 got = primitiveEnd(*back);
  EXPECT_NEAR(got.x, expected.x, 1e-6);
  EXPECT_NEAR(got.y, expected.y, 1e-6);
  EXPECT_NEAR(wrapAngle(got.yaw - expected.yaw), 0.0, 1e-6);
}

TEST(DrivenTrail, AnSCurveIsRetracedWithinMillimetres) {
  DrivenTrail trail(10.0);
  Pose2 p = drive(trail, {0, 0, 0}, 1.0, 2.0);
  p = drive(trail, p, -1.0, 2.0);
  p = drive(trail, p, 0.0, 1.0);
  const auto back = trail.backtrack(p, 4.5);
  ASSERT_TRUE(back);
  // Every sample of the reverse motion lies on the driven S-curve (densely sampled here).
  std::vector<Pose2> truth;
  for (double u = 0; u <= 2.0; u += 0.001) truth.push_back(advanceAlongArc({0, 0, 0}, 1.0, u));
  const Pose2 mid = advanceAlongArc({0, 0, 0}, 1.0, 2.0);
  for (double u = 0; u <= 2.0; u += 0.001) truth.push_back(advanceAlongArc(mid, -1.0, u));
  const Pose2 last = advanceAlongArc(mid, -1.0, 2.0);
  for (double u = 0; u <= 1.0; u += 0.001) truth.push_back(advanceAlongArc(last, 0.0, u));
  for (const PathSample& q : samplePrimitive(*back, 0.02)) {
    double d = INFINITY;
    for (const Pose2& t : truth) d = std::min(d, std::hypot(t.x - q.pose.x, t.y - q.pose.y));
    EXPECT_LT(d, 2e-3) << "at s = " << q.s;
    EXPECT_TRUE(q.reverse);
  }
}

TEST(DrivenTrail, BackingUpDoesNotLayANewTrail) {
  DrivenTrail trail(10.0);
  const Pose2 end = drive(trail, {0, 0, 0}, 0.0, 4.0);
  const double before = trail.length();
  EXPECT_NEAR(before, 4.0, 0.2);  // within a knot spacing and the first tick
  for (double u = 0.01; u <= 2.0; u += 0.01) trail.observe(advanceAlongArc(end, 0.0, -u));
  EXPECT_EQ(trail.length(), before);
}

TEST(DrivenTrail, KeepsAboutItsLengthAndRefusesABacktrackItHasNoTrailFor) {
  DrivenTrail trail(3.0);
  const Pose2 end = drive(trail, {0, 0, 0}, 0.0, 10.0);
  EXPECT_LE(trail.length(), 3.0 + 0.11);
  EXPECT_GE(trail.length(), 3.0 - 0.11);
  EXPECT_FALSE(trail.backtrack(end, 8.0));  // less than half of it is there
  DrivenTrail empty(3.0);
  EXPECT_FALSE(empty.backtrack(end, 1.0));
}

TEST(DrivenTrail, AfterACutTheTrailGrowsOnFromWhereTheBacktrackEnds) {
  DrivenTrail trail(10.0);
  const Pose2 end = drive(trail, {0, 0, 0}, 0.0, 6.0);
  const auto back2 = trail.backtrack(end, 2.0);
  ASSERT_TRUE(back2);
  trail.cutBackTo(*back2);
  EXPECT_NEAR(trail.length(), 4.0, 0.2);
  // The vehicle backs up to x ~ 4, then drives on to the north-east.
  const Pose2 turned = drive(trail, {4.0, 0.0, 0.0}, 0.5, 1.0);
  EXPECT_NEAR(trail.length(), 5.0, 0.25);
  const auto back = trail.backtrack(turned, 1.0);
  ASSERT_TRUE(back);
  EXPECT_NEAR(back->segments.front().curvature, 0.5, 1e-3);
}

}  // namespace
}  // namespace tp
