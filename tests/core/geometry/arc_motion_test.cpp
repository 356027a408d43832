#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "tp/geometry/arc_motion.hpp"

namespace tp {
namespace {

// The stepper rotates a unit vector instead of calling sin/cos; the closed form is the
// reference, over long runs (rounding must not grow with the number of steps) and tiny turns.
TEST(ArcStepper, AgreesWithTheClosedFormOverManySteps) {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> yaw(-M_PI, M_PI), kappa(-3.0, 3.0), u0(-0.1, 0.1);
  for (int trial = 0; trial < 200; ++trial) {
    const Pose2 start{1.5, -2.0, yaw(rng)};
    const double k = trial % 10 == 0 ? 0.0 : trial % 10 == 1 ? 1e-11 : kappa(rng);
    const double du = (trial % 2 ? -1.0 : 1.0) * 0.01, first = u0(rng);
    ArcStepper step(start, k, first, du);
    for (int i = 0; i < 2000; ++i, step.next()) {
      const Pose2 want = advanceAlongArc(start, k, first + i * du);
      const OrientedPose got = step.pose();
      ASSERT_NEAR(got.pose.x, want.x, 1e-10) << "trial " << trial << " step " << i;
      ASSERT_NEAR(got.pose.y, want.y, 1e-10);
      ASSERT_NEAR(got.pose.yaw, want.yaw, 1e-12);
      ASSERT_NEAR(got.cos_yaw, std::cos(want.yaw), 1e-12);
      ASSERT_NEAR(got.sin_yaw, std::sin(want.yaw), 1e-12);
    }
  }
}

TEST(OrientedPose, FromAPoseCarriesItsHeadingsCosineAndSine) {
  const OrientedPose p(Pose2{1.0, 2.0, 0.7});
  EXPECT_EQ(p.cos_yaw, std::cos(0.7));
  EXPECT_EQ(p.sin_yaw, std::sin(0.7));
}

}  // namespace
}  // namespace tp
