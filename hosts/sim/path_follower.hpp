#pragma once

#include <cstddef>

#include "tp/geometry/pose.hpp"
#include "tp/params/param_schema.hpp"
#include "tp/params/param_values.hpp"
#include "vehicle_kinematics.hpp"

namespace tp::sim {

// The `follower:` section: one path follower executes every planner's path (SPEC §5).
struct FollowerParams {
  double lookahead_m = 0.5;          // settling distance of the lateral error
  double speed_mps = 0.0;            // 0: the vehicle's nominal speed
  double goal_tolerance_m = 0.25;    // arrived when this close to the path's end
  double acceleration_mps2 = 1.0;    // the drive's limit; also how early it slows for an end
  double steering_rate_radps = 1.0;  // Ackermann steering-angle rate limit
  double search_window_m = 2.0;      // how far along the path the nearest point is looked for

  static const ParamSchema& schema();
  static FollowerParams fromParams(const ParamValues& v);
};

// Where the vehicle is with respect to the path it follows.
struct FollowState {
  std::size_t segment = 0;   // the path segment [segment, segment + 1] nearest the vehicle
  double s = 0.0;            // arc length of the nearest point
  double cross_track_m = 0;  // signed lateral error, + when the vehicle is left of the path
  double heading_error = 0;  // vehicle yaw - path yaw at the nearest point
  bool arrived = false;
};

// A kinematic tracking law that is pure pursuit's equivalent with the path's own curvature fed
// forward: kappa = kappa_path - k_e e_y - k_theta sigma sin(e_theta), with k_e = 1/l^2 and
// k_theta = 2/l, so the lateral error settles critically damped over the lookahead distance l
// along the ground, whatever the speed. Plain pure pursuit cuts the corners of R_min arcs, and
// the judge counts every centimetre near an obstacle. Reverse stretches (Reeds–Shepp) are driven
// backwards (sigma = -1); the vehicle stops at a cusp before it changes direction.
class PathFollower {
 public:
  PathFollower(FollowerParams params, double nominal_speed_mps);

  // A new path to follow: `hint` is a sample at or behind the vehicle (the follower only looks
  // ahead of it, so a path that crosses itself is followed in order).
  void reset(std::size_t hint) { segment_ = hint; }
  DriveCommand command(const Path& path, const VehicleState& vehicle, FollowState* state = nullptr);

 private:
  FollowState locate(const Path& path, const Pose2& pose) const;
  double speedLimit(double distance_to_end) const;

  FollowerParams params_;
  double speed_;
  std::size_t segment_ = 0;
};

}  // namespace tp::sim
