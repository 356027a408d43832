// A real DEM as the prior (a GeoTIFF through core's GDAL reader, ../shared/data/dem), a
// manifest log of clouds sampled from that same surface: the replay seeds on the DEM, maps the
// clouds onto it and keeps planning.
#include <gtest/gtest.h>
#include <pcl/io/pcd_io.h>

#include <cmath>
#include <cstdio>
#include <fstream>

#include "replay.hpp"
#include "replay_fixtures.hpp"
#include "replay_manifest.hpp"
#include "tp/io/geotiff_io.hpp"

namespace tp::rgator {
namespace {

namespace fs = std::filesystem;

// The south-west corner of the first block of `n` x `n` cells that are all known (the DEM is
// a merged-tile footprint with 37 % nodata).
std::optional<CellIndex> knownBlock(const TerrainMap& dem, int n) {
  const FloatLayer& z = dem.floatLayer(layers::kElevation);
  const GridGeometry& g = dem.geometry();
  for (int iy = 0; iy + n <= g.ny(); iy += 5)
    for (int ix = 0; ix + n <= g.nx(); ix += 5) {
      bool known = true;
      for (int y = iy; y < iy + n && known; ++y)
        for (int x = ix; x < ix + n && known; ++x) known = std::isfinite(z(x, y));
      if (known) return CellIndex{ix, iy};
    }
  return std::nullopt;
}

// Points on the DEM's surface every 0.5 m within `radius` of the sensor, in its (level) frame.
pcl::PointCloud<pcl::PointXYZ> surfaceCloud(const TerrainMap& dem, const Eigen::Vector3d& sensor,
                                            double radius) {
  pcl::PointCloud<pcl::PointXYZ> c;
  for (double dy = -radius; dy <= radius; dy += 0.5)
    for (double dx = -radius; dx <= radius; dx += 0.5) {
      if (dx * dx + dy * dy > radius * radius || dx * dx + dy * dy < 1.0) continue;
      const double z =
          dem.sampleBilinear(layers::kElevation, sensor.head<2>() + Eigen::Vector2d(dx, dy));
      if (std::isfinite(z)) c.push_back({float(dx), float(dy), float(z - sensor.z())});
    }
  return c;
}

TEST(ReplayOnADem, SeedsOnTheGeoTiffPriorAndMapsTheCloudsOntoIt) {
  const fs::path tif = tp::test::sharedDataDir() / "dem" / "small_dem_3m_merged.tif";
  if (!fs::exists(tif)) GTEST_SKIP() << tif << " is absent (../shared/data)";
  DemReadOptions o;
  o.z_scale = 0.01;    // PROVENANCE.md: centimetres
  o.resolution = 1.5;  // the mapping's octree takes voxels up to 2 m: half the DEM's cell
  const TerrainMap dem = readDemRaster(tif, o);
  ASSERT_EQ(dem.geometry().resolution(), 1.5);
  const auto block = knownBlock(dem, 80);
  ASSERT_TRUE(block) << "no 120 m x 120 m known block";
  const Eigen::Vector2d sw = dem.geometry().cellCenter(*block);
  const Eigen::Vector2d start = sw + Eigen::Vector2d(15.0, 60.0),
                        goal = start + Eigen::Vector2d(30.0, 0.0);
  const double ground = dem.sampleBilinear(layers::kElevation, start);
  ASSERT_TRUE(std::isfinite(ground));

  test::Loaded l(test::demReplayConfig(tif, "z_scale: 0.01, resolution_m: 1.5", 1.5, 20000,
                                       "hybrid: {repair_time_s: 30, reseed_time_s: 60, "
                                       "repair_slice_s: 30, repair_slice_iterations: 384, "
                                       "lookahead_m: 20}\n"));

  const fs::path dir = l.dir / "log";
  fs::create_directories(dir);
  const Eigen::Vector3d sensor(start.x(), start.y(), ground + 2.0);
  pcl::io::savePCDFileBinary((dir / "a.pcd").string(), surfaceCloud(dem, sensor, 25.0));
  test::writeStandingPoses(dir / "poses.csv", {start.x(), start.y(), ground}, 2.0);
  char yaml[512];
  std::snprintf(yaml, sizeof yaml,
                "format: terrainplanner-replay-manifest\nversion: 1\nposes: poses.csv\n"
                "sensor_extrinsic: {xyz: [0, 0, 2.0]}\n"
                "clouds:\n  - {t: 0.0, file: a.pcd}\n  - {t: 1.0, file: a.pcd}\n"
                "start: [%.17g, %.17g, 0]\ngoal: [%.17g, %.17g, 0]\n",
                start.x(), start.y(), goal.x(), goal.y());
  std::ofstream(dir / "manifest.yaml") << yaml;

  const ReplayResult r = Replay(l.config, l.registry, readManifestLog(dir / "manifest.yaml")).run();
  // The prior is the GeoTIFF, cell for cell.
  EXPECT_EQ(r.prior, "map");
  ASSERT_EQ(r.prior_map->geometry(), dem.geometry());
  const auto& prior_z = r.prior_map->floatLayer(layers::kElevation).data();
  const auto& dem_z = dem.floatLayer(layers::kElevation).data();
  ASSERT_EQ(prior_z.size(), dem_z.size());
  std::size_t differ = 0;  // NaN (nodata) where the DEM has it, the same value elsewhere
  for (std::size_t i = 0; i < dem_z.size(); ++i)
    differ += !(prior_z[i] == dem_z[i] || (std::isnan(prior_z[i]) && std::isnan(dem_z[i])));
  EXPECT_EQ(differ, 0u);
  // The cloud stamped at the start is mapped before the seed is tried. VD-RRT* finds no path
  // on this DEM within its budget today (reported in the RGator README); when it does, the
  // replay runs on and maps the second cloud too.
  EXPECT_TRUE(r.events.empty()) << r.events.front().detail;
  if (r.outcome == "completed") {
    EXPECT_EQ(r.clouds.integrated, 2u);
    ASSERT_FALSE(r.record.plans.empty());
    const Path& seed = r.record.plans.front().path;
    EXPECT_EQ(r.record.plans.front().action, "seeded");
    EXPECT_LT((seed.front().pose.position() - start).norm(), 3.0);
    EXPECT_LT((seed.back().pose.position() - goal).norm(), 3.0);
  } else {
    EXPECT_EQ(r.outcome, "planner_failed");
    EXPECT_NE(r.reason.find("no initial path"), std::string::npos) << r.reason;
    EXPECT_EQ(r.clouds.integrated, 1u);
  }
  // The mapped cells around the sensor hold the surface the clouds were sampled from.
  const FloatLayer& mapped = r.belief->floatLayer(layers::kElevation);
  const GridGeometry& g = r.belief->geometry();
  int checked = 0;
  for (int iy = 0; iy < g.ny(); ++iy)
    for (int ix = 0; ix < g.nx(); ++ix) {
      const double d = (g.cellCenter({ix, iy}) - start).norm();
      if (d < 3.0 || d > 20.0) continue;
      EXPECT_NEAR(mapped(ix, iy), dem.floatLayer(layers::kElevation)(ix, iy), 0.2)
          << ix << ", " << iy;
      ++checked;
    }
  EXPECT_GT(checked, 50);
}

}  // namespace
}  // namespace tp::rgator
