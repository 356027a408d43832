#include "vehicle_kinematics.hpp"

#include <algorithm>
#include <cmath>

#include "tp/diagnostics.hpp"
#include "tp/geometry/arc_motion.hpp"

namespace tp::sim {

VehicleKinematics::VehicleKinematics(const Vehicle& vehicle, Limits limits)
    : vehicle_(vehicle), limits_(limits) {
  if (!(vehicle.min_turning_radius_m > 0.0))
    throw InputError("vehicle '" + vehicle.name +
                     "': the simulator needs min_turning_radius_m > 0 m (or an Ackermann "
                     "max_steering_angle_rad)");
  // An Ackermann vehicle cannot turn tighter than R_min. A differential drive can (R_min is the
  // planner's comfort and slip choice); down to R = T/2 it does so with both wheels forward.
  max_curvature_ = vehicle.drive == DriveType::ackermann ? 1.0 / vehicle.min_turning_radius_m
                                                         : 2.0 / vehicle.track_m;
}

double VehicleKinematics::nextCurvature(double current, double wanted, double dt) const {
  wanted = std::clamp(wanted, -max_curvature_, max_curvature_);
  if (vehicle_.drive == DriveType::differential) return wanted;
  // Ackermann: curvature = tan(phi) / L, and phi moves at most steering_rate * dt per step.
  const double L = vehicle_.wheelbase_m;
  const double phi = std::atan(current * L);
  const double step = limits_.steering_rate_radps * dt;
  const double next = std::clamp(std::atan(wanted * L), phi - step, phi + step);
  return std::tan(next) / L;
}

VehicleState VehicleKinematics::step(const VehicleState& s, const DriveCommand& c,
                                     double dt) const {
  const double dv = limits_.acceleration_mps2 * dt;
  VehicleState n = s;
  n.speed_mps = std::clamp(c.speed_mps, s.speed_mps - dv, s.speed_mps + dv);
  n.curvature = nextCurvature(s.curvature, c.curvature, dt);
  // The mean speed over the step keeps the distance exact under constant acceleration.
  const double u = 0.5 * (s.speed_mps + n.speed_mps) * dt;
  n.pose = advanceAlongArc(s.pose, n.curvature, u);
  n.odometer_m += std::abs(u);
  return n;
}

}  // namespace tp::sim
