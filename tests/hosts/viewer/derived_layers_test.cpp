#include "derived_layers.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "rigid_wheel_sinkage.hpp"
#include "sim_world.hpp"

namespace tp::viewer {
namespace {

TEST(DerivedLayers, SlopeOfAPlaneIsItsAngleEverywhere) {
  TerrainMap map(GridGeometry({0.0, 0.0}, 0.5, 6, 4));
  FloatLayer& h = map.addFloatLayer(layers::kElevation);
  for (int iy = 0; iy < 4; ++iy)
    for (int ix = 0; ix < 6; ++ix) h(ix, iy) = float(0.3 * 0.5 * ix + 0.4 * 0.5 * iy);
  const FloatLayer s = slopeAngle(map);
  for (float v : s.data()) EXPECT_NEAR(v, std::atan(0.5), 1e-6);  // |∇h| = hypot(0.3, 0.4)
}

TEST(DerivedLayers, SlopeIsUnknownBesideUnknownGround) {
  TerrainMap map(GridGeometry({0.0, 0.0}, 1.0, 3, 3));
  map.addFloatLayer(layers::kElevation, 0.0f)(1, 1) = kUnknown;
  const FloatLayer s = slopeAngle(map);
  EXPECT_TRUE(std::isnan(s(1, 0)));
  EXPECT_TRUE(std::isnan(s(1, 1)));
  EXPECT_TRUE(std::isnan(s(0, 1)));
  EXPECT_FLOAT_EQ(s(0, 0), 0.0f);  // its differences do not reach the centre cell
}

TEST(DerivedLayers, TrueSinkageFollowsTheRigidWheelClosedForm) {
  TerrainMap truth(GridGeometry({0.0, 0.0}, 1.0, 2, 1));
  truth.addFloatLayer(layers::kTrueKc, 0.0f).data() = {900.0f, 900.0f};
  truth.addFloatLayer(layers::kTrueKphi, 0.0f).data() = {150000.0f, 1500000.0f};
  truth.addFloatLayer(layers::kTrueN, 1.0f);
  Vehicle v;
  v.mass_kg = 20.0;
  v.wheels = 4;
  v.wheel_radius_m = 0.1;
  v.tyre_width_m = 0.05;
  const FloatLayer z = trueSinkageRatio(truth, v);
  // n = 1: the rim integral is 2/3, so W = (k_c + b k_phi) sqrt(D) (2/3) z^(3/2).
  for (int ix = 0; ix < 2; ++ix) {
    const double k = 900.0 + 0.05 * truth.floatLayer(layers::kTrueKphi)(ix, 0);
    const double zz = std::pow(v.wheelLoadN() / (k * std::sqrt(0.2) * 2.0 / 3.0), 2.0 / 3.0);
    EXPECT_NEAR(z(ix, 0), zz / 0.1, 1e-5 * zz / 0.1);
  }
  EXPECT_GT(z(0, 0), z(1, 0));  // the softer soil sinks deeper
}

TEST(DerivedLayers, TrueSinkageIsUnknownWhereTheSoilIs) {
  TerrainMap truth(GridGeometry({0.0, 0.0}, 1.0, 2, 1));
  truth.addFloatLayer(layers::kTrueKc, 900.0f)(1, 0) = kUnknown;
  truth.addFloatLayer(layers::kTrueKphi, 1.5e5f);
  truth.addFloatLayer(layers::kTrueN, 1.0f);
  Vehicle v;
  v.mass_kg = 20.0;
  v.wheel_radius_m = 0.1;
  v.tyre_width_m = 0.05;
  const FloatLayer z = trueSinkageRatio(truth, v);
  EXPECT_TRUE(std::isfinite(z(0, 0)));
  EXPECT_TRUE(std::isnan(z(1, 0)));
}

}  // namespace
}  // namespace tp::viewer
