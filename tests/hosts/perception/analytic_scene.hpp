#pragma once

// A LiDAR scan of an analytic scene (a plane plus boxes), ray-cast in closed form, for the
// mapping tests and bench: independent of the simulator's LiDAR emulator.

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <vector>

#include "lidar_scan.hpp"

namespace tp::test {

// An axis-aligned box [lo, hi].
struct Box {
  Eigen::Vector3d lo, hi;
};

struct AnalyticScene {
  // Ground: z = ground_z + slope_x * x + slope_y * y.
  double ground_z = 0.0;
  double slope_x = 0.0;
  double slope_y = 0.0;
  std::vector<Box> boxes;

  double groundAt(double x, double y) const { return ground_z + slope_x * x + slope_y * y; }

  // Distance along the unit ray (o, d) to the first surface, or +inf.
  double cast(const Eigen::Vector3d& o, const Eigen::Vector3d& d) const {
    double best = std::numeric_limits<double>::infinity();
    const double denom = d.z() - slope_x * d.x() - slope_y * d.y();
    if (std::abs(denom) > 1e-12) {
      const double t = (groundAt(o.x(), o.y()) - o.z()) / denom;
      if (t > 0) best = t;
    }
    for (const Box& b : boxes) best = std::min(best, slab(o, d, b));
    return best;
  }

  static double slab(const Eigen::Vector3d& o, const Eigen::Vector3d& d, const Box& b) {
    double t0 = 0.0, t1 = std::numeric_limits<double>::infinity();
    for (int i = 0; i < 3; ++i) {
      if (std::abs(d[i]) < 1e-12) {
        if (o[i] < b.lo[i] || o[i] > b.hi[i]) return std::numeric_limits<double>::infinity();
        continue;
      }
      double a = (b.lo[i] - o[i]) / d[i], c = (b.hi[i] - o[i]) / d[i];
      if (a > c) std::swap(a, c);
      t0 = std::max(t0, a);
      t1 = std::min(t1, c);
      if (t0 > t1) return std::numeric_limits<double>::infinity();
    }
    return t0 > 0 ? t0 : std::numeric_limits<double>::infinity();
  }
};

// A spinning multi-channel LiDAR (SPEC §3 defaults: 16 channels over +-15 deg, 30 m).
struct LidarModel {
  int channels = 16;
  double fov_vertical_deg = 30.0;
  double fov_horizontal_deg = 270.0;
  double azimuth_step_deg = 0.25;
  double max_range_m = 30.0;
  double range_noise_sd_m = 0.0;
};

// Gaussian draws from the raw 64-bit stream: identical on every standard library.
class NormalSource {
 public:
  explicit NormalSource(std::uint64_t seed) : rng_(seed) {}
  double operator()() {
    const double u1 = (double(rng_() >> 11) + 0.5) * 0x1.0p-53;
    const double u2 = double(rng_() >> 11) * 0x1.0p-53;
    return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * M_PI * u2);
  }

 private:
  std::mt19937_64 rng_;
};

// One scan from a sensor at `position` with heading `yaw` (level), in the sensor frame.
inline perception::LidarScan scanScene(const AnalyticScene& scene, const LidarModel& lidar,
                                       const Eigen::Vector3d& position, double yaw,
                                       NormalSource* noise = nullptr, double stamp_s = 0.0) {
  perception::LidarScan scan;
  scan.stamp_s = stamp_s;
  scan.sensor_to_world =
      Eigen::Translation3d(position) * Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ());
  const Eigen::Matrix3d R = scan.sensor_to_world.linear();
  const int steps = int(std::lround(lidar.fov_horizontal_deg / lidar.azimuth_step_deg));
  for (int ch = 0; ch < lidar.channels; ++ch) {
    const double el = (-0.5 * lidar.fov_vertical_deg +
                       lidar.fov_vertical_deg * ch / std::max(1, lidar.channels - 1)) *
                      M_PI / 180.0;
    for (int a = 0; a < steps; ++a) {
      const double az =
          (-0.5 * lidar.fov_horizontal_deg + a * lidar.azimuth_step_deg) * M_PI / 180.0;
      const Eigen::Vector3d ds(std::cos(el) * std::cos(az), std::cos(el) * std::sin(az),
                               std::sin(el));
      double t = scene.cast(position, R * ds);
      if (!(t <= lidar.max_range_m)) continue;
      if (noise) t += lidar.range_noise_sd_m * (*noise)();
      const Eigen::Vector3d p = ds * t;
      scan.cloud.push_back(pcl::PointXYZ(float(p.x()), float(p.y()), float(p.z())));
    }
  }
  return scan;
}

}  // namespace tp::test
