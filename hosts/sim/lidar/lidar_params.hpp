#pragma once

#include <Eigen/Core>

#include "tp/params/param_schema.hpp"
#include "tp/params/param_values.hpp"

namespace tp::sim {

// The `lidar:` config section (SPEC §6; defaults: a 16-channel spinning LiDAR cut to 270°).
// Angles are in degrees because that is how LiDAR data sheets state them; the emulator converts.
struct LidarParams {
  int channels = 16;
  // Elevation of the lowest and highest channel; channels are spaced evenly between them (one
  // channel sits at the middle).
  double vertical_fov_min_deg = -15;
  double vertical_fov_max_deg = 15;
  // Centred on the sensor's +x; split into horizontal_fov_deg / horizontal_resolution_deg steps,
  // which must be a whole number.
  double horizontal_fov_deg = 270;
  double horizontal_resolution_deg = 0.25;
  double min_range_m = 0.5;  // nearer surfaces block the ray but give no point
  double max_range_m = 30;
  double rate_hz = 10;                // revolutions per second; the simulator schedules the scans
  double range_noise_sd_m = 0.01;     // Gaussian, along the ray
  double height_noise_sd_m = 0;       // Gaussian, on the world z of each point (robustness sweep)
  double dropout_probability = 0.01;  // per return
  Eigen::Vector3d mount_xyz_m{0.0, 0.0, 0.35};  // sensor position in the vehicle body frame

  static const ParamSchema& schema();
  // Throws InputError as validate() does, pointing at the YAML location.
  static LidarParams fromParams(const ParamValues& values);
  // Throws InputError naming the first bad parameter with its allowed range and unit, including
  // the cross-field rules (min_range_m < max_range_m, the vertical FOV ordered, a whole number of
  // azimuth steps).
  void validate() const;

  int azimuthSteps() const;  // horizontal_fov_deg / horizontal_resolution_deg
  int rayCount() const { return channels * azimuthSteps(); }
  double period_s() const { return 1.0 / rate_hz; }
};

}  // namespace tp::sim
