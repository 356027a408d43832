// The steering solvers' kernels (tp/motion/paired_trig.hpp,
// tp/motion/angle.hpp) against long double references and against the C library
// functions they replace.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "tp/motion/angle.hpp"
#include "tp/motion/paired_trig.hpp"

namespace tp::motion {
namespace {

// Uniform in [-1, 1) from the raw 64-bit draws (std distributions are
// implementation-defined).
double unit(std::mt19937_64& rng) { return double(rng() >> 11) * 0x1p-52 - 1.0; }

TEST(PairedTrig, SinCosWithin2Em16OfLongDouble) {
  std::mt19937_64 rng(1);
  double worst = 0.0;
  const double scales[] = {1e-8, 1.0, 4.0, 40.0, 1e3, 1e5};
  for (int i = 0; i < 400000; ++i) {
    double a = unit(rng) * scales[i % 6], b = unit(rng) * scales[(i + 3) % 6];
    if (i % 7 == 0) a = std::round(unit(rng) * 1000.0) * (0.5 * M_PI);  // near a quadrant seam
    const SinCosPair sc = pairedSinCos(Pair{a, b});
    const double lanes[2] = {a, b};
    for (int k = 0; k < 2; ++k) {
      worst = std::max(worst, double(std::abs(sc.sin[k] - sinl(lanes[k]))));
      worst = std::max(worst, double(std::abs(sc.cos[k] - cosl(lanes[k]))));
    }
  }
  EXPECT_LE(worst, 2e-16);
}

TEST(PairedTrig, SinCosBeyondTheReducedRangeIsTheCLibrarys) {
  const double big[] = {1.5e5, -3e7, 1e300, INFINITY, NAN};
  for (double x : big) {
    const SinCosPair sc = pairedSinCos(Pair{x, 0.25});
    if (std::isnan(std::sin(x))) {
      EXPECT_TRUE(std::isnan(sc.sin[0]) && std::isnan(sc.cos[0])) << x;
    } else {
      EXPECT_EQ(sc.sin[0], std::sin(x)) << x;
      EXPECT_EQ(sc.cos[0], std::cos(x)) << x;
    }
    EXPECT_EQ(sc.sin[1], std::sin(0.25));  // the other lane takes the same path
  }
}

TEST(PairedTrig, Atan2Within4Em16OfLongDouble) {
  std::mt19937_64 rng(2);
  double worst = 0.0;
  for (int i = 0; i < 400000; ++i) {
    double y = unit(rng), x = unit(rng);
    switch (i % 8) {
      case 1:
        y *= 1e-12;
        break;  // on the x axis
      case 2:
        x *= 1e-12;
        break;  // on the y axis
      case 3:
        x = y * (1.0 + 1e-13 * unit(rng));
        break;  // the diagonal
      case 4:
        x = -y;
        break;  // the anti-diagonal
      case 5:
        y = x * 0.41421356237309503 * (1.0 + 1e-13 * unit(rng));
        break;  // tan(pi/8)
      case 6:
        y *= 1e-300;
        x *= 1e-300;
        break;  // tiny vectors
      default:
        break;
    }
    const Pair a = pairedAtan2(Pair{y, -x}, Pair{x, y});
    worst = std::max(worst, double(std::abs(a[0] - atan2l(y, x))));
    worst = std::max(worst, double(std::abs(a[1] - atan2l(-x, y))));
    EXPECT_LE(std::abs(a[0]), M_PI);
  }
  EXPECT_LE(worst, 4e-16);
}

TEST(PairedTrig, Atan2OfTheAxesAndTheNullVector) {
  const Pair a = pairedAtan2(Pair{0.0, 1.0}, Pair{1.0, 0.0});
  EXPECT_EQ(a[0], 0.0);
  EXPECT_EQ(a[1], M_PI / 2);
  const Pair b = pairedAtan2(Pair{0.0, -1.0}, Pair{-1.0, 0.0});
  EXPECT_EQ(b[0], M_PI);  // the double nearest pi, as std::atan2 gives
  EXPECT_EQ(b[1], -M_PI / 2);
  EXPECT_EQ(branchFreeAtan2(0.0, 0.0), 0.0);
  EXPECT_EQ(branchFreeAtan2(1.0, 1.0), M_PI / 4);
}

TEST(PairedTrig, SqrtIsCorrectlyRounded) {
  const Pair r = pairedSqrt(Pair{2.0, 1e-300});
  EXPECT_EQ(r[0], std::sqrt(2.0));
  EXPECT_EQ(r[1], std::sqrt(1e-300));
}

TEST(Angle, NearestIntegerIsNearbyint) {
  const double xs[] = {
      0.5,        1.5,    2.5,          -0.5,          -1.5,         0.49999999999999994,
      1e15 + 0.5, 0x1p51, 0x1p51 + 0.5, -0x1p51 - 1.5, 0x1p51 + 1.0, 1e300,
      -7.25,      3.0};
  for (double x : xs) EXPECT_EQ(nearestInteger(x), std::nearbyint(x)) << x;
  EXPECT_TRUE(std::isnan(nearestInteger(NAN)));
  std::mt19937_64 rng(3);
  for (int i = 0; i < 100000; ++i) {
    const double x = unit(rng) * 1e6;
    EXPECT_EQ(nearestInteger(x), std::nearbyint(x));
  }
}

TEST(Angle, Mod2PiAndWrapPiKeepTheirContracts) {
  std::mt19937_64 rng(4);
  for (int i = 0; i < 100000; ++i) {
    const double a = unit(rng) * (i % 2 ? 7.0 : 1e4);
    const double r = mod2Pi(a);
    EXPECT_GE(r, 0.0);
    EXPECT_LT(r, kTwoPi - 1e-12);
    EXPECT_NEAR(std::remainder(r - a, kTwoPi), 0.0, 1e-11);
    const double w = wrapPi(a);
    EXPECT_EQ(w, a - kTwoPi * std::nearbyint(a / kTwoPi));
    EXPECT_LE(std::abs(w), kPi + 1e-15);
  }
  EXPECT_EQ(mod2Pi(kTwoPi - 1e-13), 0.0);  // snapped
  EXPECT_EQ(mod2Pi(-1e-13, 0.0), -1e-13 + kTwoPi);
  EXPECT_EQ(mod2Pi(3.0), 3.0);
}

}  // namespace
}  // namespace tp::motion
