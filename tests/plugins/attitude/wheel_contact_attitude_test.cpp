#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "test_support.hpp"
#include "tp/plugins/plugin_registry.hpp"
#include "wheel_contact_attitude.hpp"

namespace tp {
namespace {

// A plane h = a x + b y on a dyadic grid with dyadic slopes: every stored float is exact, so
// bilinear settling reproduces the plane to double precision.
TerrainMap plane(double a, double b) {
  TerrainMap m(GridGeometry({0, 0}, 0.5, 64, 64));
  auto& h = m.addFloatLayer(layers::kElevation);
  for (int iy = 0; iy < 64; ++iy)
    for (int ix = 0; ix < 64; ++ix) {
      const auto c = m.geometry().cellCenter({ix, iy});
      h(ix, iy) = float(a * c.x() + b * c.y());
    }
  return m;
}

TEST(WheelContactAttitude, ClosedFormOnTiltedPlanesAtManyHeadings) {
  std::mt19937_64 rng(11);
  std::uniform_int_distribution<int> slope(-12, 12);
  std::uniform_real_distribution<double> yaw(-M_PI, M_PI), pos(8.0, 24.0);
  for (int trial = 0; trial < 200; ++trial) {
    const double a = slope(rng) / 16.0, b = slope(rng) / 16.0;
    const TerrainMap m = plane(a, b);
    for (int k = 0; k < 20; ++k) {
      const Pose2 p{pos(rng), pos(rng), yaw(rng)};
      const auto att = attitude::settledAttitude(m.floatLayer(layers::kElevation), m.geometry(), p,
                                                 0.131, 0.188);
      const double su = a * std::cos(p.yaw) + b * std::sin(p.yaw);
      const double sv = -a * std::sin(p.yaw) + b * std::cos(p.yaw);
      EXPECT_NEAR(att.pitch, std::atan(std::abs(su)), 1e-9);
      EXPECT_NEAR(att.roll, std::atan(std::abs(sv) / std::sqrt(1 + su * su)), 1e-9);
      EXPECT_NEAR(std::cos(att.pitch) * std::cos(att.roll), 1.0 / std::sqrt(1 + a * a + b * b),
                  1e-9);
    }
  }
}

TEST(WheelContactAttitude, TheNaiveRollIsWrongWhenPitched) {
  // Heading +x on h = x + 0.5 y: pitched and rolled at once.
  const TerrainMap m = plane(1.0, 0.5);
  const auto att = attitude::settledAttitude(m.floatLayer(layers::kElevation), m.geometry(),
                                             Pose2{16, 16, 0}, 0.2, 0.2);
  const double naive = std::atan(0.5);  // atan((h_left - h_right) / T)
  EXPECT_NEAR(att.roll, std::atan(0.5 / std::sqrt(2.0)), 1e-12);
  EXPECT_GT(std::abs(att.roll - naive), 0.05);
}

TEST(AttitudeCost, PenaltyAndLethalLimitsFromTheVehicle) {
  PluginRegistry registry;
  registry.addDirectory(test::pluginDir());
  auto term = registry.create<CostTerm>("attitude");
  PluginContext c;
  c.params = ParamValues::defaultsOf(registry.find(PluginKind::cost_term, "attitude")->params);
  c.vehicle.wheelbase_m = 0.4;
  c.vehicle.track_m = 0.4;
  c.vehicle.pitch_limit_rad = 0.5;
  c.vehicle.roll_limit_rad = 0.4;
  term->configure(c);
  ASSERT_TRUE(term->isPoseTerm());
  // Climbing straight up a slope of atan(0.25) = 0.245 rad: below alpha_max = 0.3 -> free.
  EXPECT_EQ(term->evaluatePose(plane(0.25, 0.0), Pose2{16, 16, 0}).cost, 0.0);
  // atan(0.4375) = 0.4124 rad: penalised (0.4124 - 0.3) / 0.3, not lethal.
  const auto mid = term->evaluatePose(plane(0.4375, 0.0), Pose2{16, 16, 0});
  EXPECT_NEAR(mid.cost, (std::atan(0.4375) - 0.3) / 0.3, 1e-9);
  EXPECT_FALSE(mid.lethal);
  // Across the same slope: roll 0.4124 > roll limit 0.4 -> lethal, with the reason.
  const auto side = term->evaluatePose(plane(0.4375, 0.0), Pose2{16, 16, M_PI / 2});
  EXPECT_TRUE(side.lethal);
  EXPECT_NE(side.reason.find("roll"), std::string::npos);
}

}  // namespace
}  // namespace tp
