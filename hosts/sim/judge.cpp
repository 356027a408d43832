#include "judge.hpp"

#include <cmath>
#include <sstream>

#include "rigid_wheel_sinkage.hpp"
#include "tp/cost/vehicle_footprint.hpp"

namespace tp::sim {

const char* toString(Outcome o) {
  switch (o) {
    case Outcome::success:
      return "success";
    case Outcome::collision:
      return "collision";
    case Outcome::attitude:
      return "attitude";
    case Outcome::immobilized:
      return "immobilized";
    case Outcome::timeout:
      return "timeout";
    case Outcome::planner_failed:
      return "planner_failed";
  }
  return "?";
}

const ParamSchema& JudgeParams::schema() {
  const JudgeParams d;
  static const ParamSchema s{
      numberParam("sim_time_factor", d.sim_time_factor, "1", 1.0, 100.0,
                  "timeout when sim time exceeds this times straight-line distance / speed"),
      numberParam("planning_time_limit_s", d.planning_time_limit_s, "s", 0.01, 1e5,
                  "timeout when the planners' total wall time exceeds this"),
  };
  return s;
}

JudgeParams JudgeParams::fromParams(const ParamValues& v) {
  return {v.number("sim_time_factor"), v.number("planning_time_limit_s")};
}

Judge::Judge(const TerrainMap& truth, const Vehicle& vehicle, JudgeParams params)
    : truth_(&truth),
      vehicle_(vehicle),
      params_(params),
      occupancy_(&truth.floatLayer(layers::kOccupancy)),
      k_c_(&truth.floatLayer("true_k_c")),
      k_phi_(&truth.floatLayer("true_k_phi")),
      n_(&truth.floatLayer("true_n")) {}

TerrainContact Judge::contact(const Pose2& pose) const {
  return settle(*truth_, layers::kElevation, vehicle_, pose);
}

double Judge::simTimeLimit(const Pose2& start, const Pose2& goal) const {
  return params_.sim_time_factor * (goal.position() - start.position()).norm() / vehicle_.speed_mps;
}

namespace {
std::string fixed(double v, int digits = 2) {
  std::ostringstream s;
  s.setf(std::ios::fixed);
  s.precision(digits);
  s << v;
  return s.str();
}
}  // namespace

std::optional<Violation> Judge::collision(const Pose2& pose) const {
  const GridGeometry& g = truth_->geometry();
  const double l = vehicle_.footprint_length_m, w = vehicle_.footprint_width_m;
  const double r = 0.5 * std::hypot(l, w);
  const CellRegion box =
      g.regionOf(pose.position() - Eigen::Vector2d(r, r), pose.position() + Eigen::Vector2d(r, r));
  const double half = 0.5 * g.resolution();
  for (int iy = box.iy0; iy < box.iy1; ++iy)
    for (int ix = box.ix0; ix < box.ix1; ++ix) {
      if (!((*occupancy_)(ix, iy) > 0.5)) continue;
      const Eigen::Vector2d c = g.cellCenter({ix, iy});
      if (rectangleOverlapsSquare(pose.x, pose.y, pose.yaw, l, w, c.x(), c.y(), half))
        return Violation{
            Outcome::collision, c,
            "footprint overlaps the obstacle cell at (" + fixed(c.x()) + ", " + fixed(c.y()) + ")"};
    }
  // Off the map counts as a collision with its edge: the world ends there.
  const Eigen::Vector2d lo = g.origin(), hi = g.origin() + g.size();
  if (pose.x - r < lo.x() || pose.y - r < lo.y() || pose.x + r > hi.x() || pose.y + r > hi.y())
    return Violation{Outcome::collision, pose.position(), "the vehicle left the map"};
  return std::nullopt;
}

std::optional<Violation> Judge::attitude(const Pose2& pose, const TerrainContact& c) const {
  if (!c.known)
    return Violation{Outcome::attitude, pose.position(), "a wheel is on unknown terrain"};
  if (std::abs(c.pitch) > vehicle_.pitch_limit_rad)
    return Violation{Outcome::attitude, pose.position(),
                     "pitch " + fixed(c.pitch, 3) + " rad beyond the limit " +
                         fixed(vehicle_.pitch_limit_rad, 3) + " rad"};
  if (std::abs(c.roll) > vehicle_.roll_limit_rad)
    return Violation{Outcome::attitude, pose.position(),
                     "roll " + fixed(c.roll, 3) + " rad beyond the limit " +
                         fixed(vehicle_.roll_limit_rad, 3) + " rad"};
  return std::nullopt;
}

std::optional<Violation> Judge::sinkage(const TerrainContact& c) const {
  const GridGeometry& g = truth_->geometry();
  for (const Eigen::Vector2d& wheel : c.wheels) {
    const auto cell = g.cellAt(wheel);
    if (!cell) continue;  // off the map: the collision check reports it
    const double z =
        rigidWheelSinkage(vehicle_.wheelLoadN(), vehicle_.wheel_radius_m, vehicle_.tyre_width_m,
                          (*k_c_)[*cell], (*k_phi_)[*cell], (*n_)[*cell]);
    const double ratio = z / vehicle_.wheel_radius_m;
    if (!(ratio < vehicle_.sinkage_limit))
      return Violation{Outcome::immobilized, wheel,
                       "sinkage z/R " + fixed(ratio, 3) + " at or beyond the limit " +
                           fixed(vehicle_.sinkage_limit, 3)};
  }
  return std::nullopt;
}

std::optional<Violation> Judge::check(const Pose2& pose) const {
  if (auto v = collision(pose)) return v;
  const TerrainContact c = contact(pose);
  if (auto v = attitude(pose, c)) return v;
  return sinkage(c);
}

}  // namespace tp::sim
