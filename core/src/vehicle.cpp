#include "tp/vehicle.hpp"

#include <cmath>

#include "tp/diagnostics.hpp"

namespace tp {

double Vehicle::wheelLoadN() const { return mass_kg * 9.80665 / wheels; }

const ParamSchema& Vehicle::schema() {
  static const ParamSchema s{
      stringParam("name", std::nullopt, "vehicle name, used in outputs"),
      stringParam("drive", std::nullopt, "drive type", {"differential", "ackermann"}),
      numberParam("mass_kg", std::nullopt, "kg", 0.1, 1.0e5, "total mass m"),
      integerParam("wheels", std::nullopt, 1, 16, "number of wheels N sharing the load"),
      numberParam("wheel_radius_m", std::nullopt, "m", 0.01, 5.0, "wheel radius R"),
      numberParam("tyre_width_m", std::nullopt, "m", 0.005, 3.0, "tyre width b"),
      numberParam("wheelbase_m", std::nullopt, "m", 0.01, 20.0, "wheelbase L (front to rear axle)"),
      numberParam("track_m", std::nullopt, "m", 0.01, 20.0, "track T (left to right contact)"),
      numberParam("footprint_length_m", std::nullopt, "m", 0.01, 30.0, "body footprint length"),
      numberParam("footprint_width_m", std::nullopt, "m", 0.01, 30.0, "body footprint width"),
      numberParam("min_turning_radius_m", 0.0, "m", 0.0, 100.0,
                  "minimum turning radius R_min; 0 = derived as L / tan(phi_max) (Ackermann)"),
      numberParam("max_steering_angle_rad", 0.0, "rad", 0.0, 1.4,
                  "maximum steering angle phi_max (Ackermann); 0 = not given"),
      numberParam("speed_mps", std::nullopt, "m/s", 0.01, 50.0, "nominal driving speed"),
      numberParam("pitch_limit_rad", std::nullopt, "rad", 0.01, 1.5, "judge's pitch limit"),
      numberParam("roll_limit_rad", std::nullopt, "rad", 0.01, 1.5, "judge's roll limit"),
      numberParam("sinkage_limit", std::nullopt, "1", 0.01, 1.0,
                  "max sinkage ratio z/R before immobilisation"),
  };
  return s;
}

namespace {

void resolveTurningRadius(Vehicle& v, const ParamValues& p) {
  const double given = v.min_turning_radius_m;
  if (v.max_steering_angle_rad > 0.0) {
    const double derived = v.wheelbase_m / std::tan(v.max_steering_angle_rad);
    if (given == 0.0) {
      v.min_turning_radius_m = derived;
    } else if (std::abs(given - derived) > 0.01 * derived) {
      throw InputError(p.where("min_turning_radius_m").str() + ": min_turning_radius_m " +
                       std::to_string(given) + " m disagrees with wheelbase_m / tan(" +
                       "max_steering_angle_rad) = " + std::to_string(derived) +
                       " m by more than 1%; give one of them");
    }
  }
  if (v.min_turning_radius_m <= 0.0)
    throw InputError("vehicle '" + v.name + "': min_turning_radius_m must be > 0 m (or give " +
                     "max_steering_angle_rad for an Ackermann vehicle)");
}

}  // namespace

Vehicle Vehicle::fromParams(const ParamValues& p) {
  Vehicle v;
  v.name = p.string("name");
  v.drive = p.string("drive") == "ackermann" ? DriveType::ackermann : DriveType::differential;
  v.mass_kg = p.number("mass_kg");
  v.wheels = int(p.integer("wheels"));
  v.wheel_radius_m = p.number("wheel_radius_m");
  v.tyre_width_m = p.number("tyre_width_m");
  v.wheelbase_m = p.number("wheelbase_m");
  v.track_m = p.number("track_m");
  v.footprint_length_m = p.number("footprint_length_m");
  v.footprint_width_m = p.number("footprint_width_m");
  v.min_turning_radius_m = p.number("min_turning_radius_m");
  v.max_steering_angle_rad = p.number("max_steering_angle_rad");
  v.speed_mps = p.number("speed_mps");
  v.pitch_limit_rad = p.number("pitch_limit_rad");
  v.roll_limit_rad = p.number("roll_limit_rad");
  v.sinkage_limit = p.number("sinkage_limit");
  if (v.drive == DriveType::ackermann && v.max_steering_angle_rad == 0.0 &&
      v.min_turning_radius_m == 0.0)
    throw InputError("vehicle '" + v.name +
                     "': an Ackermann vehicle needs max_steering_angle_rad " +
                     "or min_turning_radius_m");
  resolveTurningRadius(v, p);
  return v;
}

}  // namespace tp
