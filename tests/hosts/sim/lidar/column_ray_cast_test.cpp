#include "column_ray_cast.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "reference_ray_cast.hpp"
#include "test_support.hpp"
#include "tp/random/portable_draws.hpp"

namespace tp::sim {
namespace {

double between(std::mt19937_64& rng, double lo, double hi) { return uniformDraw(rng, lo, hi); }

// Rolling ground, a few raised blocks (obstacles with vertical sides) and unknown holes.
FloatLayer randomWorld(int nx, int ny, std::mt19937_64& rng) {
  FloatLayer f(nx, ny, 0.0f);
  const double fx = between(rng, 0.05, 0.5), fy = between(rng, 0.05, 0.5);
  for (int iy = 0; iy < ny; ++iy)
    for (int ix = 0; ix < nx; ++ix)
      f(ix, iy) = float(std::sin(fx * ix) * std::cos(fy * iy) + 0.3 * unitDraw(rng));
  auto paint = [&](float value) {
    const int w = 1 + int(rng() % 4), h = 1 + int(rng() % 4);
    const int x0 = int(rng() % unsigned(nx)), y0 = int(rng() % unsigned(ny));
    for (int iy = y0; iy < std::min(ny, y0 + h); ++iy)
      for (int ix = x0; ix < std::min(nx, x0 + w); ++ix) f(ix, iy) = value;
  };
  for (int b = 0; b < 6; ++b) paint(float(between(rng, 0.5, 3.0)));
  for (int b = 0; b < 3; ++b) paint(kUnknown);
  return f;
}

void expectSameHit(const std::optional<double>& got, const std::optional<double>& want,
                   const std::string& what) {
  ASSERT_EQ(got.has_value(), want.has_value()) << what;
  if (want) {
    EXPECT_NEAR(*got, *want, 1e-6) << what;
  }
}

TEST(ColumnRayCast, AgreesWithTheReferenceOnRandomWorldsAndRays) {
  std::mt19937_64 rng(2024);
  int hits = 0, total = 0;
  for (int world = 0; world < 40; ++world) {
    const int nx = 1 + int(rng() % 90), ny = 1 + int(rng() % 90);
    const double res = between(rng, 0.05, 1.5);
    const GridGeometry g({between(rng, -20, 20), between(rng, -20, 20)}, res, nx, ny);
    const FloatLayer f = randomWorld(nx, ny, rng);
    const HeightMipmap m(g, f);
    const Eigen::Vector2d lo = g.origin() - 0.2 * g.size(), hi = g.origin() + 1.2 * g.size();
    for (int r = 0; r < 500; ++r) {
      // Mostly from inside the map (the sensor's case), some from outside it.
      const Eigen::Vector3d o(between(rng, lo.x(), hi.x()), between(rng, lo.y(), hi.y()),
                              between(rng, -0.5, 4.0));
      const double az = between(rng, -M_PI, M_PI), el = between(rng, -1.2, 0.6);
      Eigen::Vector3d d(std::cos(el) * std::cos(az), std::cos(el) * std::sin(az), std::sin(el));
      if (r % 50 == 0) d = {0, 0, -1};  // straight down: no horizontal motion at all
      if (r % 50 == 1) d.z() = 0;       // level: the z test only at entry
      const double range = between(rng, 0.0, 1.5 * g.size().norm());
      const auto want = test::referenceCast(g, f, o, d, range);
      expectSameHit(castRay(m, o, d, range), want,
                    "world " + std::to_string(world) + " ray " + std::to_string(r));
      hits += want.has_value();
      ++total;
    }
  }
  // Both outcomes are well represented, so the agreement is not vacuous.
  EXPECT_GT(hits, total / 5);
  EXPECT_LT(hits, 4 * total / 5);
}

// Rays starting on cell corners and running along grid lines, where the DDA has to break ties;
// the power-of-two cell size keeps every boundary exact in both casts.
TEST(ColumnRayCast, AgreesWithTheReferenceOnRaysAlongGridLines) {
  std::mt19937_64 rng(5);
  const GridGeometry g({-8.0, -4.0}, 0.5, 40, 24);
  const FloatLayer f = randomWorld(40, 24, rng);
  const HeightMipmap m(g, f);
  const double dirs[][2] = {{1, 0}, {-1, 0}, {0, 1}, {0, -1}, {1, 1}, {-1, 1}, {1, -1}, {-1, -1}};
  int cases = 0;
  for (int ix = 0; ix <= 40; ix += 3)
    for (int iy = 0; iy <= 24; iy += 3)
      for (const auto& dir : dirs)
        for (double dz : {-0.3, -0.05, 0.0, 0.1}) {
          const Eigen::Vector3d o(-8.0 + 0.5 * ix, -4.0 + 0.5 * iy, 2.5);
          const Eigen::Vector3d d(dir[0], dir[1], dz);
          expectSameHit(castRay(m, o, d, 40.0), test::referenceCast(g, f, o, d, 40.0),
                        "corner " + std::to_string(ix) + "," + std::to_string(iy));
          ++cases;
        }
  EXPECT_GT(cases, 1000);
}

// The caster reuses what depends on the origin; its answers must be castRay's, bit for bit,
// also from origins on cell corners (where the start cell depends on the ray's direction) and
// from off the map.
TEST(ColumnRayCast, TheCasterGivesCastRaysAnswersForEveryRayFromItsOrigin) {
  std::mt19937_64 rng(77);
  const GridGeometry g({-8.0, -4.0}, 0.5, 40, 24);
  const FloatLayer f = randomWorld(40, 24, rng);
  const HeightMipmap m(g, f);
  const Eigen::Vector3d origins[] = {
      {1.3, 2.7, 2.0}, {0.0, 1.0, 1.5}, {-9.0, 3.3, 2.5}, {12.0, 8.0, 0.8}};
  int hits = 0;
  for (const Eigen::Vector3d& o : origins) {
    const ColumnRayCaster caster(m, o);
    for (int r = 0; r < 2000; ++r) {
      const double az = r % 8 * M_PI / 4 + (r % 3 == 0 ? 0.0 : between(rng, -M_PI, M_PI));
      const double el = between(rng, -0.8, 0.3);
      const Eigen::Vector3d d(std::cos(el) * std::cos(az), std::cos(el) * std::sin(az),
                              std::sin(el));
      const auto a = caster.cast(d, 25.0), b = castRay(m, o, d, 25.0);
      ASSERT_EQ(a.has_value(), b.has_value());
      if (a) {
        ASSERT_EQ(*a, *b);
      }
      hits += a.has_value();
    }
  }
  EXPECT_GT(hits, 1000);
}

TEST(ColumnRayCast, DownwardRayMeetsAFlatPlaneAtTheClosedFormRange) {
  const GridGeometry g({-50.0, -50.0}, 0.1, 1000, 1000);
  const FloatLayer f(1000, 1000, 0.25f);
  const HeightMipmap m(g, f);
  const Eigen::Vector3d o(0.37, -1.21, 1.75);
  for (double el = -0.05; el > -M_PI / 2; el -= 0.1)
    for (double az = -3.0; az < 3.2; az += 0.7) {
      const Eigen::Vector3d d(std::cos(el) * std::cos(az), std::cos(el) * std::sin(az),
                              std::sin(el));
      const double want = (1.75 - 0.25) / std::sin(-el);
      const auto got = castRay(m, o, d, 45.0);
      if (want > 45.0) {
        EXPECT_FALSE(got.has_value()) << el;
      } else {
        ASSERT_TRUE(got.has_value()) << el;
        EXPECT_NEAR(*got, want, 1e-9);
      }
    }
  EXPECT_FALSE(castRay(m, o, {1.0, 0.2, 0.0}, 45.0).has_value());  // level
  EXPECT_FALSE(castRay(m, o, {1.0, 0.2, 0.3}, 45.0).has_value());  // upward
}

TEST(ColumnRayCast, LevelRayHitsTheVerticalFaceOfABlock) {
  const GridGeometry g({0.0, 0.0}, 0.25, 64, 64);
  FloatLayer f(64, 64, 0.0f);
  for (int iy = 20; iy < 44; ++iy)
    for (int ix = 40; ix < 48; ++ix) f(ix, iy) = 2.0f;  // x in [10, 12), y in [5, 11)
  const HeightMipmap m(g, f);
  const Eigen::Vector3d o(3.0, 8.0, 1.0);
  for (double az = -0.4; az <= 0.4; az += 0.05) {
    const auto got = castRay(m, o, {std::cos(az), std::sin(az), 0.0}, 30.0);
    ASSERT_TRUE(got.has_value());
    EXPECT_NEAR(*got, 7.0 / std::cos(az), 1e-9);
  }
  // Over the top (z = 2.5 > 2) the ray flies on and leaves the map.
  EXPECT_FALSE(castRay(m, {3.0, 8.0, 2.5}, {1, 0, 0}, 30.0).has_value());
  // Short of the face: beyond max range.
  EXPECT_FALSE(castRay(m, o, {1, 0, 0}, 6.99).has_value());
}

TEST(ColumnRayCast, UnknownCellsAreNeverHit) {
  const GridGeometry g({0.0, 0.0}, 1.0, 32, 32);
  FloatLayer f(32, 32, kUnknown);
  for (int iy = 0; iy < 32; ++iy) f(30, iy) = 5.0f;
  const HeightMipmap m(g, f);
  // Straight down on unknown: nothing; level through unknown: the known wall at x = 30.
  EXPECT_FALSE(castRay(m, {10.5, 10.5, 1.0}, {0, 0, -1}, 100.0).has_value());
  const auto wall = castRay(m, {10.5, 10.5, 1.0}, {1, 0, 0}, 100.0);
  ASSERT_TRUE(wall.has_value());
  EXPECT_NEAR(*wall, 19.5, 1e-12);
}

TEST(ColumnRayCast, OriginInsideAColumnHitsAtZeroAndRaysFromOffTheMapEnterIt) {
  const GridGeometry g({0.0, 0.0}, 1.0, 10, 10);
  const FloatLayer f(10, 10, 1.0f);
  const HeightMipmap m(g, f);
  EXPECT_EQ(castRay(m, {5.5, 5.5, 0.5}, {1, 0, 0.1}, 10.0), 0.0);
  // From x = -3 (off the map) at z = 0.5: the map's west edge is a wall.
  const auto edge = castRay(m, {-3.0, 5.5, 0.5}, {1, 0, 0}, 10.0);
  ASSERT_TRUE(edge.has_value());
  EXPECT_NEAR(*edge, 3.0, 1e-12);
  // Starting on a column's face and leaving it: the column behind is not hit.
  FloatLayer step(10, 10, 0.0f);
  for (int iy = 0; iy < 10; ++iy) step(5, iy) = 3.0f;  // x in [5, 6)
  const HeightMipmap s(g, step);
  const auto floor = castRay(s, {5.0, 5.5, 1.0}, {-1, 0, -0.5}, 10.0);
  ASSERT_TRUE(floor.has_value());
  EXPECT_NEAR(*floor, 2.0 * std::sqrt(1.25), 1e-12);
  // Pointing away from the map, or a zero direction: nothing.
  EXPECT_FALSE(castRay(m, {-3.0, 5.5, 0.5}, {-1, 0, -1}, 10.0).has_value());
  EXPECT_FALSE(castRay(m, {5.5, 5.5, 3.0}, {0, 0, 0}, 10.0).has_value());
}

}  // namespace
}  // namespace tp::sim
