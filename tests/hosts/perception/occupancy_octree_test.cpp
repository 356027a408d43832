#include <gtest/gtest.h>

#include "occupancy_octree.hpp"
#include "tp/random/portable_draws.hpp"

#include <map>
#include <random>
#include <tuple>

namespace tp::perception {
namespace {

pcl::PointCloud<pcl::PointXYZ> cloudOf(std::initializer_list<Eigen::Vector3f> points) {
  pcl::PointCloud<pcl::PointXYZ> c;
  for (const auto& p : points) c.push_back(pcl::PointXYZ(p.x(), p.y(), p.z()));
  return c;
}

double distance(const OccupancyOctree& t, const octomap::OcTreeKey& k, const Eigen::Vector3f& o) {
  const octomap::point3d c = t.tree().keyToCoord(k);
  return (Eigen::Vector3f(c.x(), c.y(), c.z()) - o).norm();
}

TEST(OccupancyOctree, BandIndicesAreTheVoxelCentresInside) {
  const OccupancyOctree t(MappingParams{});  // 0.2 m: centres at 0.1, 0.3, ...
  EXPECT_EQ(t.bandLow(0.25), 1);             // centre 0.3
  EXPECT_EQ(t.bandHigh(1.5), 7);             // centre 1.5
  EXPECT_EQ(t.bandLow(0.3), 1);
  EXPECT_EQ(t.bandLow(-0.05), 0);   // centre 0.1
  EXPECT_EQ(t.bandHigh(0.09), -1);  // centre -0.1
  EXPECT_EQ(t.indexOf(-0.01), -1);
  EXPECT_EQ(t.indexOf(0.39), 1);
}

TEST(OccupancyOctree, RayClearsUpToTheEndpointWhichIsOccupied) {
  OccupancyOctree t(MappingParams{});
  const Eigen::Vector3f o(0.1f, 0.1f, 0.5f), end(5.1f, 0.1f, 0.5f);
  OctreeUpdate u;
  t.insert(cloudOf({end}), {}, o, u);
  ASSERT_EQ(u.occupied.size(), 1u);
  const octomap::OcTreeKey hit = u.occupied.keys().front();
  EXPECT_EQ(OccupancyOctree::indexOf(hit, 0), 25);
  EXPECT_EQ(OccupancyOctree::indexOf(hit, 2), 2);
  EXPECT_EQ(u.free.size(), 25u);  // voxels 0..24 along x
  for (const auto& k : u.free.keys()) {
    EXPECT_FALSE(u.occupied.contains(k));
    EXPECT_EQ(OccupancyOctree::indexOf(k, 1), 0);
    EXPECT_EQ(OccupancyOctree::indexOf(k, 2), 2);
  }
  EXPECT_EQ(t.band(25, 0, 2, 2), BandVerdict::occupied);
  // One miss (p = 0.4) is not yet confident: clear_max_probability 0.2 takes four.
  EXPECT_EQ(t.band(10, 0, 0, 5), BandVerdict::unknown);
  for (int i = 0; i < 3; ++i) t.insert(cloudOf({end}), {}, o, u);
  EXPECT_EQ(t.band(10, 0, 0, 5), BandVerdict::free);
  EXPECT_EQ(t.band(10, 1, 0, 5), BandVerdict::unknown);  // never observed
  EXPECT_EQ(t.band(25, 0, 0, 5), BandVerdict::occupied);
}

TEST(OccupancyOctree, FarReturnsMarkTheirEndpointButClearOnlyToTheClearingRange) {
  MappingParams p;
  p.clearing_range_m = 4.0;
  OccupancyOctree t(p);
  const Eigen::Vector3f o(0.05f, 0.05f, 0.5f), far(12.05f, 0.05f, 0.05f), near(2.05f, 3.05f, 0.45f);
  OctreeUpdate u;
  t.insert(cloudOf({far, near}), {}, o, u);
  EXPECT_EQ(u.occupied.size(), 2u);
  double farthest_free = 0;
  for (const auto& k : u.free.keys()) farthest_free = std::max(farthest_free, distance(t, k, o));
  EXPECT_LE(farthest_free, p.clearing_range_m + 2 * t.resolution());
  EXPECT_GE(farthest_free, p.clearing_range_m - t.resolution());
  for (const auto& k : u.occupied.keys()) {
    const double d = distance(t, k, o);
    EXPECT_TRUE(std::abs(d - (far - o).norm()) < 0.2 || std::abs(d - (near - o).norm()) < 0.2) << d;
  }
}

TEST(OccupancyOctree, AClearFractionStopsTheRayButNotTheHit) {
  OccupancyOctree t(MappingParams{});
  const Eigen::Vector3f o(0.1f, 0.1f, 0.5f), end(8.1f, 0.1f, 0.5f);
  OctreeUpdate u;
  t.insert(cloudOf({end}), {0.5f}, o, u);
  ASSERT_EQ(u.occupied.size(), 1u);
  EXPECT_EQ(OccupancyOctree::indexOf(u.occupied.keys().front(), 0), 40);
  EXPECT_EQ(u.free.size(), 20u);  // voxels 0..19: the ray stops in voxel 20, at 4.1 m
  for (const auto& k : u.free.keys()) EXPECT_LT(OccupancyOctree::indexOf(k, 0), 20);
  t.insert(cloudOf({end}), {0.0f}, o, u);
  EXPECT_TRUE(u.free.empty());
  EXPECT_EQ(u.occupied.size(), 1u);
}

TEST(OccupancyOctree, PruningKeepsEveryAnswer) {
  MappingParams pruned_every_two;
  pruned_every_two.prune_every_n_scans = 2;
  MappingParams never;
  never.prune_every_n_scans = 10000;
  OccupancyOctree a(pruned_every_two), b(never);
  pcl::PointCloud<pcl::PointXYZ> wall;
  for (int y = -20; y <= 20; ++y)
    for (int z = 0; z < 10; ++z) wall.push_back(pcl::PointXYZ(6.0f, 0.1f * y, 0.1f * z));
  OctreeUpdate ua, ub;
  for (int i = 0; i < 8; ++i) {
    a.insert(wall, {}, {0.0f, 0.0f, 0.5f}, ua);
    b.insert(wall, {}, {0.0f, 0.0f, 0.5f}, ub);
  }
  EXPECT_LT(a.nodeCount(), b.nodeCount());
  for (const auto* set : {&ub.free, &ub.occupied})
    for (const auto& k : set->keys()) {
      const int ix = OccupancyOctree::indexOf(k, 0), iy = OccupancyOctree::indexOf(k, 1),
                iz = OccupancyOctree::indexOf(k, 2);
      EXPECT_EQ(a.band(ix, iy, iz, iz), b.band(ix, iy, iz, iz));
    }
}

// With whole rays and no clearing limit a scan goes in exactly as OctoMap's own
// insertPointCloud(..., lazy_eval = true, discretize = true) puts it: the same leaves with the
// same log-odds, scan after scan (an independent reference for the ray casting, the
// de-duplication and "occupied wins").
TEST(OccupancyOctree, WholeRaysGiveOctoMapsOwnInsertPointCloud) {
  MappingParams p;
  p.clearing_range_m = p.max_range_m;
  p.prune_every_n_scans = 1000;
  OccupancyOctree ours(p);
  octomap::OcTree reference(p.octree_resolution_m);
  reference.setProbHit(p.prob_hit);
  reference.setProbMiss(p.prob_miss);
  reference.setClampingThresMin(p.clamping_min);
  reference.setClampingThresMax(p.clamping_max);
  reference.setOccupancyThres(p.occupancy_threshold);
  std::mt19937_64 rng(11);
  auto uniform = [&](double lo, double hi) { return float(uniformDraw(rng, lo, hi)); };
  OctreeUpdate u;
  for (int scan = 0; scan < 6; ++scan) {
    const Eigen::Vector3f o(uniform(-1, 1), uniform(-1, 1), uniform(0.3, 1.5));
    pcl::PointCloud<pcl::PointXYZ> cloud;
    octomap::Pointcloud scan_points;
    for (int i = 0; i < 3000; ++i) {
      // Ground returns, and a wall the rays of the next scans cross again.
      const bool wall = i % 4 == 0;
      const pcl::PointXYZ q(wall ? 6.0f : uniform(-12, 12), uniform(-12, 12),
                            wall ? uniform(0, 2) : uniform(-0.1, 0.1));
      cloud.push_back(q);
      scan_points.push_back(q.x, q.y, q.z);
    }
    ours.insert(cloud, {}, o, u);
    reference.insertPointCloud(scan_points, octomap::point3d(o.x(), o.y(), o.z()), -1.0, true,
                               true);
    ASSERT_FALSE(u.free.empty());
    std::map<std::tuple<int, int, int>, float> want;
    for (auto it = reference.begin_leafs(); it != reference.end_leafs(); ++it)
      want[{it.getKey()[0], it.getKey()[1], it.getKey()[2]}] = it->getLogOdds();
    std::size_t leaves = 0;
    for (auto it = ours.tree().begin_leafs(); it != ours.tree().end_leafs(); ++it, ++leaves) {
      const auto found = want.find({it.getKey()[0], it.getKey()[1], it.getKey()[2]});
      ASSERT_NE(found, want.end()) << "scan " << scan;
      ASSERT_EQ(found->second, it->getLogOdds()) << "scan " << scan;
    }
    EXPECT_EQ(leaves, want.size()) << "scan " << scan;
  }
}

}  // namespace
}  // namespace tp::perception
