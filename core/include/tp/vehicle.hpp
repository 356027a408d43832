#pragma once

#include <string>

#include "tp/params/param_schema.hpp"
#include "tp/params/param_values.hpp"

namespace tp {

enum class DriveType { differential, ackermann };

// A vehicle as the cost model, the primitives and the judge see it (SPEC §3). SI units.
struct Vehicle {
  std::string name;
  DriveType drive = DriveType::differential;
  double mass_kg = 0;
  int wheels = 4;
  double wheel_radius_m = 0;
  double tyre_width_m = 0;
  double wheelbase_m = 0;
  double track_m = 0;
  double footprint_length_m = 0;
  double footprint_width_m = 0;
  double min_turning_radius_m = 0;
  double max_steering_angle_rad = 0;  // Ackermann only; 0 = not given
  double speed_mps = 0;
  double pitch_limit_rad = 0;
  double roll_limit_rad = 0;
  double sinkage_limit = 0;  // max z/R before immobilisation

  double wheelLoadN() const;  // m g / N

  // The schema of the `vehicle:` section (units and ranges for validation and docs).
  static const ParamSchema& schema();
  // Builds a vehicle from validated values; throws InputError on cross-field inconsistencies
  // (e.g. an Ackermann vehicle whose R_min disagrees with L / tan(phi_max)).
  static Vehicle fromParams(const ParamValues& values);
};

}  // namespace tp
