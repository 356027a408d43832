// The mapped belief measured against the truth it was mapped from (SPEC §6): a world generated
// with the default scenario's relief and obstacles (configs/default.yaml, on 40 m x 40 m), its
// coarse prior, and the default 16-channel LiDAR driven 20 m in a straight line at 1 m/s, 10 Hz,
// through the mapper. What the planner reads from the belief must be what is there: no obstacle
// where the truth has none, every post and fence the sensor saw marked, and no slope the cost
// model calls lethal where the truth is gentle. Figures are printed for hosts/perception/README.md.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <random>

#include "lidar_emulator.hpp"
#include "prior_map.hpp"
#include "sim_test_world.hpp"
#include "sim_world.hpp"
#include "terrain_contact.hpp"
#include "terrain_mapper.hpp"
#include "test_support.hpp"
#include "tp/io/synthetic_terrain.hpp"

namespace tp::sim {
namespace {

constexpr std::uint64_t kSeed = 1;
constexpr double kSpeed = 1.0;              // m/s, the Jackal's nominal speed
constexpr double kRate = 10.0;              // scans per second
constexpr double kDriveM = 20.0;            // along +x
constexpr int kEarlyScans = 15;             // 1.5 s: when the closed loop used to give up
constexpr double kLethalSlope = 1.0 / 1.5;  // alpha_fuse = 1.5, c_high = 1: lethal on its own
constexpr double kGentleSlope = 0.4;
constexpr int kSeenReturns = 3;  // an obstacle the sensor returned fewer points from is not seen
// The top of the voxel an obstacle band starts in lies up to obstacle_min_height_m + 1.5 octree
// voxels (0.15 + 0.3 m) above the ground: an obstacle's top below that can leave the voxel mostly
// free space, which may clear its cell.
constexpr double kTall = 0.45;
const Eigen::Vector2d kLane0(10.0, 20.0);  // where the search for an obstacle-free lane starts

SyntheticTerrainParams worldParams() {
  SyntheticTerrainParams p;
  p.cells_x = 400;
  p.cells_y = 400;
  p.resolution_m = 0.1;
  p.seed = kSeed;
  p.amplitude_m = 1.5;
  p.persistence = 0.4;
  p.soil_fractions = {0.1, 0.15, 0.1, 0.275, 0.275, 0.1};
  p.obstacle_density = 0.03;
  p.obstacle_mix = {0.3, 0.3, 0.25, 0.15};
  return p;
}

// Centred differences on the interior, as the slope term takes them.
double slopeAt(const FloatLayer& h, int ix, int iy, double res) {
  const double gx = (double(h(ix + 1, iy)) - h(ix - 1, iy)) / (2 * res);
  const double gy = (double(h(ix, iy + 1)) - h(ix, iy - 1)) / (2 * res);
  return std::hypot(gx, gy);
}

double distanceToSegment(const Eigen::Vector2d& p, const Eigen::Vector2d& a,
                         const Eigen::Vector2d& b) {
  const Eigen::Vector2d d = b - a;
  const double t = std::clamp((p - a).dot(d) / std::max(d.squaredNorm(), 1e-12), 0.0, 1.0);
  return (p - (a + t * d)).norm();
}

double percent(std::int64_t part, std::int64_t whole) {
  return 100.0 * double(part) / double(std::max<std::int64_t>(whole, 1));
}

// The measures at one moment of the drive. "Near" cells: interior cells within 15 m of the path
// driven so far with no true obstacle within one cell.
struct Figures {
  std::int64_t observed = 0;          // cells with a mosaic height
  std::int64_t false_obstacles = 0;   // observed, occupied, no true obstacle within one cell
  std::int64_t next_to_obstacle = 0;  // observed, occupied, free in the truth, next to a true one
  std::int64_t near_cells = 0;
  std::int64_t spurious_steep = 0;  // near: belief slope > kLethalSlope, truth's < kGentleSlope
  std::int64_t slope_excess = 0;    // near: belief slope above the truth's by more than 0.3
  std::int64_t ground_cells = 0;    // observed near cells
  double ground_rms = 0;            // belief elevation vs truth there [m]
  std::int64_t gap_cells = 0;       // near cells never observed
  double gap_rms = 0, gap_prior_rms = 0;  // belief and prior vs truth there [m]
  int posts_seen = 0, posts_marked = 0;   // posts and fences the prior lacked
  int prior_posts = 0, prior_posts_kept = 0;
  int boulders_seen = 0, boulders_marked = 0;
  std::int64_t prior_obstacle_cells = 0;  // observed true obstacle cells the prior had, not pits
  std::int64_t prior_obstacle_cells_cleared = 0;
  std::int64_t tall_prior_obstacle_cells_cleared = 0;  // of them, kTall or taller

  void print(const char* when) const {
    std::cout << "[mapping vs truth, " << when << "] observed " << observed
              << " cells; false obstacles " << false_obstacles << " ("
              << percent(false_obstacles, observed) << " %), next to true ones " << next_to_obstacle
              << "; spurious steep " << spurious_steep << " of " << near_cells << " ("
              << percent(spurious_steep, near_cells) << " %), slope excess > 0.3 "
              << percent(slope_excess, near_cells) << " %; ground rms " << ground_rms
              << " m; gaps rms " << gap_rms << " m (prior " << gap_prior_rms
              << " m); new posts/fences marked " << posts_marked << "/" << posts_seen
              << ", prior ones kept " << prior_posts_kept << "/" << prior_posts
              << ", boulders marked " << boulders_marked << "/" << boulders_seen
              << "; prior obstacle cells cleared " << prior_obstacle_cells_cleared << "/"
              << prior_obstacle_cells << " (" << tall_prior_obstacle_cells_cleared << " of them "
              << kTall << " m tall or more)\n";
  }
};

class MappingVsTruth : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    std::vector<SyntheticObstacle> obstacles;
    TerrainMap truth = generateSyntheticTerrain(worldParams(), obstacles);
    clearLane(truth);
    WorldParams wp;
    wp.soil_table = std::filesystem::path(tp::test::sourceDir()) / "configs/soils/paper.yaml";
    world_ = new SimWorld(SimWorld::create(std::move(truth), wp, kSeed, std::move(obstacles)));
    prior_ = new TerrainMap(makePriorMap(*world_, PriorParams{}, kSeed));
    belief_ = new TerrainMap(*prior_);
    returns_.assign(world_->geometry().cellCount(), 0);

    const Vehicle jackal = test::jackal();
    const LidarEmulator lidar(LidarParams{}, world_->geometry(),
                              world_->map().floatLayer(layers::kSurface));
    perception::TerrainMapper mapper(*belief_, perception::MappingParams{});
    std::mt19937_64 rng(kSeed);
    const int scans = int(std::lround(kDriveM / kSpeed * kRate)) + 1;
    for (int i = 0; i < scans; ++i) {
      const double t = i / kRate;
      const Eigen::Vector2d at = start_ + Eigen::Vector2d(kSpeed * t, 0.0);
      const Pose2 pose{at.x(), at.y(), 0.0};
      const TerrainContact c = settle(world_->map(), layers::kElevation, jackal, pose);
      ASSERT_TRUE(c.known);
      const perception::LidarScan scan =
          lidar.scan(lidar.sensorToWorld({pose.x, pose.y, c.z}, pose.yaw, c.pitch, c.roll), t, rng);
      ASSERT_GT(scan.cloud.size(), 1000u) << "the sensor is inside an obstacle at scan " << i;
      countObstacleReturns(scan);
      mapper.integrate(scan);
      if (i + 1 == kEarlyScans) early_ = new Figures(measure(mapper, at));
    }
    late_ = new Figures(measure(mapper, start_ + Eigen::Vector2d(kDriveM, 0.0)));
    early_->print("after 1.5 s");
    late_->print("after 20 m");
  }
  static void TearDownTestSuite() {
    delete early_;
    delete late_;
    delete belief_;
    delete prior_;
    delete world_;
  }

  // The obstacles are dense (about one post per 3 m^2): the drive takes the first lane along +x
  // with no depression within 1 m, and the posts, boulders and fences within 0.7 m of it are
  // taken out of the truth, so that the vehicle does not drive through one.
  static void clearLane(TerrainMap& truth) {
    const GridGeometry& g = truth.geometry();
    FloatLayer& occ = truth.floatLayer(layers::kOccupancy);
    FloatLayer& height = truth.floatLayer(layers::kObstacleHeight);
    auto within = [&](const Eigen::Vector2d& a, double r, auto&& visit) {
      const Eigen::Vector2d b = a + Eigen::Vector2d(kDriveM, 0.0);
      for (int iy = 0; iy < g.ny(); ++iy)
        for (int ix = 0; ix < g.nx(); ++ix)
          if (distanceToSegment(g.cellCenter({ix, iy}), a, b) <= r) visit(ix, iy);
    };
    for (int k = 0;; ++k) {
      ASSERT_LT(k, 40) << "no lane without a depression";
      const Eigen::Vector2d a =
          kLane0 + Eigen::Vector2d(0.0, 0.5 * ((k + 1) / 2) * (k % 2 ? 1 : -1));
      bool pit = false;
      within(a, 1.0, [&](int ix, int iy) { pit |= occ(ix, iy) > 0.5f && height(ix, iy) <= 0.0f; });
      if (pit) continue;
      within(a, 0.7, [&](int ix, int iy) { occ(ix, iy) = height(ix, iy) = 0.0f; });
      start_ = a;
      return;
    }
  }

  // Returns from 3 m or farther on each true obstacle cell, counted here (not by the mapper):
  // what the sensor gave the mapper to find.
  static void countObstacleReturns(const perception::LidarScan& scan) {
    const GridGeometry& g = world_->geometry();
    const FloatLayer& true_occ = world_->map().floatLayer(layers::kOccupancy);
    for (const pcl::PointXYZ& p : scan.cloud) {
      if (p.getVector3fMap().norm() < 3.0f) continue;
      const Eigen::Vector3d w = scan.sensor_to_world * p.getVector3fMap().cast<double>();
      const std::optional<CellIndex> c = g.cellAt(w.head<2>());
      if (c && true_occ[*c] > 0.5f) ++returns_[g.linearIndex(*c)];
    }
  }

  static Figures measure(const perception::TerrainMapper& mapper, const Eigen::Vector2d& at) {
    Figures f;
    const TerrainMap& truth = world_->map();
    const GridGeometry& g = truth.geometry();
    const double res = g.resolution();
    const FloatLayer& true_h = truth.floatLayer(layers::kElevation);
    const FloatLayer& true_occ = truth.floatLayer(layers::kOccupancy);
    const FloatLayer& obstacle_height = truth.floatLayer(layers::kObstacleHeight);
    const FloatLayer& h = belief_->floatLayer(layers::kElevation);
    const FloatLayer& occ = belief_->floatLayer(layers::kOccupancy);
    const FloatLayer& prior_h = prior_->floatLayer(layers::kElevation);
    const FloatLayer& prior_occ = prior_->floatLayer(layers::kOccupancy);
    double ground_sq = 0, gap_sq = 0, gap_prior_sq = 0;
    for (int iy = 1; iy + 1 < g.ny(); ++iy)
      for (int ix = 1; ix + 1 < g.nx(); ++ix) {
        const CellIndex c{ix, iy};
        const bool observed = mapper.mosaic().observed(c);
        bool obstacle_by = false;
        for (int dy = -1; dy <= 1; ++dy)
          for (int dx = -1; dx <= 1; ++dx) obstacle_by |= true_occ(ix + dx, iy + dy) > 0.5f;
        if (observed) {
          ++f.observed;
          const bool marked = occ[c] > 0.5f;
          f.false_obstacles += marked && !obstacle_by;
          f.next_to_obstacle += marked && obstacle_by && true_occ[c] <= 0.5f;
          if (true_occ[c] > 0.5f && prior_occ[c] > 0.5f && obstacle_height[c] > 0.0f) {
            ++f.prior_obstacle_cells;
            f.prior_obstacle_cells_cleared += occ[c] == 0.0f;
            f.tall_prior_obstacle_cells_cleared += occ[c] == 0.0f && obstacle_height[c] >= kTall;
          }
        }
        if (obstacle_by || distanceToSegment(g.cellCenter(c), start_, at) > 15.0) continue;
        ++f.near_cells;
        const double belief_slope = slopeAt(h, ix, iy, res),
                     true_slope = slopeAt(true_h, ix, iy, res);
        f.spurious_steep += belief_slope > kLethalSlope && true_slope < kGentleSlope;
        f.slope_excess += belief_slope - true_slope > 0.3;
        if (observed) {
          ++f.ground_cells;
          ground_sq += std::pow(double(h[c]) - true_h[c], 2);
        } else {
          ++f.gap_cells;
          gap_sq += std::pow(double(h[c]) - true_h[c], 2);
          gap_prior_sq += std::pow(double(prior_h[c]) - true_h[c], 2);
        }
      }
    f.ground_rms = std::sqrt(ground_sq / double(std::max<std::int64_t>(f.ground_cells, 1)));
    f.gap_rms = std::sqrt(gap_sq / double(std::max<std::int64_t>(f.gap_cells, 1)));
    f.gap_prior_rms = std::sqrt(gap_prior_sq / double(std::max<std::int64_t>(f.gap_cells, 1)));
    countObstacles(at, f);
    return f;
  }

  // A post, fence or boulder counts when the sensor returned kSeenReturns points from it (from
  // 3 m or more), it lies within 10 m of the path driven so far, and it was not taken out for
  // the lane; it is marked when a belief cell within 0.15 m of its footprint is occupied.
  static void countObstacles(const Eigen::Vector2d& at, Figures& f) {
    const GridGeometry& g = world_->geometry();
    const FloatLayer& true_occ = world_->map().floatLayer(layers::kOccupancy);
    const FloatLayer& occ = belief_->floatLayer(layers::kOccupancy);
    const FloatLayer& prior_occ = prior_->floatLayer(layers::kOccupancy);
    for (const SyntheticObstacle& o : world_->obstacles()) {
      const bool post = o.kind == ObstacleKind::post || o.kind == ObstacleKind::fence;
      if ((!post && o.kind != ObstacleKind::boulder) || o.cells == 0) continue;
      const double to_path =
          std::min({distanceToSegment(o.end_a, start_, at), distanceToSegment(o.end_b, start_, at),
                    distanceToSegment(o.center, start_, at)});
      if (to_path > 10.0) continue;
      const double reach = o.radius_m + 0.15;
      const Eigen::Vector2d r = Eigen::Vector2d::Constant(reach);
      const CellRegion box =
          g.regionOf(o.end_a.cwiseMin(o.end_b) - r, o.end_a.cwiseMax(o.end_b) + r);
      bool in_prior = false, marked = false;
      int returns = 0;
      for (int iy = box.iy0; iy < box.iy1; ++iy)
        for (int ix = box.ix0; ix < box.ix1; ++ix) {
          if (distanceToSegment(g.cellCenter({ix, iy}), o.end_a, o.end_b) > reach) continue;
          if (true_occ(ix, iy) > 0.5f) {
            returns += returns_[g.linearIndex({ix, iy})];
            in_prior |= prior_occ(ix, iy) > 0.5f;
          }
          marked |= occ(ix, iy) > 0.5f;
        }
      if (returns < kSeenReturns) continue;
      if (!post) {
        if (in_prior) continue;
        ++f.boulders_seen;
        f.boulders_marked += marked;
      } else if (in_prior) {
        ++f.prior_posts;
        f.prior_posts_kept += marked;
      } else {
        ++f.posts_seen;
        f.posts_marked += marked;
      }
    }
  }

  static inline Eigen::Vector2d start_;
  static inline std::vector<int> returns_;
  static inline SimWorld* world_ = nullptr;
  static inline TerrainMap* prior_ = nullptr;
  static inline TerrainMap* belief_ = nullptr;
  static inline Figures* early_ = nullptr;
  static inline Figures* late_ = nullptr;
};

TEST_F(MappingVsTruth, TheDriveSeesTheSurroundings) {
  // Keeps the bounds below meaningful: the rings are sparse, but 20 m of them cover much.
  EXPECT_GT(early_->observed, 5000);
  EXPECT_GT(late_->observed, 40000);
  EXPECT_GT(late_->posts_seen, 30);
  EXPECT_GT(late_->prior_posts, 30);
}

// Was 1.2 % (1.5 s) and 1.6 % (20 m) of the observed cells: ground returns in the band of cells
// whose ground came from the prior, and a post's 0.2 m voxel column taking its neighbours.
TEST_F(MappingVsTruth, NoObstacleWhereTheTruthHasNone) {
  for (const Figures* f : {early_, late_}) {
    EXPECT_LT(double(f->false_obstacles), 1e-3 * double(f->observed))
        << f->false_obstacles << " of " << f->observed;
    // Next to a true obstacle a cell may take a spilled return; far fewer than the obstacles.
    EXPECT_LT(double(f->next_to_obstacle), 0.03 * double(f->observed));
  }
}

// Was 0.42 % and 0.62 % of the near cells: faces in the mosaic, the prior's error as steps.
TEST_F(MappingVsTruth, NoLethalSlopeWhereTheTruthIsGentle) {
  for (const Figures* f : {early_, late_}) {
    EXPECT_LT(double(f->spurious_steep), 2e-3 * double(f->near_cells))
        << f->spurious_steep << " of " << f->near_cells;
    EXPECT_LT(double(f->slope_excess), 3e-3 * double(f->near_cells))
        << f->slope_excess << " of " << f->near_cells;
  }
}

TEST_F(MappingVsTruth, ObservedGroundIsTheTruthAndTheGapsNoWorseThanThePrior) {
  for (const Figures* f : {early_, late_}) {
    EXPECT_LT(f->ground_rms, 0.02);
    EXPECT_LE(f->gap_rms, f->gap_prior_rms);
    EXPECT_GT(f->gap_cells, 10000);
  }
}

TEST_F(MappingVsTruth, EveryObstacleSeenNearThePathIsMarkedAndThePriorsKept) {
  for (const Figures* f : {early_, late_}) {
    EXPECT_EQ(f->posts_marked, f->posts_seen);
    EXPECT_EQ(f->prior_posts_kept, f->prior_posts);
    EXPECT_EQ(f->boulders_marked, f->boulders_seen);
    // A boulder's rim, lower than that, may go; its body not.
    EXPECT_EQ(f->tall_prior_obstacle_cells_cleared, 0);
    EXPECT_LT(double(f->prior_obstacle_cells_cleared), 0.2 * double(f->prior_obstacle_cells));
  }
}

}  // namespace
}  // namespace tp::sim
