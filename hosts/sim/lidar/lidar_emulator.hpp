#pragma once

#include <Eigen/Geometry>
#include <optional>
#include <random>
#include <vector>

#include "gaussian_draws.hpp"
#include "height_mipmap.hpp"
#include "lidar_params.hpp"
#include "lidar_scan.hpp"

namespace tp::sim {

// A spinning LiDAR over the true world (SPEC §6): rays cast against the world's surface layer
// (ground elevation + obstacle heights) as flat-topped columns (see castRay), one revolution per
// scan() at a single pose (no motion skew). Built once per world: it owns the surface's mipmap.
//
// Ray order is azimuth-major, as a spinning sensor fires: ray r = a * channels + c, azimuth step a
// at -fov/2 + (a + 1/2) * resolution about the sensor's +z from +x, channel c from the lowest
// elevation up. Each ray gives at most one point; a ray is silent when it meets nothing within
// max_range_m, first meets the surface nearer than min_range_m, drops out, or its noisy range
// leaves [min_range_m, max_range_m].
//
// Noise, in ray order, for each ray that meets the surface in range: one uniform for the dropout
// (only if dropout_probability > 0); if kept, one normal for the range (only if
// range_noise_sd_m > 0), then one for the world z (only if height_noise_sd_m > 0). The range
// noise moves the point along its ray; the height noise moves it along the world's z.
class LidarEmulator {
 public:
  // Throws InputError on bad parameters or a surface whose size differs from the geometry's.
  LidarEmulator(const LidarParams& params, const GridGeometry& geometry, const FloatLayer& surface);

  const LidarParams& params() const { return params_; }
  const HeightMipmap& mipmap() const { return mipmap_; }
  int rayCount() const { return int(directions_.size()); }
  double azimuthRad(int step) const;
  double elevationRad(int channel) const;
  // Unit direction of ray r in the sensor frame.
  const Eigen::Vector3d& rayDirection(int ray) const { return directions_[std::size_t(ray)]; }

  // sensorToWorld (sensor_pose.hpp) with this sensor's mount_xyz_m.
  Eigen::Isometry3d sensorToWorld(const Eigen::Vector3d& vehicle_position, double yaw_rad,
                                  double pitch_rad, double roll_rad) const;

  // One revolution: points in the sensor frame, stamp and pose filled in (the cloud's PCL header
  // too: stamp in microseconds, frame "lidar"). The same rng state gives the same cloud.
  perception::LidarScan scan(const Eigen::Isometry3d& sensor_to_world, double stamp_s,
                             std::mt19937_64& rng) const;

 private:
  // What the sensor reports for a surface at `range` along unit `ray` (sensor frame), after
  // dropout and noise; nullopt when the return is lost or leaves the range window.
  std::optional<Eigen::Vector3d> measure(double range, const Eigen::Vector3d& ray,
                                         const Eigen::Vector3d& world_up,
                                         GaussianDraws& draws) const;

  LidarParams params_;
  HeightMipmap mipmap_;
  std::vector<Eigen::Vector3d> directions_;
};

}  // namespace tp::sim
