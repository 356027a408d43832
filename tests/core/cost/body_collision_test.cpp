#include <gtest/gtest.h>

#include <random>

#include "tp/cost/body_collision.hpp"
#include "tp/cost/vehicle_footprint.hpp"

namespace tp {
namespace {

TEST(BodyCollision, FclAgreesWithABruteForceCellCheck) {
  const GridGeometry g({3.7, -2.1}, 0.1, 80, 60);
  FloatLayer occupancy(80, 60, 0.0f);
  std::mt19937_64 rng(17);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (float& v : occupancy.data()) v = u(rng) < 0.03 ? 1.0f : 0.0f;
  BodyCollisionChecker fcl(0.5, 0.35, g);
  fcl.updateObstacles(occupancy, g.full());
  int compared = 0, hits = 0;
  for (int trial = 0; trial < 4000; ++trial) {
    const Pose2 p{g.origin().x() + 1.0 + 6.0 * u(rng), g.origin().y() + 1.0 + 4.0 * u(rng),
                  -M_PI + 2 * M_PI * u(rng)};
    auto brute = [&](double grow) {
      for (int iy = 0; iy < 60; ++iy)
        for (int ix = 0; ix < 80; ++ix) {
          if (occupancy(ix, iy) < 0.5f) continue;
          const auto c = g.cellCenter({ix, iy});
          if (rectangleOverlapsSquare(p.x, p.y, p.yaw, 0.5 + grow, 0.35 + grow, c.x(), c.y(), 0.05))
            return true;
        }
      return false;
    };
    const bool inner = brute(-1e-6), outer = brute(1e-6);
    if (inner != outer) continue;  // touching within 1 um: either answer is right
    ++compared;
    hits += inner;
    EXPECT_EQ(fcl.collides(p), inner) << p.x << " " << p.y << " " << p.yaw;
  }
  EXPECT_GT(compared, 3900);
  EXPECT_GT(hits, 200);
  EXPECT_LT(hits, compared - 200);
}

TEST(BodyCollision, ObstaclesCanBeClearedAgain) {
  const GridGeometry g({0, 0}, 0.1, 20, 20);
  FloatLayer occupancy(20, 20, 0.0f);
  occupancy(10, 10) = 1.0f;
  BodyCollisionChecker fcl(0.3, 0.2, g);
  fcl.updateObstacles(occupancy, g.full());
  EXPECT_TRUE(fcl.collides({1.05, 1.05, 0.3}));
  EXPECT_EQ(fcl.occupiedVoxels(), 1u);
  occupancy(10, 10) = 0.0f;
  fcl.updateObstacles(occupancy, CellRegion::cell({10, 10}));
  EXPECT_FALSE(fcl.collides({1.05, 1.05, 0.3}));
  EXPECT_EQ(fcl.occupiedVoxels(), 0u);
}

// A checker kept up to date through many small region updates (the incremental path) answers
// like one built from scratch on the final occupancy (the bulk path of the first load).
TEST(BodyCollision, IncrementalUpdatesAgreeWithAFreshChecker) {
  const GridGeometry g({-5.0, 2.0}, 0.1, 200, 150);
  FloatLayer occupancy(200, 150, 0.0f);
  std::mt19937_64 rng(23);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (float& v : occupancy.data()) v = u(rng) < 0.05 ? 1.0f : 0.0f;  // ~1500: the bulk path
  BodyCollisionChecker kept(0.5, 0.35, g);
  kept.updateObstacles(occupancy, g.full());
  for (int round = 0; round < 30; ++round) {
    const int ix0 = int(u(rng) * 180), iy0 = int(u(rng) * 130);
    const CellRegion box{ix0, iy0, ix0 + 1 + int(u(rng) * 20), iy0 + 1 + int(u(rng) * 20)};
    for (int iy = box.iy0; iy < box.iy1; ++iy)
      for (int ix = box.ix0; ix < box.ix1; ++ix)
        if (u(rng) < 0.2) occupancy(ix, iy) = occupancy(ix, iy) > 0.5f ? 0.0f : 1.0f;
    kept.updateObstacles(occupancy, box);
  }
  BodyCollisionChecker fresh(0.5, 0.35, g);
  fresh.updateObstacles(occupancy, g.full());
  EXPECT_EQ(kept.occupiedVoxels(), fresh.occupiedVoxels());
  int hits = 0;
  for (int trial = 0; trial < 3000; ++trial) {
    const Pose2 p{g.origin().x() + 20.0 * u(rng), g.origin().y() + 15.0 * u(rng),
                  -M_PI + 2 * M_PI * u(rng)};
    const bool expect = fresh.collides(p);
    hits += expect;
    ASSERT_EQ(kept.collides(p), expect) << p.x << " " << p.y << " " << p.yaw;
  }
  EXPECT_GT(hits, 300);
  EXPECT_LT(hits, 2700);
}

TEST(FootprintTable, NeverMissesACellTheBodyTouches) {
  const double res = 0.1;
  const FootprintTable table(0.5, 0.35, res);
  std::mt19937_64 rng(9);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const GridGeometry g({0, 0}, res, 100, 100);
  for (int trial = 0; trial < 2000; ++trial) {
    const Pose2 p{4.0 + u(rng), 4.0 + u(rng), -M_PI + 2 * M_PI * u(rng)};
    const CellIndex centre = g.cellAtUnchecked(p.position());
    const auto& cells = table.at(p.yaw);
    for (int dy = -6; dy <= 6; ++dy)
      for (int dx = -6; dx <= 6; ++dx) {
        const CellIndex c{centre.ix + dx, centre.iy + dy};
        const auto cc = g.cellCenter(c);
        if (!rectangleOverlapsSquare(p.x, p.y, p.yaw, 0.5, 0.35, cc.x(), cc.y(), 0.5 * res))
          continue;
        const bool listed = std::find(cells.begin(), cells.end(), CellIndex{dx, dy}) != cells.end();
        ASSERT_TRUE(listed) << "missed offset " << dx << "," << dy;
      }
  }
}

}  // namespace
}  // namespace tp
