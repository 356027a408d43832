#include <gtest/gtest.h>

#include "elevation_mosaic.hpp"

namespace tp::perception {
namespace {

using Fusion = ElevationMosaic::Fusion;

ElevationMosaic mosaic() { return ElevationMosaic(GridGeometry({0, 0}, 0.1, 4, 3), 3.0); }

TEST(ElevationMosaic, StartsUnobserved) {
  const ElevationMosaic m = mosaic();
  EXPECT_FALSE(m.observed({2, 1}));
  EXPECT_TRUE(std::isnan(m.meanLayer()(2, 1)));
  EXPECT_EQ(m.meanLayer().nx(), 4);
  EXPECT_EQ(m.varianceLayer().ny(), 3);
}

// The 1-D Kalman update is the inverse-variance weighted mean.
TEST(ElevationMosaic, FusesAsInverseVarianceWeightedMean) {
  ElevationMosaic m = mosaic();
  EXPECT_EQ(m.fuse({1, 1}, 1.00f, 0.04f), Fusion::initialised);
  EXPECT_EQ(m.fuse({1, 1}, 1.30f, 0.01f), Fusion::fused);
  const double w1 = 1 / 0.04, w2 = 1 / 0.01;
  EXPECT_NEAR(m.mean({1, 1}), (w1 * 1.0 + w2 * 1.3) / (w1 + w2), 1e-6);
  EXPECT_NEAR(m.variance({1, 1}), 1 / (w1 + w2), 1e-8);
  EXPECT_FALSE(m.observed({0, 0}));
}

TEST(ElevationMosaic, VarianceShrinksAsOneOverN) {
  ElevationMosaic m = mosaic();
  for (int i = 0; i < 100; ++i) m.fuse({0, 0}, i % 2 ? 0.51f : 0.49f, 0.0004f);
  EXPECT_NEAR(m.variance({0, 0}), 0.0004 / 100, 1e-9);
  EXPECT_NEAR(m.mean({0, 0}), 0.5, 1e-4);
}

// Far above: another surface (an obstacle) -> kept out. Far below: the estimate rested on
// something -> restart from the lower surface.
TEST(ElevationMosaic, KeepsTheLowestConsistentSurface) {
  ElevationMosaic m = mosaic();
  m.fuse({3, 2}, 0.0f, 0.0001f);
  // Gate 3 sd over the combined sd sqrt(2) * 0.01: 0.0424 m.
  EXPECT_EQ(m.fuse({3, 2}, 0.04f, 0.0001f), Fusion::fused);
  const float before = m.mean({3, 2});
  EXPECT_EQ(m.fuse({3, 2}, 0.5f, 0.0001f), Fusion::rejected_above);
  EXPECT_EQ(m.mean({3, 2}), before);
  EXPECT_EQ(m.fuse({3, 2}, -0.3f, 0.0001f), Fusion::reset_below);
  EXPECT_FLOAT_EQ(m.mean({3, 2}), -0.3f);
  EXPECT_FLOAT_EQ(m.variance({3, 2}), 0.0001f);
}

}  // namespace
}  // namespace tp::perception
