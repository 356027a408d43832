#include "path_follower.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace tp::sim {

const ParamSchema& FollowerParams::schema() {
  const FollowerParams d;
  static const ParamSchema s{
      numberParam("lookahead_m", d.lookahead_m, "m", 0.05, 20.0,
                  "distance over which a lateral error settles (critically damped)"),
      numberParam("speed_mps", d.speed_mps, "m/s", 0.0, 50.0,
                  "cruise speed; 0 = the vehicle's nominal speed"),
      numberParam("goal_tolerance_m", d.goal_tolerance_m, "m", 0.01, 10.0,
                  "arrived when this close to the end of the path"),
      numberParam("acceleration_mps2", d.acceleration_mps2, "m/s^2", 0.01, 20.0,
                  "acceleration and braking limit of the drive"),
      numberParam("steering_rate_radps", d.steering_rate_radps, "rad/s", 0.01, 20.0,
                  "steering-angle rate limit (Ackermann)"),
      numberParam("search_window_m", d.search_window_m, "m", 0.1, 100.0,
                  "how far ahead along the path the nearest point is searched"),
  };
  return s;
}

FollowerParams FollowerParams::fromParams(const ParamValues& v) {
  FollowerParams p;
  p.lookahead_m = v.number("lookahead_m");
  p.speed_mps = v.number("speed_mps");
  p.goal_tolerance_m = v.number("goal_tolerance_m");
  p.acceleration_mps2 = v.number("acceleration_mps2");
  p.steering_rate_radps = v.number("steering_rate_radps");
  p.search_window_m = v.number("search_window_m");
  return p;
}

PathFollower::PathFollower(FollowerParams params, double nominal_speed_mps)
    : params_(params), speed_(params.speed_mps > 0.0 ? params.speed_mps : nominal_speed_mps) {}

namespace {

// The first sample after `from` where the direction of travel changes (a cusp), or the last.
std::size_t stretchEnd(const Path& path, std::size_t from) {
  std::size_t i = from + 1;
  while (i + 1 < path.size() && path[i + 1].reverse == path[from + 1].reverse) ++i;
  return std::min(i, path.size() - 1);
}

}  // namespace

FollowState PathFollower::locate(const Path& path, const Pose2& pose) const {
  FollowState best;
  const std::size_t hint = std::min(segment_, path.size() - 2);
  best.segment = hint;
  const std::size_t end = stretchEnd(path, hint);
  double best_d2 = std::numeric_limits<double>::infinity();
  const Eigen::Vector2d p = pose.position();
  for (std::size_t i = hint; i < end; ++i) {
    if (path[i].s - path[hint].s > params_.search_window_m) break;
    const Eigen::Vector2d a = path[i].pose.position(), b = path[i + 1].pose.position();
    const Eigen::Vector2d ab = b - a;
    const double len2 = ab.squaredNorm();
    const double t = len2 > 0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
    const double d2 = (a + t * ab - p).squaredNorm();
    if (d2 >= best_d2) continue;
    best_d2 = d2;
    best.segment = i;
    best.s = path[i].s + t * (path[i + 1].s - path[i].s);
    const double yaw = path[i].pose.yaw + t * wrapAngle(path[i + 1].pose.yaw - path[i].pose.yaw);
    const Eigen::Vector2d normal(-std::sin(yaw), std::cos(yaw));
    best.cross_track_m = normal.dot(p - (a + t * ab));
    best.heading_error = wrapAngle(pose.yaw - yaw);
  }
  return best;
}

double PathFollower::speedLimit(double distance_to_end) const {
  // Brake so as to stop at the end of the stretch: v^2 = 2 a d.
  const double d = std::max(0.0, distance_to_end);
  return std::min(speed_, std::sqrt(2.0 * params_.acceleration_mps2 * d));
}

DriveCommand PathFollower::command(const Path& path, const VehicleState& v, FollowState* state) {
  FollowState at;
  DriveCommand c;
  if (path.size() < 2) {
    at.arrived = true;
    if (state) *state = at;
    return c;
  }
  at = locate(path, v.pose);
  std::size_t end = stretchEnd(path, at.segment);
  double to_end = path[end].s - at.s;
  bool last_stretch = end + 1 == path.size();
  constexpr double kOnCusp = 0.02;  // m
  if (!last_stretch && to_end < kOnCusp && std::abs(v.speed_mps) < 1e-3) {
    segment_ = end;  // at rest on the cusp: take the next stretch
    at = locate(path, v.pose);
    end = stretchEnd(path, at.segment);
    to_end = path[end].s - at.s;
    last_stretch = end + 1 == path.size();
  }
  segment_ = at.segment;
  if (to_end < params_.goal_tolerance_m && last_stretch &&
      (v.pose.position() - path.back().pose.position()).norm() < params_.goal_tolerance_m) {
    at.arrived = true;
    if (state) *state = at;
    return c;  // stop
  }
  const double sigma = path[at.segment + 1].reverse ? -1.0 : 1.0;
  const double l = params_.lookahead_m;
  const double k_e = 1.0 / (l * l), k_theta = 2.0 / l;
  c.curvature = path[at.segment + 1].curvature - k_e * at.cross_track_m -
                k_theta * sigma * std::sin(at.heading_error);
  // A cusp is passed at rest; the small floor keeps the vehicle creeping onto it.
  const bool at_cusp = !last_stretch && to_end < kOnCusp;
  c.speed_mps = at_cusp ? 0.0 : sigma * std::max(speedLimit(to_end), last_stretch ? 0.0 : 0.05);
  if (state) *state = at;
  return c;
}

}  // namespace tp::sim
