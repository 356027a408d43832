#pragma once

#include "tp/geometry/pose.hpp"
#include "tp/vehicle.hpp"

namespace tp::sim {

// What the follower asks of the drive: a signed speed (negative drives backwards) and the
// curvature of the motion (yaw rate = speed * curvature, the convention of advanceAlongArc).
struct DriveCommand {
  double speed_mps = 0.0;
  double curvature = 0.0;
};

struct VehicleState {
  Pose2 pose;
  double speed_mps = 0.0;   // signed
  double curvature = 0.0;   // the curvature actually driven
  double odometer_m = 0.0;  // distance travelled
};

// The plant the simulator drives (SPEC §6): a Jackal's differential drive or an R-Gator's
// Ackermann steering, both kinematic (no slip), integrated exactly along arcs. The commands are
// saturated by the vehicle's physics, as a real drive would: acceleration, the tightest
// curvature (Ackermann 1/R_min, differential drive 2/T) and, for Ackermann, the steering rate.
class VehicleKinematics {
 public:
  struct Limits {
    double acceleration_mps2 = 1.0;
    double steering_rate_radps = 1.0;  // Ackermann only
  };
  VehicleKinematics(const Vehicle& vehicle, Limits limits);

  VehicleState step(const VehicleState& s, const DriveCommand& c, double dt) const;
  double maxCurvature() const { return max_curvature_; }

 private:
  double nextCurvature(double current, double wanted, double dt) const;

  Vehicle vehicle_;
  Limits limits_;
  double max_curvature_;
};

}  // namespace tp::sim
