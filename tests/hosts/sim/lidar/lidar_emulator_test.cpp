#include "lidar_emulator.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "tp/diagnostics.hpp"

namespace tp::sim {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;
// Points are stored as float: a 30 m coordinate carries about 2e-6 m of rounding.
constexpr double kFloatTol = 1e-5;

// An 80 m x 80 m world centred on the origin at 0.1 m, flat at `ground`.
struct FlatWorld {
  GridGeometry geometry{{-40.0, -40.0}, 0.1, 800, 800};
  FloatLayer surface;
  explicit FlatWorld(float ground) : surface(800, 800, ground) {}
  // Raises the cells whose centres lie in [x0, x1) x [y0, y1) to `height`.
  void block(double x0, double x1, double y0, double y1, float height) {
    for (int iy = 0; iy < 800; ++iy)
      for (int ix = 0; ix < 800; ++ix) {
        const Eigen::Vector2d c = geometry.cellCenter({ix, iy});
        if (c.x() >= x0 && c.x() < x1 && c.y() >= y0 && c.y() < y1) surface(ix, iy) = height;
      }
  }
};

LidarParams noiseless() {
  LidarParams p;
  p.range_noise_sd_m = 0;
  p.height_noise_sd_m = 0;
  p.dropout_probability = 0;
  return p;
}

// Downward channels only, so that at 1 m over a plane every ray returns within 11.5 m.
LidarParams allDownward() {
  LidarParams p = noiseless();
  p.vertical_fov_min_deg = -15;
  p.vertical_fov_max_deg = -5;
  return p;
}

Eigen::Isometry3d at(double x, double y, double z) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translation() = Eigen::Vector3d(x, y, z);
  return t;
}

Eigen::Vector3d vec(const pcl::PointXYZ& p) { return {p.x, p.y, p.z}; }

// Neighbouring rays are 0.25 deg or more apart: 1 - cos(0.25 deg) = 9.5e-6.
bool alongRay(const pcl::PointXYZ& p, const Eigen::Vector3d& d) {
  return vec(p).normalized().dot(d) > 1.0 - 1e-7;
}

double sampleSd(const std::vector<double>& v, double* mean_out = nullptr) {
  double mean = 0;
  for (double x : v) mean += x;
  mean /= double(v.size());
  double ss = 0;
  for (double x : v) ss += (x - mean) * (x - mean);
  if (mean_out) *mean_out = mean;
  return std::sqrt(ss / double(v.size() - 1));
}

TEST(LidarEmulator, FlatPlaneRangesAreClosedFormAndOnlyDownwardRaysInRangeReturn) {
  const FlatWorld world(0.2f);
  const LidarEmulator lidar(noiseless(), world.geometry, world.surface);  // 16 ch, +-15 deg
  const double height = 1.2;
  const Eigen::Isometry3d pose = at(0.3, -0.7, height);
  std::mt19937_64 rng(1);
  const perception::LidarScan scan = lidar.scan(pose, 12.5, rng);
  EXPECT_EQ(scan.stamp_s, 12.5);
  EXPECT_TRUE(scan.sensor_to_world.isApprox(pose));

  // Rays fire azimuth-major, so the expected returns come in the cloud's order.
  std::size_t next = 0;
  int channels_returning = 0;
  for (int c = 0; c < lidar.params().channels; ++c) {
    const double el = lidar.elevationRad(c);
    const double range = el < 0 ? (height - 0.2) / std::sin(-el) : INFINITY;
    channels_returning += range <= 30.0;
  }
  for (int r = 0; r < lidar.rayCount(); ++r) {
    const Eigen::Vector3d d = lidar.rayDirection(r);
    if (d.z() >= 0 || (height - 0.2) / -d.z() > 30.0) continue;
    ASSERT_LT(next, scan.cloud.size());
    const Eigen::Vector3d p = vec(scan.cloud[next++]);
    EXPECT_NEAR(p.norm(), (height - 0.2) / -d.z(), kFloatTol);
    EXPECT_NEAR((pose * p).z(), 0.2, kFloatTol);
    EXPECT_NEAR(p.normalized().dot(d), 1.0, 1e-9);
  }
  EXPECT_EQ(next, scan.cloud.size());
  // -15..-3 deg reach the plane within 30 m; -1 deg would need 57 m.
  EXPECT_EQ(channels_returning, 7);
  EXPECT_EQ(scan.cloud.size(), std::size_t(7 * 1080));
}

TEST(LidarEmulator, PointCountIsChannelsTimesStepsAndAzimuthsSpanTheFov) {
  const FlatWorld world(0.0f);
  const LidarEmulator lidar(allDownward(), world.geometry, world.surface);
  std::mt19937_64 rng(1);
  const auto scan = lidar.scan(at(0, 0, 1.0), 0.0, rng);
  ASSERT_EQ(lidar.rayCount(), 16 * 1080);
  ASSERT_EQ(scan.cloud.size(), std::size_t(16 * 1080));
  EXPECT_EQ(scan.cloud.width, 16u * 1080u);
  EXPECT_EQ(scan.cloud.height, 1u);
  double lo = 10, hi = -10;
  for (const auto& p : scan.cloud) {
    ASSERT_TRUE(std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z));
    const double az = std::atan2(p.y, p.x);
    lo = std::min(lo, az);
    hi = std::max(hi, az);
  }
  // Azimuth bins are centred: the outermost rays are half a step inside +-135 deg.
  EXPECT_NEAR(lo, -134.875 * kDeg, 1e-6);
  EXPECT_NEAR(hi, 134.875 * kDeg, 1e-6);
  EXPECT_NEAR(lidar.azimuthRad(0), -134.875 * kDeg, 1e-12);
  EXPECT_NEAR(lidar.elevationRad(15), -5 * kDeg, 1e-12);
}

TEST(LidarEmulator, TiltedSensorStillPutsEveryPointOnThePlane) {
  const FlatWorld world(-0.5f);
  const LidarEmulator lidar(noiseless(), world.geometry, world.surface);
  const Eigen::Isometry3d pose = lidar.sensorToWorld({1.0, 2.0, -0.5}, 0.7, 0.12, -0.2);
  std::mt19937_64 rng(1);
  const auto scan = lidar.scan(pose, 0.0, rng);
  ASSERT_GT(scan.cloud.size(), 1000u);
  for (const auto& p : scan.cloud) ASSERT_NEAR((pose * vec(p)).z(), -0.5, kFloatTol);
}

TEST(LidarEmulator, LevelRaysHitAFaceAtTheAnalyticDistanceAndTheGroundOtherwise) {
  FlatWorld world(0.0f);
  world.block(3.0, 4.0, -2.0, 2.0, 3.0f);  // face at x = 3, |y| < 2, 3 m tall
  LidarParams p = noiseless();
  p.channels = 31;  // -15..15 deg in 1 deg steps: channel 15 is level
  const LidarEmulator lidar(p, world.geometry, world.surface);
  const double h = 0.5;
  std::mt19937_64 rng(1);
  const auto scan = lidar.scan(at(0, 0, h), 0.0, rng);

  std::size_t next = 0;
  int face_hits = 0, level_face_hits = 0;
  for (int r = 0; r < lidar.rayCount(); ++r) {
    const Eigen::Vector3d d = lidar.rayDirection(r);
    const double t_ground = d.z() < 0 ? h / -d.z() : INFINITY;
    double t_face = INFINITY;
    if (d.x() > 0) {
      const double t = 3.0 / d.x();
      const double y = t * d.y(), z = h + t * d.z();
      if (std::abs(std::abs(y) - 2.0) < 1e-3 || std::abs(z - 3.0) < 1e-3) {
        // Grazing an edge: which side of it the ray falls is rounding; skip the ray.
        if (next < scan.cloud.size() && alongRay(scan.cloud[next], d)) ++next;
        continue;
      }
      if (std::abs(y) < 2.0 && z <= 3.0 && z >= 0.0) t_face = t;
    }
    const double want = std::min(t_ground, t_face);
    if (want > 30.0) continue;
    ASSERT_LT(next, scan.cloud.size());
    EXPECT_NEAR(vec(scan.cloud[next++]).norm(), want, kFloatTol) << "ray " << r;
    if (t_face < t_ground) {
      ++face_hits;
      level_face_hits += std::abs(d.z()) < 1e-12;
    }
  }
  EXPECT_EQ(next, scan.cloud.size());
  EXPECT_GT(face_hits, 1000);
  EXPECT_GT(level_face_hits, 200);  // |azimuth| < atan(2/3) = 33.7 deg: 269 level rays
}

TEST(LidarEmulator, ABlockHidesTheOneBehindIt) {
  FlatWorld world(0.0f);
  world.block(3.0, 4.0, -1.0, 1.0, 2.0f);
  world.block(6.0, 7.0, -3.0, 3.0, 2.0f);
  LidarParams p = noiseless();
  p.channels = 1;
  p.vertical_fov_min_deg = p.vertical_fov_max_deg = 0;  // one level ring at 1 m
  const LidarEmulator lidar(p, world.geometry, world.surface);
  std::mt19937_64 rng(1);
  const auto scan = lidar.scan(at(0, 0, 1.0), 0.0, rng);
  int near = 0, far = 0;
  for (const auto& q : scan.cloud) {
    const double az = std::atan2(q.y, q.x);
    if (std::abs(q.x - 3.0) < 1e-4) {
      ++near;
      EXPECT_LT(std::abs(std::tan(az)), 1.0 / 3.0 + 1e-9);
    } else {
      ASSERT_NEAR(q.x, 6.0, 1e-4) << "a point on neither face";
      ++far;
      // Only where the near block does not cover the far one.
      EXPECT_GT(std::abs(std::tan(az)), 1.0 / 3.0 - 1e-9);
      EXPECT_LT(std::abs(std::tan(az)), 0.5 + 1e-9);
    }
  }
  // atan(1/3) = 18.43 deg, atan(1/2) = 26.57 deg, at 0.25 deg per ray.
  EXPECT_NEAR(near, 2 * 18.43 / 0.25, 2);
  EXPECT_NEAR(far, 2 * (26.57 - 18.43) / 0.25, 2);
}

TEST(LidarEmulator, ReturnsNearerThanMinRangeAreDiscarded) {
  const FlatWorld world(0.0f);
  LidarParams p = allDownward();
  p.min_range_m = 5.0;  // 1 m / sin(el) < 5 m for el below -11.5 deg
  const LidarEmulator lidar(p, world.geometry, world.surface);
  std::mt19937_64 rng(1);
  const auto scan = lidar.scan(at(0, 0, 1.0), 0.0, rng);
  int want = 0;
  for (int c = 0; c < p.channels; ++c) want += 1.0 / std::sin(-lidar.elevationRad(c)) >= 5.0;
  EXPECT_EQ(scan.cloud.size(), std::size_t(want * 1080));
  for (const auto& q : scan.cloud) EXPECT_GE(vec(q).norm(), 5.0 - kFloatTol);
}

TEST(LidarEmulator, ASensorBuriedInTheGroundSeesNothing) {
  const FlatWorld world(1.0f);
  const LidarEmulator lidar(noiseless(), world.geometry, world.surface);
  std::mt19937_64 rng(1);
  // Every ray meets the column it starts in at range 0 < min_range_m.
  EXPECT_TRUE(lidar.scan(at(0, 0, 0.5), 0.0, rng).cloud.empty());
}

TEST(LidarEmulator, UnknownCellsGiveNoPoints) {
  FlatWorld world(0.0f);
  world.block(2.0, 5.0, -40.0, 40.0, kUnknown);
  const LidarEmulator lidar(allDownward(), world.geometry, world.surface);
  std::mt19937_64 rng(1);
  const auto scan = lidar.scan(at(0, 0, 1.0), 0.0, rng);
  ASSERT_GT(scan.cloud.size(), 1000u);
  for (const auto& q : scan.cloud) EXPECT_FALSE(q.x > 2.0 + 1e-4 && q.x < 5.0 - 1e-4) << q;

  FlatWorld unknown(kUnknown);
  const LidarEmulator blind(allDownward(), unknown.geometry, unknown.surface);
  EXPECT_TRUE(blind.scan(at(0, 0, 1.0), 0.0, rng).cloud.empty());
}

TEST(LidarEmulator, DropoutFractionMatchesTheProbability) {
  const FlatWorld world(0.0f);
  LidarParams p = allDownward();
  p.dropout_probability = 0.1;
  const LidarEmulator lidar(p, world.geometry, world.surface);
  std::mt19937_64 rng(99);
  const double n = lidar.rayCount();
  const double kept = double(lidar.scan(at(0, 0, 1.0), 0.0, rng).cloud.size());
  const double sd = std::sqrt(n * 0.1 * 0.9);  // binomial
  EXPECT_NEAR(kept, 0.9 * n, 5 * sd);
  EXPECT_LT(kept, n);
}

TEST(LidarEmulator, RangeNoiseHasTheConfiguredSdAlongTheRay) {
  const FlatWorld world(0.0f);
  LidarParams p = allDownward();
  p.range_noise_sd_m = 0.05;
  const LidarEmulator lidar(p, world.geometry, world.surface);
  std::mt19937_64 rng(3);
  const auto scan = lidar.scan(at(0, 0, 1.0), 0.0, rng);
  ASSERT_EQ(scan.cloud.size(), std::size_t(lidar.rayCount()));  // noise keeps all in [0.5, 30]
  std::vector<double> err;
  for (int r = 0; r < lidar.rayCount(); ++r) {
    const Eigen::Vector3d d = lidar.rayDirection(r), q = vec(scan.cloud[std::size_t(r)]);
    err.push_back(q.norm() - 1.0 / -d.z());
    EXPECT_NEAR(q.normalized().dot(d), 1.0, 1e-9);
  }
  double mean = 0;
  const double sd = sampleSd(err, &mean);
  const double n = double(err.size());
  EXPECT_NEAR(mean, 0.0, 5 * 0.05 / std::sqrt(n));
  EXPECT_NEAR(sd, 0.05, 5 * 0.05 / std::sqrt(2 * n));
}

TEST(LidarEmulator, HeightNoiseMovesPointsAlongWorldZWithTheConfiguredSd) {
  const FlatWorld world(0.0f);
  LidarParams p = allDownward();
  const LidarEmulator clean(p, world.geometry, world.surface);
  p.height_noise_sd_m = 0.03;
  const LidarEmulator noisy(p, world.geometry, world.surface);
  const Eigen::Isometry3d pose = clean.sensorToWorld({0.5, 0.5, 0.0}, 1.1, 0.05, 0.08);
  std::mt19937_64 rng(4);
  const auto a = clean.scan(pose, 0.0, rng);
  const auto b = noisy.scan(pose, 0.0, rng);
  ASSERT_EQ(a.cloud.size(), b.cloud.size());
  std::vector<double> dz;
  for (std::size_t i = 0; i < a.cloud.size(); ++i) {
    const Eigen::Vector3d wa = pose * vec(a.cloud[i]), wb = pose * vec(b.cloud[i]);
    ASSERT_NEAR(wa.x(), wb.x(), kFloatTol);
    ASSERT_NEAR(wa.y(), wb.y(), kFloatTol);
    dz.push_back(wb.z() - wa.z());
  }
  double mean = 0;
  const double sd = sampleSd(dz, &mean);
  const double n = double(dz.size());
  EXPECT_NEAR(mean, 0.0, 5 * 0.03 / std::sqrt(n));
  EXPECT_NEAR(sd, 0.03, 5 * 0.03 / std::sqrt(2 * n) + kFloatTol);
}

TEST(LidarEmulator, SameSeedGivesTheSameCloudAndAnotherSeedAnotherOne) {
  FlatWorld world(0.0f);
  world.block(4.0, 6.0, -3.0, 1.0, 1.5f);
  LidarParams p;
  p.dropout_probability = 0.05;
  p.range_noise_sd_m = 0.02;
  p.height_noise_sd_m = 0.01;
  const LidarEmulator lidar(p, world.geometry, world.surface);
  const Eigen::Isometry3d pose = lidar.sensorToWorld({0.0, 0.0, 0.0}, 0.3, 0.0, 0.0);
  auto cloud = [&](std::uint64_t seed) {
    std::mt19937_64 rng(seed);
    return lidar.scan(pose, 0.0, rng).cloud;
  };
  const auto a = cloud(11), b = cloud(11), c = cloud(12);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    ASSERT_EQ(a[i].x, b[i].x);
    ASSERT_EQ(a[i].y, b[i].y);
    ASSERT_EQ(a[i].z, b[i].z);
  }
  bool differs = a.size() != c.size();
  for (std::size_t i = 0; !differs && i < a.size(); ++i) differs = a[i].x != c[i].x;
  EXPECT_TRUE(differs);
}

TEST(LidarEmulator, RejectsBadParametersAndAMismatchedSurface) {
  const FlatWorld world(0.0f);
  LidarParams p;
  p.channels = 0;
  EXPECT_THROW(LidarEmulator(p, world.geometry, world.surface), InputError);
  EXPECT_THROW(LidarEmulator(LidarParams{}, world.geometry, FloatLayer(10, 10, 0.0f)), InputError);
}

}  // namespace
}  // namespace tp::sim
