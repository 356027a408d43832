#include "ground_model.hpp"
#include "test_support.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <memory>

namespace tp::perception {
namespace {

constexpr int kN = 20;  // 2 m x 2 m of 0.1 m cells, origin (0, 0): the map-local frame

// A mosaic, hits and a prior, and the ground model over them, as the mapper wires them.
struct Scene {
  MappingParams params;
  ElevationMosaic mosaic{GridGeometry({0.0, 0.0}, 0.1, kN, kN), 3.0};
  CellHits hits{0.1, kN, kN};
  FloatLayer prior;
  std::unique_ptr<GroundModel> model;
  CellSet touched{kN, kN}, affected{kN, kN}, band_moved{kN, kN}, elevation_cells{kN, kN};

  explicit Scene(float prior_height = 0.0f, MappingParams p = {})
      : params(p), prior(kN, kN, prior_height) {
    model = std::make_unique<GroundModel>(mosaic, hits, prior, params);
  }
  void observe(CellIndex c, float z) {
    mosaic.fuse(c, z, 1e-4f);
    touched.insert(c);
  }
  // A return `above` m over the cell's mosaic, in the cell's centre.
  void hit(CellIndex c, double above) {
    hits.insert(octomap::point3d(float(0.1 * c.ix + 0.05), float(0.1 * c.iy + 0.05),
                                 float(mosaic.mean(c) + above)));
    model->hitAdded(c, affected);
  }
  void update() {
    model->collectAffected(touched, 0.02, affected);
    touched.clear();
    model->classify(affected, 0.01, band_moved, elevation_cells);
    affected.clear();
  }
};

TEST(GroundModel, AFaceAboveObservedGroundIsNotGroundAndItsBandStartsFromTheGround) {
  Scene s;
  const CellIndex face{10, 10};  // the lowest surface this cell returned is a face 0.3 m up
  for (int iy = 0; iy < kN; ++iy)
    for (int ix = 0; ix < kN; ++ix) s.observe({ix, iy}, ix == 10 && iy == 10 ? 0.3f : 0.0f);
  s.update();
  EXPECT_TRUE(s.model->isGround({9, 10}));
  EXPECT_FALSE(s.model->isGround(face));
  // The ground under it is no higher than a neighbour 0.1 m away allows: 0 + 0.5 * 0.1.
  ASSERT_TRUE(s.model->bandGround(face));
  EXPECT_NEAR(*s.model->bandGround(face), 0.05, 1e-6);
  EXPECT_FLOAT_EQ(*s.model->bandGround({9, 10}), 0.0f);
  // The belief shows the ground around it (the prior, which is right here), not the face.
  EXPECT_TRUE(test::sameBits(s.model->elevation(face), 0.0f));
  EXPECT_TRUE(s.model->level({9, 10}));
  EXPECT_FALSE(s.model->level(face));
}

TEST(GroundModel, UnobservedCellsAreBoundedByTheirObservedNeighboursOrUnknown) {
  Scene s(0.1f);
  s.observe({5, 5}, 0.20f);
  s.observe({6, 5}, 0.22f);
  s.update();
  // (5, 6) is 0.1 m from (5, 5) and 0.141 m from (6, 5): residuals 0.10 and 0.12.
  ASSERT_TRUE(s.model->bandGround({5, 6}));
  EXPECT_NEAR(*s.model->bandGround({5, 6}), 0.1 + std::min(0.10 + 0.05, 0.12 + 0.5 * 0.1414214),
              1e-5);
  EXPECT_FALSE(s.model->bandGround({5, 8}));  // 0.3 m from both: beyond ground_radius_m
  EXPECT_TRUE(s.model->isGround({5, 5}));     // each checks the other
  // Never observed: the prior, corrected by the residual grid (nodes every 5 cells, the prior
  // worth 0.5 cells). (5, 5) sits on node (1, 1), (6, 5) gives it 0.8 of its weight; (5, 9) is
  // 4/5 of the way to node (1, 2), which no ground cell reaches, and (5, 12) lies beyond both.
  const double node = (0.10 + 0.8 * 0.12) / (1.0 + 0.8 + 0.5);
  EXPECT_NEAR(s.model->elevation({5, 9}), 0.1 + 0.2 * node, 1e-6);
  EXPECT_TRUE(test::sameBits(s.model->elevation({5, 12}), 0.1f));
}

TEST(GroundModel, ALoneReturnIsNotGround) {
  Scene s;
  s.observe({10, 10}, 0.4f);
  s.update();
  EXPECT_FALSE(s.model->isGround({10, 10}));
  EXPECT_FALSE(s.model->bandGround({10, 10}));
  EXPECT_TRUE(test::sameBits(s.model->elevation({10, 10}), 0.0f));
}

TEST(GroundModel, AStandingClusterNeedsALevelNeighbourThatDoesNotStand) {
  Scene s;
  // A post's face seen from afar: three cells at 0.5 m, each with returns 0.4 m higher.
  for (int iy = 9; iy <= 11; ++iy) s.observe({10, iy}, 0.5f);
  s.update();
  for (int iy = 9; iy <= 11; ++iy) s.hit({10, iy}, 0.4);
  s.update();
  for (int iy = 9; iy <= 11; ++iy) {
    EXPECT_TRUE(s.model->stands({10, iy}));
    EXPECT_FALSE(s.model->isGround({10, iy})) << iy;
  }
  // Ground at the same level next to it, returning nothing above: now a cell with a post on
  // it, whose mosaic is the ground.
  s.observe({11, 10}, 0.5f);
  s.update();
  EXPECT_FALSE(s.model->stands({11, 10}));
  EXPECT_TRUE(s.model->isGround({10, 10}));
  EXPECT_TRUE(s.model->isGround({11, 10}));
}

TEST(GroundModel, ThePriorCarriesTheHills) {
  // Ground rising 0.08 m per cell (slope 0.8): more than ground_step_m + ground_slope * 0.1.
  MappingParams p;
  p.ground_slope = 0.1;
  auto run = [&](bool prior_follows) {
    Scene s(0.0f, p);
    for (int iy = 0; iy < kN; ++iy)
      for (int ix = 0; ix < kN; ++ix) {
        if (prior_follows) s.prior(ix, iy) = 0.8f * 0.1f * float(ix);
      }
    s.model = std::make_unique<GroundModel>(s.mosaic, s.hits, s.prior, s.params);
    for (int iy = 0; iy < kN; ++iy)
      for (int ix = 0; ix < kN; ++ix) s.observe({ix, iy}, 0.08f * float(ix));
    s.update();
    int ground = 0;
    for (int iy = 0; iy < kN; ++iy)
      for (int ix = 0; ix < kN; ++ix) ground += s.model->isGround({ix, iy});
    return ground;
  };
  EXPECT_EQ(run(true), kN * kN);
  EXPECT_EQ(run(false), kN);  // only the lowest column has no lower neighbour
}

TEST(GroundModel, OnlyMovedCellsAndTheirNeighboursAreAffected) {
  Scene s;
  s.observe({10, 10}, 0.0f);
  s.model->collectAffected(s.touched, 0.02, s.affected);
  // The cell and the 12 within 0.2 m of it.
  EXPECT_EQ(s.affected.size(), 13u);
  s.affected.clear();
  s.mosaic.fuse({10, 10}, 0.01f, 1e-4f);  // moves it by 5 mm
  s.model->collectAffected(s.touched, 0.02, s.affected);
  EXPECT_TRUE(s.affected.empty());
  s.touched.clear();
  s.observe({0, 0}, 0.0f);  // in a corner: clipped to the map
  s.model->collectAffected(s.touched, 0.02, s.affected);
  EXPECT_EQ(s.affected.size(), 6u);  // (0,0), (1,0), (2,0), (0,1), (1,1), (0,2)
}

}  // namespace
}  // namespace tp::perception
