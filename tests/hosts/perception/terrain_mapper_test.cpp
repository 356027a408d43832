#include "terrain_mapper.hpp"

#include <gtest/gtest.h>

#include <cstring>

#include "analytic_scene.hpp"
#include "test_support.hpp"
#include "tp/diagnostics.hpp"

namespace tp::perception {
namespace {

using test::AnalyticScene;
using test::Box;
using test::LidarModel;
using test::NormalSource;
using test::scanScene;

// A UTM-like origin, so that the map-local frame is exercised.
const Eigen::Vector2d kOrigin(500000.0, 4000000.0);

TerrainMap prior(int nx, int ny, float elevation, float occupancy) {
  TerrainMap map(GridGeometry(kOrigin, 0.1, nx, ny));
  map.addFloatLayer(layers::kElevation, elevation);
  map.addFloatLayer(layers::kOccupancy, occupancy);
  LabelLayer& soil = map.addLabelLayer(layers::kSoilLabel);
  soil.fill(0);
  soil.legend = {"gravel", "loam", "sand"};
  return map;
}

Eigen::Vector3d world(double x, double y, double z) {
  return {kOrigin.x() + x, kOrigin.y() + y, z};
}

// Cell of a map-local position.
CellIndex cellAt(const TerrainMap& m, double x, double y) {
  return *m.geometry().cellAt(kOrigin + Eigen::Vector2d(x, y));
}

const FloatLayer& layer(const TerrainMap& m, const char* name) { return m.floatLayer(name); }

// The octree takes every scan, so that scan counts below are octree updates.
MappingParams everyScan() {
  MappingParams p;
  p.octree_every_n_scans = 1;
  return p;
}

// The bounding box of the cells whose bits differ.
CellRegion diff(const FloatLayer& before, const FloatLayer& after) {
  CellRegion r;
  for (int iy = 0; iy < before.ny(); ++iy)
    for (int ix = 0; ix < before.nx(); ++ix)
      if (!test::sameBits(before(ix, iy), after(ix, iy))) r = r.united(CellRegion::cell({ix, iy}));
  return r;
}

CellRegion regionOf(const std::vector<MapChange>& changes, const std::string& layer) {
  CellRegion r;
  for (const MapChange& c : changes)
    if (c.layer == layer) r = r.united(c.region);
  return r;
}

// A flat plane (z = 0) seen from 0.8 m: sensor at map-local (10, 10).
struct FlatWorld {
  AnalyticScene scene;
  LidarModel lidar;
  Eigen::Vector3d sensor = world(10.0, 10.0, 0.8);
  FlatWorld() {
    scene.ground_z = 0.0;
    lidar.azimuth_step_deg = 0.5;
    lidar.range_noise_sd_m = 0.01;
  }
};

TEST(TerrainMapper, APlaneFromSeveralScansConvergesToTheTrueHeights) {
  AnalyticScene scene;  // z = 0.2 + 0.05 (x - x0) - 0.03 (y - y0)
  scene.slope_x = 0.05;
  scene.slope_y = -0.03;
  scene.ground_z = 0.2 - 0.05 * kOrigin.x() + 0.03 * kOrigin.y();
  LidarModel lidar;
  lidar.azimuth_step_deg = 0.5;
  lidar.range_noise_sd_m = 0.02;
  TerrainMap belief = prior(200, 200, 0.0f, 0.0f);
  TerrainMapper mapper(belief, everyScan());
  const Eigen::Vector3d sensor =
      world(10, 10, scene.groundAt(kOrigin.x() + 10, kOrigin.y() + 10) + 0.8);
  NormalSource noise(7);

  mapper.integrate(scanScene(scene, lidar, sensor, 0.3, &noise));
  const FloatLayer first_variance = mapper.mosaic().varianceLayer();
  for (int i = 1; i < 10; ++i) mapper.integrate(scanScene(scene, lidar, sensor, 0.3, &noise));

  const ElevationMosaic& m = mapper.mosaic();
  const FloatLayer& elevation = layer(belief, layers::kElevation);
  // Cells two residual-grid spacings (0.5 m) from every observed cell keep the prior.
  const int reach = 2 * 5;
  auto nearObserved = [&](int ix, int iy) {
    for (int dy = -reach; dy <= reach; ++dy)
      for (int dx = -reach; dx <= reach; ++dx) {
        const CellIndex q{ix + dx, iy + dy};
        if (belief.geometry().contains(q) && m.observed(q)) return true;
      }
    return false;
  };
  int observed = 0, ground = 0, within = 0, shrunk = 0, both = 0, corrected = 0, kept = 0;
  double sum_sq = 0;
  for (int iy = 0; iy < 200; ++iy)
    for (int ix = 0; ix < 200; ++ix) {
      const CellIndex c{ix, iy};
      const Eigen::Vector2d p = belief.geometry().cellCenter(c);
      const double truth = scene.groundAt(p.x(), p.y());
      if (!m.observed(c)) {
        if (!nearObserved(ix, iy)) {
          ++kept;
          EXPECT_TRUE(test::sameBits(elevation[c], 0.0f)) << ix << "," << iy;  // the prior
        } else if (elevation[c] != 0.0f) {
          // Corrected by the ground around (the plane's residual to a flat prior is the plane).
          ++corrected;
          // No farther from it than the prior, give or take the plane's rise over a spacing.
          EXPECT_LE(std::abs(elevation[c] - truth), std::abs(truth) + 0.03) << ix << "," << iy;
        }
        continue;
      }
      ++observed;
      const double err = m.mean(c) - truth;
      sum_sq += err * err;
      EXPECT_LT(std::abs(err), 0.06) << ix << "," << iy;
      // Within 3 sd of the estimate, plus the slope across a return's offset in its cell.
      if (std::abs(err) <= 3 * std::sqrt(m.variance(c)) + 0.004) ++within;
      // A cell is looked at again once its mosaic moved by elevation_update_threshold_m (2 cm)
      // since it last was, and written if that moved it by the threshold from what the belief
      // holds: the two drifts add up.
      if (mapper.ground().isGround(c)) {
        ++ground;
        EXPECT_LE(std::abs(elevation[c] - m.mean(c)), 2 * 0.02 + 1e-6);
      }
      if (!std::isnan(first_variance[c])) {
        ++both;
        if (m.variance(c) < first_variance[c]) ++shrunk;
      }
    }
  ASSERT_GT(observed, 2000);
  EXPECT_GE(ground, 0.99 * observed);  // a plane is ground everywhere but at lone returns
  EXPECT_LT(std::sqrt(sum_sq / observed), 0.01);
  EXPECT_GE(within, 0.99 * observed);
  EXPECT_GE(shrunk, 0.95 * both);
  EXPECT_GT(corrected, 1000);
  EXPECT_GT(kept, 1000);
}

TEST(TerrainMapper, ABoxBecomesOccupiedAndTheGroundStaysFree) {
  FlatWorld w;
  const Box box{world(13.0, 9.7, 0.0), world(13.6, 10.3, 1.0)};
  w.scene.boxes.push_back(box);
  TerrainMap belief = prior(200, 200, 0.0f, kUnknown);
  TerrainMapper mapper(belief, everyScan());
  NormalSource noise(3);
  for (int i = 0; i < 6; ++i) mapper.integrate(scanScene(w.scene, w.lidar, w.sensor, 0.0, &noise));

  const FloatLayer& occ = layer(belief, layers::kOccupancy);
  // The face towards the sensor.
  for (double y = 9.75; y < 10.3; y += 0.1) EXPECT_EQ(occ[cellAt(belief, 13.05, y)], 1.0f) << y;
  int free = 0, occupied = 0;
  for (int iy = 0; iy < 200; ++iy)
    for (int ix = 0; ix < 200; ++ix) {
      const float v = occ(ix, iy);
      if (v == 0.0f) ++free;
      if (v != 1.0f) continue;
      ++occupied;
      // Only the box, grown by at most one octree voxel.
      const Eigen::Vector2d p = belief.geometry().cellCenter({ix, iy});
      EXPECT_TRUE(p.x() > box.lo.x() - 0.2 && p.x() < box.hi.x() + 0.2 &&
                  p.y() > box.lo.y() - 0.2 && p.y() < box.hi.y() + 0.2)
          << "cell " << ix << "," << iy;
    }
  EXPECT_GE(occupied, 6);
  EXPECT_GT(free, 2000);
  EXPECT_EQ(occ[cellAt(belief, 11.5, 10.0)], 0.0f);
  // The box's shadow (the sensor is lower than the box) is never seen.
  EXPECT_TRUE(std::isnan(occ[cellAt(belief, 15.0, 10.0)]));
  EXPECT_EQ(layer(belief, layers::kElevation)[cellAt(belief, 15.0, 10.0)], 0.0f);
  EXPECT_GT(mapper.totalStats().returns_rejected_above, 0);
}

TEST(TerrainMapper, APriorObstacleThatIsNotThereIsClearedOnlyAfterEnoughScans) {
  FlatWorld w;
  TerrainMap belief = prior(200, 200, 0.0f, 0.0f);
  FloatLayer& occ = belief.floatLayer(layers::kOccupancy);
  // x in [14.0, 14.4), y in [9.8, 10.2), ahead of a sensor driving 0.1 m per scan: an
  // obstacle is cleared only where its own surface was seen level with the ground (an unseen
  // one may be a pit), so the rings must sweep it.
  const CellRegion patch{140, 98, 144, 102};
  for (int iy = patch.iy0; iy < patch.iy1; ++iy)
    for (int ix = patch.ix0; ix < patch.ix1; ++ix) occ(ix, iy) = 1.0f;
  TerrainMapper mapper(belief, everyScan());
  NormalSource noise(11);
  auto scanAt = [&](int i) {
    return scanScene(w.scene, w.lidar, w.sensor + Eigen::Vector3d(0.1 * i, 0.0, 0.0), 0.0, &noise);
  };

  mapper.integrate(scanAt(0));
  for (int iy = patch.iy0; iy < patch.iy1; ++iy)
    for (int ix = patch.ix0; ix < patch.ix1; ++ix) EXPECT_EQ(occ(ix, iy), 1.0f);

  CellRegion cleared;
  for (int i = 1; i <= 10; ++i) {
    const auto changes = mapper.integrate(scanAt(i));
    cleared = cleared.united(regionOf(changes, layers::kOccupancy));
  }
  for (int iy = patch.iy0; iy < patch.iy1; ++iy)
    for (int ix = patch.ix0; ix < patch.ix1; ++ix) {
      EXPECT_EQ(occ(ix, iy), 0.0f) << ix << "," << iy;
      EXPECT_TRUE(cleared.contains({ix, iy}));
    }
}

// A 0.1 m post fills one cell of a 0.2 m octree column; its returns' noise straddles the face
// it shows the sensor. The cells next to it, in its column or in front of it, stay free.
TEST(TerrainMapper, APostDoesNotTakeItsNeighboursWithIt) {
  FlatWorld w;
  w.scene.boxes.push_back({world(14.0, 10.0, -1.0), world(14.1, 10.1, 1.2)});  // cell (140, 100)
  TerrainMap belief = prior(200, 200, 0.0f, 0.0f);
  TerrainMapper mapper(belief, everyScan());
  NormalSource noise(41);
  for (int i = 0; i < 6; ++i) mapper.integrate(scanScene(w.scene, w.lidar, w.sensor, 0.0, &noise));
  const FloatLayer& occ = layer(belief, layers::kOccupancy);
  EXPECT_EQ(occ(140, 100), 1.0f);
  int occupied = 0;
  for (int iy = 90; iy < 110; ++iy)
    for (int ix = 130; ix < 150; ++ix) {
      occupied += occ(ix, iy) == 1.0f;
    }
  EXPECT_EQ(occupied, 1);
  for (const CellIndex c :
       {CellIndex{141, 100}, CellIndex{140, 101}, CellIndex{141, 101}, CellIndex{139, 100}})
    EXPECT_EQ(occ[c], 0.0f) << c.ix << "," << c.iy;
  // And its face is no step in the elevation: the cell shows the ground under it.
  EXPECT_NEAR(layer(belief, layers::kElevation)(140, 100), 0.0f, 0.03);
}

// A boulder the prior knows, lower than the sensor: the band over its top is free space, but its
// top is no ground, and the cells stay obstacles. (Its top lies two voxels above the band's
// floor: a top within the voxel the band starts in leaves that voxel mostly free space.) Beside it,
// the prior obstacle that is not there is cleared.
TEST(TerrainMapper, APriorObstacleWhoseTopIsSeenIsNotClearedByTheFreeSpaceAboveIt) {
  FlatWorld w;
  w.scene.boxes.push_back({world(13.0, 9.5, -1.0), world(14.0, 10.5, 0.5)});
  TerrainMap belief = prior(200, 200, 0.0f, 0.0f);
  FloatLayer& occ = belief.floatLayer(layers::kOccupancy);
  const CellRegion boulder{130, 95, 140, 105}, ghost{130, 110, 134, 114};
  for (const CellRegion& r : {boulder, ghost})
    for (int iy = r.iy0; iy < r.iy1; ++iy)
      for (int ix = r.ix0; ix < r.ix1; ++ix) occ(ix, iy) = 1.0f;
  TerrainMapper mapper(belief, everyScan());
  NormalSource noise(43);
  for (int i = 0; i < 15; ++i) {
    const Eigen::Vector3d sensor = w.sensor + Eigen::Vector3d(0.1 * i - 2.0, 0.0, 0.0);
    mapper.integrate(scanScene(w.scene, w.lidar, sensor, 0.0, &noise));
  }
  int top_seen = 0;
  for (int iy = boulder.iy0; iy < boulder.iy1; ++iy)
    for (int ix = boulder.ix0; ix < boulder.ix1; ++ix) {
      EXPECT_EQ(occ(ix, iy), 1.0f) << ix << "," << iy;
      top_seen += mapper.mosaic().observed({ix, iy}) &&
                  std::abs(mapper.mosaic().mean({ix, iy}) - 0.5f) < 0.05f;
    }
  EXPECT_GT(top_seen, 5);
  for (int iy = ghost.iy0; iy < ghost.iy1; ++iy)
    for (int ix = ghost.ix0; ix < ghost.ix1; ++ix) EXPECT_EQ(occ(ix, iy), 0.0f) << ix << "," << iy;
}

// A boulder wider than the ground test's radius: the middle of its flat top has only top cells
// around, so its mosaic passes for ground there. The obstacle's cells hold the ground around
// it all the same (the collision check has the boulder), not a 0.5 m step that the slope term
// would turn into a lethal ring around it.
TEST(TerrainMapper, AnObstaclesCellsHoldTheGroundAroundItNotItsTop) {
  FlatWorld w;
  w.scene.boxes.push_back({world(13.0, 9.0, -1.0), world(15.0, 11.0, 0.5)});
  TerrainMap belief = prior(200, 200, 0.0f, kUnknown);
  TerrainMapper mapper(belief, everyScan());
  NormalSource noise(5);
  for (int i = 0; i < 15; ++i) {
    const Eigen::Vector3d sensor = w.sensor + Eigen::Vector3d(0.1 * i - 2.0, 0.0, 0.4);
    mapper.integrate(scanScene(w.scene, w.lidar, sensor, 0.0, &noise));
  }
  const FloatLayer& occ = layer(belief, layers::kOccupancy);
  const FloatLayer& z = layer(belief, layers::kElevation);
  int occupied = 0, top_cells = 0;
  for (int iy = 90; iy < 110; ++iy)
    for (int ix = 130; ix < 150; ++ix) {
      if (occ(ix, iy) != 1.0f) continue;
      ++occupied;
      top_cells += mapper.mosaic().observed({ix, iy}) &&
                   std::abs(mapper.mosaic().mean({ix, iy}) - 0.5f) < 0.05f;
      EXPECT_NEAR(z(ix, iy), 0.0f, 0.05f) << ix << "," << iy;
    }
  EXPECT_GT(occupied, 40);
  EXPECT_GT(top_cells, 20);  // the case at stake: cells whose lowest return is the top
}

TEST(TerrainMapper, OverhangsAboveTheBandAreNotObstacles) {
  FlatWorld w;
  const Box roof{world(10.5, 8.0, 1.7), world(14.0, 12.0, 1.9)};
  w.scene.boxes.push_back(roof);
  TerrainMap belief = prior(200, 200, 0.0f, kUnknown);
  TerrainMapper mapper(belief, everyScan());
  NormalSource noise(5);
  for (int i = 0; i < 5; ++i) mapper.integrate(scanScene(w.scene, w.lidar, w.sensor, 0.0, &noise));
  const FloatLayer& occ = layer(belief, layers::kOccupancy);
  int free_under = 0;
  for (int iy = 80; iy < 120; ++iy)
    for (int ix = 105; ix < 140; ++ix) {
      EXPECT_NE(occ(ix, iy), 1.0f) << ix << "," << iy;
      free_under += occ(ix, iy) == 0.0f;
    }
  EXPECT_GT(free_under, 100);
  EXPECT_GT(mapper.totalStats().octree_occupied_voxels, 0);
}

TEST(TerrainMapper, UnobservedCellsKeepThePriorBitForBit) {
  FlatWorld w;
  TerrainMap belief = prior(300, 200, 0.0f, 0.0f);
  FloatLayer& elevation = belief.floatLayer(layers::kElevation);
  FloatLayer& occ = belief.floatLayer(layers::kOccupancy);
  for (int iy = 0; iy < 200; ++iy)
    for (int ix = 0; ix < 300; ++ix) {
      elevation(ix, iy) = 0.3f + 0.01f * float(ix % 7);
      occ(ix, iy) = (ix + iy) % 5 == 0 ? 1.0f : ((ix + iy) % 5 == 1 ? kUnknown : 0.0f);
    }
  const TerrainMap before = belief;
  MappingParams p = everyScan();
  p.max_range_m = 8.0;
  p.clearing_range_m = 8.0;
  TerrainMapper mapper(belief, p);
  NormalSource noise(13);
  for (int i = 0; i < 3; ++i) mapper.integrate(scanScene(w.scene, w.lidar, w.sensor, 0.0, &noise));

  int kept = 0, blind = 0;
  for (int iy = 0; iy < 200; ++iy)
    for (int ix = 0; ix < 300; ++ix) {
      const Eigen::Vector2d p2 = belief.geometry().cellCenter({ix, iy}) - kOrigin;
      const Eigen::Vector2d d = p2 - Eigen::Vector2d(10.0, 10.0);
      // Out of range, or in the 90 deg blind cone behind the sensor (heading +x).
      const bool far = d.norm() > 8.5;
      const bool behind = d.norm() > 2.0 && d.x() < -std::abs(d.y()) * 1.5;
      if (!far && !behind) continue;
      (far ? kept : blind)++;
      const auto& e0 = layer(before, layers::kElevation);
      const auto& o0 = layer(before, layers::kOccupancy);
      ASSERT_TRUE(test::sameBits(elevation(ix, iy), e0(ix, iy))) << ix << "," << iy;
      ASSERT_TRUE(test::sameBits(occ(ix, iy), o0(ix, iy))) << ix << "," << iy;
    }
  EXPECT_GT(kept, 30000);
  EXPECT_GT(blind, 500);
  EXPECT_GT(mapper.totalStats().elevation_cells_changed, 1000);
}

TEST(TerrainMapper, ReturnedRegionsAreExactlyTheBoundingBoxOfWhatChanged) {
  AnalyticScene scene;
  scene.slope_x = 0.04;
  scene.ground_z = -0.04 * kOrigin.x();
  scene.boxes = {{world(14.0, 9.0, -1.0), world(14.4, 9.4, 1.2)},
                 {world(18.0, 12.0, -1.0), world(19.0, 12.3, 1.4)}};
  LidarModel lidar;
  lidar.azimuth_step_deg = 0.5;
  lidar.range_noise_sd_m = 0.02;
  TerrainMap belief = prior(300, 200, 0.0f, 0.0f);
  FloatLayer& prior_elevation = belief.floatLayer(layers::kElevation);
  for (int iy = 0; iy < 200; ++iy)
    for (int ix = 0; ix < 300; ++ix)  // a prior 10 cm off
      prior_elevation(ix, iy) = float(0.04 * (0.1 * ix + 0.05) + 0.1);
  belief.floatLayer(layers::kOccupancy)(140, 120) = 1.0f;  // a prior obstacle that is not there
  TerrainMapper mapper(belief, everyScan());
  NormalSource noise(17);
  for (int i = 0; i < 15; ++i) {
    const double x = 8.0 + 0.3 * i;
    const Eigen::Vector3d sensor = world(x, 10.0, scene.groundAt(kOrigin.x() + x, 0) + 0.8);
    const TerrainMap before = belief;
    belief.clearDirty(layers::kElevation);
    belief.clearDirty(layers::kOccupancy);
    const auto changes = mapper.integrate(scanScene(scene, lidar, sensor, 0.0, &noise));
    for (const char* name : {layers::kElevation, layers::kOccupancy}) {
      const CellRegion changed = diff(layer(before, name), layer(belief, name));
      EXPECT_EQ(regionOf(changes, name), changed) << name << " scan " << i;
      // Marking them dirty is for whoever hands the changes to the planner (it may fuse them
      // over several ticks).
      EXPECT_TRUE(belief.dirty(name).empty()) << name << " scan " << i;
    }
    for (const MapChange& c : changes) EXPECT_FALSE(c.region.empty());
    EXPECT_EQ(belief.labelLayer(layers::kSoilLabel).data(),
              before.labelLayer(layers::kSoilLabel).data());
  }
  EXPECT_EQ(layer(belief, layers::kOccupancy)(140, 120), 0.0f);
  EXPECT_EQ(layer(belief, layers::kOccupancy)[cellAt(belief, 14.05, 9.2)], 1.0f);
}

TEST(TerrainMapper, AStaticSceneSettlesAndASmallNewObstacleGivesASmallRegion) {
  FlatWorld w;
  w.lidar.range_noise_sd_m = 0.0;
  TerrainMap belief = prior(200, 200, 0.1f, kUnknown);
  TerrainMapper mapper(belief, everyScan());
  std::vector<MapChange> changes = mapper.integrate(scanScene(w.scene, w.lidar, w.sensor, 0.0));
  EXPECT_FALSE(regionOf(changes, layers::kElevation).empty());  // the prior was 0.1 m off
  CellRegion freed;
  for (int i = 0; i < 8; ++i) {
    changes = mapper.integrate(scanScene(w.scene, w.lidar, w.sensor, 0.0));
    freed = freed.united(regionOf(changes, layers::kOccupancy));
  }
  EXPECT_GT(freed.cellCount(), 1000);
  // Settled: the same scan again changes nothing.
  for (int i = 0; i < 2; ++i)
    EXPECT_TRUE(mapper.integrate(scanScene(w.scene, w.lidar, w.sensor, 0.0)).empty());

  // A 0.2 m post 4 m ahead.
  w.scene.boxes.push_back({world(14.0, 10.0, -1.0), world(14.2, 10.2, 1.0)});
  CellRegion occupancy, elevation;
  for (int i = 0; i < 2; ++i) {
    changes = mapper.integrate(scanScene(w.scene, w.lidar, w.sensor, 0.0));
    occupancy = occupancy.united(regionOf(changes, layers::kOccupancy));
    elevation = elevation.united(regionOf(changes, layers::kElevation));
  }
  EXPECT_EQ(layer(belief, layers::kOccupancy)[cellAt(belief, 14.05, 10.05)], 1.0f);
  EXPECT_TRUE(occupancy.contains(cellAt(belief, 14.05, 10.05)));
  EXPECT_LE(occupancy.width(), 6);
  EXPECT_LE(occupancy.height(), 6);
  EXPECT_LE(elevation.cellCount(), 36);  // the ground behind the post is only shadowed
}

TEST(TerrainMapper, SameScansGiveIdenticalBeliefBytes) {
  AnalyticScene scene;
  scene.slope_y = 0.08;
  scene.ground_z = -0.08 * kOrigin.y();
  scene.boxes = {{world(13.0, 8.0, -1.0), world(13.5, 8.5, 0.9)}};
  LidarModel lidar;
  lidar.azimuth_step_deg = 0.5;
  lidar.range_noise_sd_m = 0.03;
  auto run = [&](TerrainMap& belief, std::vector<std::vector<MapChange>>& all) {
    MappingParams p = everyScan();
    p.prune_every_n_scans = 3;
    TerrainMapper mapper(belief, p);
    NormalSource noise(99);
    for (int i = 0; i < 8; ++i) {
      const double x = 9.0 + 0.2 * i;
      const Eigen::Vector3d s = world(x, 10.0, scene.groundAt(0, kOrigin.y() + 10.0) + 0.8);
      all.push_back(mapper.integrate(scanScene(scene, lidar, s, 0.1 * i, &noise)));
    }
    return std::make_pair(mapper.mosaic().meanLayer().data(),
                          mapper.mosaic().varianceLayer().data());
  };
  TerrainMap a = prior(200, 200, 0.0f, 0.0f), b = prior(200, 200, 0.0f, 0.0f);
  std::vector<std::vector<MapChange>> ca, cb;
  const auto ma = run(a, ca), mb = run(b, cb);
  for (const char* name : {layers::kElevation, layers::kOccupancy}) {
    const auto& la = layer(a, name).data();
    const auto& lb = layer(b, name).data();
    ASSERT_EQ(la.size(), lb.size());
    EXPECT_EQ(std::memcmp(la.data(), lb.data(), la.size() * sizeof(float)), 0) << name;
  }
  EXPECT_EQ(std::memcmp(ma.first.data(), mb.first.data(), ma.first.size() * sizeof(float)), 0);
  EXPECT_EQ(std::memcmp(ma.second.data(), mb.second.data(), ma.second.size() * sizeof(float)), 0);
  ASSERT_EQ(ca.size(), cb.size());
  for (std::size_t i = 0; i < ca.size(); ++i) {
    ASSERT_EQ(ca[i].size(), cb[i].size());
    for (std::size_t j = 0; j < ca[i].size(); ++j) {
      EXPECT_EQ(ca[i][j].layer, cb[i][j].layer);
      EXPECT_EQ(ca[i][j].region, cb[i][j].region);
    }
  }
}

TEST(TerrainMapper, AnObstacleThatLeavesIsClearedOnlyOnConfidentFreeSpace) {
  FlatWorld w;
  // Lower than the sensor: once it is gone, returns from the ground behind pass through every
  // voxel it filled (a ray without a return is no evidence, so a taller box's top would stay).
  w.scene.boxes.push_back({world(13.0, 9.8, -1.0), world(13.4, 10.2, 0.7)});
  TerrainMap belief = prior(200, 200, 0.0f, 0.0f);
  TerrainMapper mapper(belief, everyScan());
  NormalSource noise(29);
  for (int i = 0; i < 4; ++i) mapper.integrate(scanScene(w.scene, w.lidar, w.sensor, 0.0, &noise));
  const FloatLayer& occ = layer(belief, layers::kOccupancy);
  const CellIndex face = cellAt(belief, 13.05, 10.05);
  ASSERT_EQ(occ[face], 1.0f);
  w.scene.boxes.clear();
  // Its most-hit voxel: 4 hits from unknown. The cell stays occupied while that voxel is
  // (log-odds > 0) and is free once some band voxel is at or below p = 0.2, at the latest when
  // that same voxel gets there.
  const MappingParams p;
  auto logOdds = [](double q) { return std::log(q / (1 - q)); };
  const double l0 = std::min(4 * logOdds(p.prob_hit), logOdds(p.clamping_max));
  const int occupied_for = int(std::ceil(l0 / -logOdds(p.prob_miss))) - 1;  // 8
  const int cleared_by =
      int(std::ceil((l0 - logOdds(p.clear_max_probability)) / -logOdds(p.prob_miss)));  // 12
  ASSERT_LT(occupied_for, cleared_by);
  for (int i = 1; i <= cleared_by; ++i) {
    mapper.integrate(scanScene(w.scene, w.lidar, w.sensor, 0.0, &noise));
    if (i <= occupied_for) {
      ASSERT_EQ(occ[face], 1.0f) << "cleared after " << i << " scans";
    }
  }
  EXPECT_EQ(occ[face], 0.0f);
}

TEST(TerrainMapper, TiledRegionsCoverTheSameCellsAsOneBox) {
  AnalyticScene scene;
  scene.slope_x = 0.04;
  scene.ground_z = -0.04 * kOrigin.x();
  LidarModel lidar;
  lidar.azimuth_step_deg = 0.5;
  lidar.range_noise_sd_m = 0.02;
  TerrainMap one = prior(300, 200, 0.0f, 0.0f), tiled = prior(300, 200, 0.0f, 0.0f);
  MappingParams p = everyScan();
  TerrainMapper a(one, p);
  p.region_tile_cells = 32;
  TerrainMapper b(tiled, p);
  NormalSource na(23), nb(23);
  for (int i = 0; i < 4; ++i) {
    const double x = 10.0 + 0.5 * i;
    const Eigen::Vector3d s = world(x, 10.0, scene.groundAt(kOrigin.x() + x, 0) + 0.8);
    const TerrainMap before = tiled;
    const auto ca = a.integrate(scanScene(scene, lidar, s, 0.0, &na));
    const auto cb = b.integrate(scanScene(scene, lidar, s, 0.0, &nb));
    ASSERT_EQ(one.floatLayer(layers::kElevation).data(),
              tiled.floatLayer(layers::kElevation).data());
    const FloatLayer& e0 = layer(before, layers::kElevation);
    const FloatLayer& e1 = layer(tiled, layers::kElevation);
    EXPECT_EQ(regionOf(cb, layers::kElevation), regionOf(ca, layers::kElevation));
    std::int64_t tiled_cells = 0;
    for (const MapChange& c : cb) {
      if (c.layer != layers::kElevation) continue;
      tiled_cells += c.region.cellCount();
      EXPECT_EQ(c.region.ix0 / 32, (c.region.ix1 - 1) / 32);  // inside one tile
      EXPECT_EQ(c.region.iy0 / 32, (c.region.iy1 - 1) / 32);
    }
    EXPECT_LT(tiled_cells, regionOf(ca, layers::kElevation).cellCount());
    for (int iy = 0; iy < 200; ++iy)
      for (int ix = 0; ix < 300; ++ix) {
        if (test::sameBits(e0(ix, iy), e1(ix, iy))) continue;
        bool covered = false;
        for (const MapChange& c : cb)
          covered |= c.layer == layers::kElevation && c.region.contains({ix, iy});
        ASSERT_TRUE(covered) << ix << "," << iy;
      }
  }
}

TEST(TerrainMapper, SoilObservationsAreFusedByMajority) {
  TerrainMap belief = prior(50, 40, 0.0f, 0.0f);
  TerrainMapper mapper(belief, everyScan());
  belief.clearDirty(layers::kSoilLabel);
  LabelLayer& soil = belief.labelLayer(layers::kSoilLabel);
  // One confused observation ties with the prior and changes nothing.
  EXPECT_TRUE(mapper.observeSoil({{{5, 6}, 2}}).empty());
  EXPECT_EQ(soil(5, 6), 0);
  auto changes = mapper.observeSoil({{{5, 6}, 2}, {{30, 20}, 1}, {{30, 20}, 1}});
  ASSERT_EQ(changes.size(), 1u);
  EXPECT_EQ(changes[0].layer, layers::kSoilLabel);
  EXPECT_EQ(changes[0].region, (CellRegion{5, 6, 31, 21}));
  EXPECT_TRUE(belief.dirty(layers::kSoilLabel).empty());
  EXPECT_EQ(soil(5, 6), 2);
  EXPECT_EQ(soil(30, 20), 1);
  EXPECT_EQ(soil(6, 6), 0);
  EXPECT_EQ(mapper.lastStats().soil_cells_changed, 2);

  const std::vector<std::int32_t> kept = soil.data();
  EXPECT_THROW(mapper.observeSoil({{{1, 1}, 1}, {{2, 2}, 3}}), InputError);
  EXPECT_THROW(mapper.observeSoil({{{1, 1}, 1}, {{50, 2}, 1}}), InputError);
  EXPECT_THROW(mapper.observeSoil({{{-1, 1}, 1}}), InputError);
  EXPECT_EQ(soil.data(), kept);
  // The rejected batches cast no votes: one more observation ties again.
  EXPECT_TRUE(mapper.observeSoil({{{1, 1}, 1}}).empty());
}

TEST(TerrainMapper, BadSetupsAreInputErrorsNamingTheParameter) {
  TerrainMap belief = prior(50, 40, 0.0f, 0.0f);
  MappingParams p;
  p.octree_resolution_m = 0.15;
  try {
    TerrainMapper m(belief, p);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("mapping.octree_resolution_m"), std::string::npos);
  }
  p = {};
  p.voxel_leaf_m = 0.0;
  EXPECT_THROW(TerrainMapper m(belief, p), InputError);

  TerrainMap huge(GridGeometry({0, 0}, 0.02, 40000, 1));
  p = {};
  p.octree_resolution_m = 0.02;
  p.obstacle_min_height_m = 0.25;
  try {
    TerrainMapper m(huge, p);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("key space"), std::string::npos);
  }
  p = {};
  p.ground_radius_m = 0.05;  // reaches no neighbour of a 0.1 m cell
  try {
    TerrainMapper m(belief, p);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("mapping.ground_radius_m"), std::string::npos);
  }
  p = {};
  p.residual_spacing_m = 0.55;
  try {
    TerrainMapper m(belief, p);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("mapping.residual_spacing_m"), std::string::npos);
  }
  TerrainMap bare(GridGeometry({0, 0}, 0.1, 10, 10));
  TerrainMapper m(bare, MappingParams{});
  EXPECT_TRUE(bare.hasFloatLayer(layers::kElevation));
  EXPECT_TRUE(bare.hasFloatLayer(layers::kOccupancy));
  EXPECT_THROW(m.observeSoil({{{1, 1}, 0}}), InputError);
  EXPECT_TRUE(m.observeSoil({}).empty());
}

TEST(TerrainMapper, StatisticsCountTheStages) {
  FlatWorld w;
  TerrainMap belief = prior(200, 200, 0.0f, 0.0f);
  MappingParams p;
  p.octree_every_n_scans = 2;
  TerrainMapper mapper(belief, p);
  NormalSource noise(1);
  const LidarScan scan = scanScene(w.scene, w.lidar, w.sensor, 0.0, &noise);
  mapper.integrate(scan);
  const MappingStats& s = mapper.lastStats();
  EXPECT_EQ(s.points_in, std::int64_t(scan.cloud.size()));
  EXPECT_LE(s.points_in_range, s.points_in);
  EXPECT_LT(s.points_filtered, s.points_in_range);
  EXPECT_GT(s.points_filtered, 0);
  EXPECT_EQ(s.octree_scans, 1);
  EXPECT_GT(s.octree_free_voxels, 0);
  EXPECT_GE(s.total_ms, s.filter_ms);
  mapper.integrate(scan);
  EXPECT_EQ(mapper.lastStats().octree_scans, 0);  // every second scan only
  EXPECT_EQ(mapper.totalStats().scans, 2);
  EXPECT_EQ(mapper.totalStats().points_in, 2 * s.points_in);
}

}  // namespace
}  // namespace tp::perception
