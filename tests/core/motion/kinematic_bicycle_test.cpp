#include <gtest/gtest.h>

#include <random>

#include "tp/diagnostics.hpp"
#include "tp/motion/kinematic_bicycle.hpp"

namespace tp {
namespace {

// Classical fourth-order Runge-Kutta on the bicycle ODE, the independent reference.
Pose2 rk4(const Pose2& start, double steering, double speed, double duration, double wheelbase,
          int steps) {
  auto f = [&](const std::array<double, 3>& s) {
    return std::array<double, 3>{speed * std::cos(s[2]), speed * std::sin(s[2]),
                                 speed * std::tan(steering) / wheelbase};
  };
  std::array<double, 3> s{start.x, start.y, start.yaw};
  const double h = duration / steps;
  for (int i = 0; i < steps; ++i) {
    auto add = [&](const std::array<double, 3>& k, double c) {
      return std::array<double, 3>{s[0] + c * k[0], s[1] + c * k[1], s[2] + c * k[2]};
    };
    const auto k1 = f(s), k2 = f(add(k1, h / 2)), k3 = f(add(k2, h / 2)), k4 = f(add(k3, h));
    for (int j = 0; j < 3; ++j) s[j] += h / 6 * (k1[j] + 2 * k2[j] + 2 * k3[j] + k4[j]);
  }
  return {s[0], s[1], s[2]};
}

TEST(KinematicBicycle, ClosedFormMatchesRk4OnRandomControls) {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(-1.0, 1.0), pos(-50, 50);
  for (int i = 0; i < 500; ++i) {
    const double wheelbase = 0.5 + 2.5 * std::abs(u(rng));
    const double phi_max = 0.2 + 0.5 * std::abs(u(rng));
    const KinematicBicycle bike(wheelbase, phi_max);
    const double steering = phi_max * u(rng), speed = 3.0 * u(rng),
                 duration = 4.0 * std::abs(u(rng));
    const Pose2 start{pos(rng), pos(rng), M_PI * u(rng)};
    const Pose2 exact = bike.integrate(start, steering, speed, duration);
    const Pose2 numeric = rk4(start, steering, speed, duration, wheelbase, 20000);
    EXPECT_NEAR(exact.x, numeric.x, 1e-8) << i;
    EXPECT_NEAR(exact.y, numeric.y, 1e-8) << i;
    EXPECT_NEAR(exact.yaw, numeric.yaw, 1e-8) << i;
  }
}

TEST(KinematicBicycle, RadiusSteeringAndLimits) {
  const KinematicBicycle bike(1.87, 0.55);
  EXPECT_NEAR(bike.minTurningRadius(), 1.87 / std::tan(0.55), 1e-12);
  EXPECT_NEAR(bike.steeringFor(bike.curvature(0.3)), 0.3, 1e-12);
  EXPECT_NEAR(bike.curvature(0.55), 1.0 / bike.minTurningRadius(), 1e-12);
  EXPECT_THROW(bike.curvature(0.56), std::invalid_argument);
  EXPECT_THROW(KinematicBicycle(0.0, 0.5), InputError);
  EXPECT_THROW(KinematicBicycle(1.0, 1.6), InputError);
}

}  // namespace
}  // namespace tp
