// A real airborne LAS tile (../shared/data/lidar/Topography.las, Quebec MTM 7 coordinates) in
// a manifest as a world-frame cloud: the replay maps it where it lies on a map whose origin is
// the tile's, and the heights it maps are those of the same points read through PCL from their
// PCD twin.
#include <gtest/gtest.h>
#include <pcl/io/pcd_io.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>

#include "replay.hpp"
#include "replay_fixtures.hpp"
#include "replay_manifest.hpp"
#include "tp/io/geotiff_io.hpp"

namespace tp::rgator {
namespace {

namespace fs = std::filesystem;

// PROVENANCE.md: the PCD's x, y are the LAS's minus these.
const Eigen::Vector2d kPcdShift(273357.0, 5274357.0);

TEST(ReplayOfAnAirborneLas, MapsTheTileWhereItLiesWithTheHeightsOfItsPoints) {
  const fs::path data = tp::test::sharedDataDir() / "lidar";
  const fs::path las = data / "Topography.las", pcd = data / "Topography_local.pcd";
  if (!fs::exists(las) || !fs::exists(pcd)) GTEST_SKIP() << "../shared/data/lidar is absent";
  pcl::PointCloud<pcl::PointXYZL> reference;
  ASSERT_EQ(pcl::io::loadPCDFile(pcd.string(), reference), 0);

  // The sensor 2 m above the ground (LAS class 2) near the tile's middle.
  const Eigen::Vector2d middle = kPcdShift + Eigen::Vector2d(143.0, 143.0);
  double ground = NAN, best = INFINITY;
  for (const auto& p : reference) {
    const double d = (kPcdShift + Eigen::Vector2d(p.x, p.y) - middle).norm();
    if (p.label == 2 && d < best) best = d, ground = p.z;
  }
  ASSERT_LT(best, 10.0) << "no ground point near the middle";
  const Eigen::Vector3d sensor(middle.x(), middle.y(), ground + 2.0);

  // The prior: a coarse DEM of the ground points, 5 m blocks averaged (the kind of prior the
  // paper starts from), 80 m x 80 m around the sensor; the replay resamples it to 1 m.
  const Eigen::Vector2d origin = middle - Eigen::Vector2d(40.0, 40.0);
  TerrainMap coarse(GridGeometry(origin, 5.0, 16, 16));
  FloatLayer& z = coarse.addFloatLayer(layers::kElevation, 0.0f);
  std::vector<int> hits(16 * 16, 0);
  for (const auto& p : reference)
    if (p.label == 2)
      if (const auto c = coarse.geometry().cellAt(kPcdShift + Eigen::Vector2d(p.x, p.y))) {
        z(c->ix, c->iy) += p.z;
        ++hits[c->iy * 16 + c->ix];
      }
  for (int iy = 0; iy < 16; ++iy)
    for (int ix = 0; ix < 16; ++ix)
      z(ix, iy) = hits[iy * 16 + ix] ? z(ix, iy) / hits[iy * 16 + ix] : float(ground);
  tp::test::TempDir files;
  const fs::path prior = files / "prior.tif";
  writeGeoTiff(coarse, layers::kElevation, prior);

  test::Loaded l(test::demReplayConfig(prior, "resolution_m: 1.0", 1.0, 2000));

  const fs::path dir = l.dir / "log";
  fs::create_directories(dir);
  test::writeStandingPoses(dir / "poses.csv", {sensor.x(), sensor.y(), ground}, 1.0);
  char yaml[768];
  std::snprintf(yaml, sizeof yaml,
                "format: terrainplanner-replay-manifest\nversion: 1\nposes: poses.csv\n"
                "clouds:\n  - {t: 0.0, file: %s, frame: world, pose: [%.17g, %.17g, %.17g, 0, "
                "0, 0]}\nstart: [%.17g, %.17g, 0]\ngoal: [%.17g, %.17g, 0]\n",
                las.string().c_str(), sensor.x(), sensor.y(), sensor.z(), sensor.x(), sensor.y(),
                sensor.x() + 15.0, sensor.y());
  std::ofstream(dir / "manifest.yaml") << yaml;

  const ReplayResult r = Replay(l.config, l.registry, readManifestLog(dir / "manifest.yaml")).run();
  EXPECT_TRUE(r.events.empty()) << r.events.front().detail;
  EXPECT_EQ(r.clouds.integrated, 1u);

  // Per 1 m cell within the LiDAR's 25 m: the mean of the ground points (LAS class 2) in it,
  // against the coarse prior there and against what the replay mapped.
  const GridGeometry& g = r.belief->geometry();
  std::map<std::pair<int, int>, std::pair<double, int>> truth;
  for (const auto& p : reference) {
    const Eigen::Vector2d xy = kPcdShift + Eigen::Vector2d(p.x, p.y);
    const auto c = g.cellAt(xy);
    if (p.label != 2 || !c || (xy - sensor.head<2>()).norm() > 25.0) continue;
    auto& [sum, n] = truth[{c->ix, c->iy}];
    sum += p.z, ++n;
  }
  const FloatLayer& mapped = r.belief->floatLayer(layers::kElevation);
  const FloatLayer& before = r.prior_map->floatLayer(layers::kElevation);
  std::vector<double> prior_error, mapped_error;
  for (const auto& [cell, sum_n] : truth) {
    const double want = sum_n.first / sum_n.second;
    prior_error.push_back(std::abs(before(cell.first, cell.second) - want));
    mapped_error.push_back(std::abs(mapped(cell.first, cell.second) - want));
  }
  ASSERT_GT(truth.size(), 100u) << "too few ground cells near the sensor";
  const auto median = [](std::vector<double> v) {
    std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
    return v[v.size() / 2];
  };
  // The 5 m prior misses the micro-relief; the mapped heights are the points' own.
  EXPECT_LT(median(mapped_error), 0.02) << "prior's median error " << median(prior_error);
  EXPECT_LT(median(mapped_error), 0.5 * median(prior_error));
}

}  // namespace
}  // namespace tp::rgator
