#include "judge.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "rigid_wheel_sinkage.hpp"
#include "sim_test_world.hpp"
#include "terrain_contact.hpp"

namespace tp::sim {
namespace {

using test::jackal;
using test::truthPlane;

TEST(TerrainContact, PlaneGivesClosedFormPitchAndRoll) {
  // SPEC §3: on h = a x + b y, |pitch| = atan|s_u|, |roll| = atan(|s_v| / sqrt(1 + s_u^2)).
  const double a = 0.2, b = -0.1;
  const TerrainMap m = truthPlane(200, 200, 0.1, a, b);
  const Vehicle v = jackal();
  for (double yaw : {0.0, 0.7, 2.0, -2.5}) {
    const TerrainContact c = settle(m, layers::kElevation, v, {10.0, 10.0, yaw});
    ASSERT_TRUE(c.known);
    const double su = a * std::cos(yaw) + b * std::sin(yaw);
    const double sv = -a * std::sin(yaw) + b * std::cos(yaw);
    EXPECT_NEAR(c.pitch, -std::atan(su), 1e-6) << yaw;  // climbing (su > 0) is nose up
    EXPECT_NEAR(c.roll, std::atan(sv / std::sqrt(1.0 + su * su)), 1e-6) << yaw;
    EXPECT_NEAR(c.z, a * 10.0 + b * 10.0, 1e-5);
    EXPECT_NEAR(std::cos(c.pitch) * std::cos(c.roll), 1.0 / std::sqrt(1 + a * a + b * b), 1e-6);
  }
}

TEST(RigidWheelSinkage, MatchesTheRimPressureIntegral) {
  // W = b * integral over the front half chord of (k_c/b + k_phi) (z - x^2/D)^n dx, by a
  // midpoint rule: an independent check of the closed form with I(n).
  const double R = 0.098, b = 0.04, W = 17.0 * 9.80665 / 4;
  for (double n : {0.6, 0.8, 1.0, 1.2, 1.5}) {
    const double k_c = 2.0e3, k_phi = 5.0e5;
    const double z = rigidWheelSinkage(W, R, b, k_c, k_phi, n);
    ASSERT_TRUE(std::isfinite(z));
    const double D = 2 * R, x0 = std::sqrt(D * z);
    const int steps = 200000;
    double load = 0;
    for (int i = 0; i < steps; ++i) {
      const double x = (i + 0.5) * x0 / steps;
      load += b * (k_c / b + k_phi) * std::pow(z - x * x / D, n) * (x0 / steps);
    }
    EXPECT_NEAR(load, W, 1e-4 * W) << "n = " << n;
  }
  EXPECT_TRUE(std::isinf(rigidWheelSinkage(W, R, b, 1e3, 1e6, 2.0)));
  EXPECT_TRUE(std::isinf(rigidWheelSinkage(W, R, b, 0.0, 0.0, 1.0)));
}

TEST(Judge, FlatPavementIsFine) {
  const TerrainMap m = truthPlane(100, 100, 0.1, 0.0, 0.0);
  const Judge judge(m, jackal(), {});
  EXPECT_FALSE(judge.check({5.0, 5.0, 0.3}).has_value());
}

TEST(Judge, CatchesAPlantedCollisionAtItsCell) {
  TerrainMap m = truthPlane(100, 100, 0.1, 0.0, 0.0);
  m.floatLayer(layers::kOccupancy)(60, 50) = 1.0f;  // centre (6.05, 5.05)
  const Judge judge(m, jackal(), {});
  // The body reaches 0.254 m ahead of its centre: a centre 0.2 m short of the cell's near edge
  // touches it, 0.3 m short does not.
  const auto hit = judge.check({6.0 - 0.2, 5.05, 0.0});
  ASSERT_TRUE(hit.has_value());
  EXPECT_EQ(hit->outcome, Outcome::collision);
  EXPECT_NEAR(hit->where.x(), 6.05, 1e-9);
  EXPECT_NEAR(hit->where.y(), 5.05, 1e-9);
  EXPECT_FALSE(judge.check({6.0 - 0.3, 5.05, 0.0}).has_value());
  // Turned 90 degrees the body is only 0.215 m half-wide: 0.3 m short is still clear.
  EXPECT_FALSE(judge.check({6.0 - 0.23, 5.05, M_PI / 2}).has_value());
}

TEST(Judge, CatchesAnAttitudeViolationOnASteepRamp) {
  const Vehicle v = jackal();
  // A ramp steeper than the pitch limit along x, gentler than it along y.
  const double steep = std::tan(v.pitch_limit_rad + 0.05);
  const TerrainMap m = truthPlane(100, 100, 0.1, steep, 0.0);
  const Judge judge(m, v, {});
  const auto up = judge.check({5.0, 5.0, 0.0});
  ASSERT_TRUE(up.has_value());
  EXPECT_EQ(up->outcome, Outcome::attitude);
  EXPECT_NE(up->detail.find("pitch"), std::string::npos);
  // Across the same ramp the vehicle rolls by atan(steep) > roll limit.
  const auto across = judge.check({5.0, 5.0, M_PI / 2});
  ASSERT_TRUE(across.has_value());
  EXPECT_NE(across->detail.find("roll"), std::string::npos);
  // A ramp just inside both limits passes.
  const TerrainMap gentle = truthPlane(100, 100, 0.1, std::tan(v.roll_limit_rad - 0.02), 0.0);
  EXPECT_FALSE(Judge(gentle, v, {}).check({5.0, 5.0, 0.0}).has_value());
}

TEST(Judge, CatchesImmobilisationInSoftSand) {
  const Vehicle v = jackal();
  // Loose sand below its nominal stiffness (the -20% corner of SPEC's box, n +20%) sinks the
  // Jackal's 4 kg wheels past z/R = 0.8; pavement does not.
  const TerrainMap sand = truthPlane(100, 100, 0.1, 0, 0, 0.8 * 2.0e3, 0.8 * 5.0e5, 1.2 * 1.2);
  const double z = rigidWheelSinkage(v.wheelLoadN(), v.wheel_radius_m, v.tyre_width_m, 0.8 * 2.0e3,
                                     0.8 * 5.0e5, 1.44);
  ASSERT_GE(z / v.wheel_radius_m, v.sinkage_limit);
  const auto stuck = Judge(sand, v, {}).check({5.0, 5.0, 0.0});
  ASSERT_TRUE(stuck.has_value());
  EXPECT_EQ(stuck->outcome, Outcome::immobilized);
  const TerrainMap pavement = truthPlane(100, 100, 0.1, 0, 0);
  EXPECT_FALSE(Judge(pavement, v, {}).check({5.0, 5.0, 0.0}).has_value());
}

TEST(Judge, LeavingTheMapIsACollision) {
  const TerrainMap m = truthPlane(100, 100, 0.1, 0.0, 0.0);
  const auto out = Judge(m, jackal(), {}).check({0.1, 5.0, 0.0});
  ASSERT_TRUE(out.has_value());
  EXPECT_EQ(out->outcome, Outcome::collision);
}

}  // namespace
}  // namespace tp::sim
