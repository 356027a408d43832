#include <gtest/gtest.h>

#include "tp/geometry/arc_motion.hpp"
#include "tp/motion/primitive_sampler.hpp"

namespace tp {
namespace {

Primitive lsr() {
  Primitive p;
  p.start = {1.0, -2.0, 3.0};  // yaw near pi: the samples wrap
  p.segments = {{'L', 1.0 / 1.5, 2.0}, {'S', 0.0, 1.0}, {'R', -1.0 / 1.5, 2.0}};
  p.word = "LSR";
  return p;
}

TEST(PrimitiveSampler, StepsAreAtMostMaxStepAndSegmentEndsAreSamples) {
  const Primitive p = lsr();
  const Path path = samplePrimitive(p, 0.05);
  ASSERT_GE(path.size(), 101u);
  EXPECT_DOUBLE_EQ(path.front().s, 0.0);
  EXPECT_NEAR(path.back().s, 5.0, 1e-12);
  for (std::size_t i = 1; i < path.size(); ++i) {
    EXPECT_LE(path[i].s - path[i - 1].s, 0.05 + 1e-12);
    EXPECT_GT(path[i].s, path[i - 1].s);
    EXPECT_GE(path[i].pose.yaw, -M_PI);
    EXPECT_LT(path[i].pose.yaw, M_PI);
  }
  bool at_2 = false, at_3 = false;
  for (const auto& s : path)
    at_2 |= std::abs(s.s - 2.0) < 1e-12, at_3 |= std::abs(s.s - 3.0) < 1e-12;
  EXPECT_TRUE(at_2 && at_3) << "segment boundaries must be samples";
}

TEST(PrimitiveSampler, EverySampleLiesOnTheClosedFormCurve) {
  const Primitive p = lsr();
  for (const auto& s : samplePrimitive(p, 0.05)) {
    const Pose2 exact = primitivePoseAt(p, s.s);
    EXPECT_NEAR(s.pose.x, exact.x, 1e-12);
    EXPECT_NEAR(s.pose.y, exact.y, 1e-12);
    EXPECT_NEAR(wrapAngle(s.pose.yaw - exact.yaw), 0.0, 1e-12);
  }
  const Pose2 end = primitiveEnd(p), last = samplePrimitive(p, 0.05).back().pose;
  EXPECT_NEAR(end.x, last.x, 1e-12);
  EXPECT_NEAR(end.y, last.y, 1e-12);
}

TEST(PrimitiveSampler, CurvatureAndReverseFollowTheSegments) {
  Primitive p;
  p.start = {0, 0, 0};
  p.segments = {{'L', 1.0, -0.5}, {'S', 0.0, 0.0}, {'R', -1.0, 0.25}};
  const Path path = samplePrimitive(p, 0.1);
  EXPECT_TRUE(path.front().reverse);
  EXPECT_DOUBLE_EQ(path.front().curvature, 1.0);
  EXPECT_FALSE(path.back().reverse);
  EXPECT_DOUBLE_EQ(path.back().curvature, -1.0);
  // The sample at the cusp starts the forward R segment.
  for (const auto& s : path) {
    if (std::abs(s.s - 0.5) < 1e-12) {
      EXPECT_DOUBLE_EQ(s.curvature, -1.0);
    }
  }
  EXPECT_NEAR(path.back().s, 0.75, 1e-12);
}

TEST(PrimitiveSampler, ReusesTheOutputBufferAndRejectsBadSteps) {
  Path out;
  samplePrimitive(lsr(), 0.05, out);
  const auto* data = out.data();
  samplePrimitive(lsr(), 0.05, out);
  EXPECT_EQ(out.data(), data);
  EXPECT_THROW(samplePrimitive(lsr(), 0.0), std::invalid_argument);
  EXPECT_THROW(samplePrimitive(lsr(), NAN), std::invalid_argument);
  EXPECT_THROW(primitivePoseAt(lsr(), 5.1), std::out_of_range);
  EXPECT_THROW(primitivePoseAt(lsr(), -0.1), std::out_of_range);
}

TEST(PrimitiveSampler, EmptyPrimitiveIsItsStart) {
  Primitive p;
  p.start = {1, 2, 3};
  const Path path = samplePrimitive(p, 0.05);
  ASSERT_EQ(path.size(), 1u);
  EXPECT_DOUBLE_EQ(path[0].pose.x, 1.0);
}

}  // namespace
}  // namespace tp
