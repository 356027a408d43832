#include <gtest/gtest.h>

#include "test_support.hpp"
#include "tp/diagnostics.hpp"
#include "tp/motion/dubins_solver.hpp"
#include "tp/motion/kinematic_bicycle.hpp"
#include "tp/motion/primitive_sampler.hpp"
#include "tp/motion/reeds_shepp_solver.hpp"
#include "tp/motion/state_lattice.hpp"
#include "tp/plugins/plugin_registry.hpp"

namespace tp {
namespace {

class BicyclePluginTest : public ::testing::Test {
 protected:
  std::shared_ptr<PrimitiveSet> make(std::function<void(PluginContext&)> edit = {}) {
    registry_.addDirectory(test::pluginDir());
    auto set = registry_.create<PrimitiveSet>("bicycle");
    PluginContext c;
    c.params =
        ParamValues::defaultsOf(registry_.find(PluginKind::primitive_set, "bicycle")->params);
    c.vehicle.name = "rgator";
    c.vehicle.drive = DriveType::ackermann;
    c.vehicle.wheelbase_m = 1.87;
    c.vehicle.max_steering_angle_rad = 0.55;
    c.vehicle.min_turning_radius_m = 1.87 / std::tan(0.55);
    c.vehicle.speed_mps = 2.0;
    if (edit) edit(c);
    set->configure(c);
    return set;
  }
  PluginRegistry registry_;
};

TEST_F(BicyclePluginTest, RadiusFromWheelbaseAndSteeringLimit) {
  auto set = make();
  EXPECT_NEAR(set->turningRadius(), 1.87 / std::tan(0.55), 1e-12);
  EXPECT_FALSE(set->allowsReverse());
  auto own = make([](PluginContext& c) {
    c.params.set("wheelbase_m", 2.0);
    c.params.set("max_steering_angle_rad", 0.4);
  });
  EXPECT_NEAR(own->turningRadius(), 2.0 / std::tan(0.4), 1e-12);
  // A vehicle that gives only R_min (differential drive file) implies phi_max = atan(L / R_min).
  auto diff = make([](PluginContext& c) {
    c.vehicle.max_steering_angle_rad = 0.0;
    c.vehicle.min_turning_radius_m = 4.0;
  });
  EXPECT_NEAR(diff->turningRadius(), 4.0, 1e-12);
}

// Each segment is a constant-steering arc |phi| <= phi_max driven at the vehicle's speed; the
// closed form of the bicycle model reproduces the primitive segment by segment.
TEST_F(BicyclePluginTest, PrimitivesAreTimedConstantSteeringArcs) {
  for (bool reverse : {false, true}) {
    auto set = make([&](PluginContext& c) { c.params.set("reverse", reverse); });
    const KinematicBicycle model(1.87, 0.55);
    const Pose2 a{3, -1, 0.4}, b{-6, 4, -2.2};
    const auto p = set->steer(a, b);
    ASSERT_TRUE(p);
    EXPECT_DOUBLE_EQ(p->speed_mps, 2.0);
    Pose2 q = a;
    bool any_reverse = false;
    for (const auto& s : p->segments) {
      const double phi = model.steeringFor(s.curvature);
      EXPECT_LE(std::abs(phi), 0.55 + 1e-12);
      const double speed = s.length < 0 ? -2.0 : 2.0;
      q = model.integrate(q, phi, speed, std::abs(s.length) / 2.0);
      any_reverse |= s.length < 0;
    }
    EXPECT_NEAR(q.x, b.x, 1e-9);
    EXPECT_NEAR(q.y, b.y, 1e-9);
    EXPECT_NEAR(wrapAngle(q.yaw - b.yaw), 0.0, 1e-9);
    const double r = set->turningRadius();
    const double expected =
        reverse ? ReedsSheppSolver(r).distance(a, b) : DubinsSolver(r).distance(a, b);
    EXPECT_NEAR(p->length(), expected, 1e-9);
    EXPECT_TRUE(reverse || !any_reverse);
    EXPECT_EQ(set->lattice().allowsReverse(), reverse);
  }
}

TEST_F(BicyclePluginTest, MissingVehicleValuesGetOneClearError) {
  try {
    make([](PluginContext& c) { c.vehicle.wheelbase_m = 0.0; });
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("wheelbase_m is 0"), std::string::npos) << e.what();
  }
  EXPECT_THROW(make([](PluginContext& c) { c.vehicle.speed_mps = 0.0; }), InputError);
}

}  // namespace
}  // namespace tp
