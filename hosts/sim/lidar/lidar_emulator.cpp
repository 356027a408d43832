#include "lidar_emulator.hpp"

#include <cmath>
#include <numbers>
#include <optional>

#include "column_ray_cast.hpp"
#include "sensor_pose.hpp"

namespace tp::sim {

namespace {

constexpr double kRadPerDeg = std::numbers::pi / 180.0;

const LidarParams& validated(const LidarParams& p) {
  p.validate();
  return p;
}

}  // namespace

LidarEmulator::LidarEmulator(const LidarParams& params, const GridGeometry& geometry,
                             const FloatLayer& surface)
    : params_(validated(params)), mipmap_(geometry, surface) {
  const int steps = params_.azimuthSteps();
  directions_.reserve(std::size_t(params_.rayCount()));
  for (int a = 0; a < steps; ++a) {
    const double az = azimuthRad(a);
    for (int c = 0; c < params_.channels; ++c) {
      const double el = elevationRad(c);
      directions_.emplace_back(std::cos(el) * std::cos(az), std::cos(el) * std::sin(az),
                               std::sin(el));
    }
  }
}

double LidarEmulator::azimuthRad(int step) const {
  return kRadPerDeg *
         (-0.5 * params_.horizontal_fov_deg + (step + 0.5) * params_.horizontal_resolution_deg);
}

double LidarEmulator::elevationRad(int channel) const {
  const double lo = params_.vertical_fov_min_deg, hi = params_.vertical_fov_max_deg;
  if (params_.channels == 1) return kRadPerDeg * 0.5 * (lo + hi);
  return kRadPerDeg * (lo + channel * (hi - lo) / (params_.channels - 1));
}

Eigen::Isometry3d LidarEmulator::sensorToWorld(const Eigen::Vector3d& vehicle_position,
                                               double yaw_rad, double pitch_rad,
                                               double roll_rad) const {
  return tp::sim::sensorToWorld(vehicle_position, yaw_rad, pitch_rad, roll_rad,
                                params_.mount_xyz_m);
}

perception::LidarScan LidarEmulator::scan(const Eigen::Isometry3d& sensor_to_world, double stamp_s,
                                          std::mt19937_64& rng) const {
  perception::LidarScan out;
  out.stamp_s = stamp_s;
  out.sensor_to_world = sensor_to_world;
  out.cloud.header.stamp = std::uint64_t(std::llround(stamp_s * 1e6));
  out.cloud.header.frame_id = "lidar";
  out.cloud.reserve(directions_.size());

  const Eigen::Matrix3d rotation = sensor_to_world.linear();
  const Eigen::Vector3d world_up_in_sensor = rotation.transpose() * Eigen::Vector3d::UnitZ();
  const ColumnRayCaster caster(mipmap_, sensor_to_world.translation());
  GaussianDraws draws(rng);
  for (const Eigen::Vector3d& d : directions_) {
    const std::optional<double> hit = caster.cast(rotation * d, params_.max_range_m);
    if (!hit || *hit < params_.min_range_m) continue;
    if (const auto point = measure(*hit, d, world_up_in_sensor, draws))
      out.cloud.push_back(pcl::PointXYZ(float(point->x()), float(point->y()), float(point->z())));
  }
  out.cloud.is_dense = true;
  return out;
}

std::optional<Eigen::Vector3d> LidarEmulator::measure(double range, const Eigen::Vector3d& ray,
                                                      const Eigen::Vector3d& world_up,
                                                      GaussianDraws& draws) const {
  const LidarParams& p = params_;
  if (p.dropout_probability > 0 && draws.uniform() < p.dropout_probability) return std::nullopt;
  if (p.range_noise_sd_m > 0) range += p.range_noise_sd_m * draws.normal();
  if (range < p.min_range_m || range > p.max_range_m) return std::nullopt;
  Eigen::Vector3d point = range * ray;
  if (p.height_noise_sd_m > 0) point += p.height_noise_sd_m * draws.normal() * world_up;
  return point;
}

}  // namespace tp::sim
