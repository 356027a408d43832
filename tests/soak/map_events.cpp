#include "map_events.hpp"

#include <cmath>

namespace tp::soak {

namespace {
constexpr int kPlacementTries = 8;
constexpr double kMapMargin_m = 1.0;  // blockers stay this far inside the map
}  // namespace

MapEvents::MapEvents(ChangingWorld& world, EventParams params, std::uint64_t seed,
                     std::vector<Pose2> goals)
    : world_(&world), params_(params), rng_(seed), goals_(std::move(goals)) {}

std::vector<MapChange> MapEvents::next(const Path& committed, std::size_t progress,
                                       const Pose2& vehicle) {
  std::vector<MapChange> changes;
  const std::size_t count = world_->blockers().size();
  if (count >= std::size_t(params_.max_blockers)) {
    changes.push_back(world_->remove(0));
    ++removed_;
  } else if (count > 0 && draw() < params_.remove_probability) {
    changes.push_back(world_->remove(std::min(count - 1, std::size_t(draw() * double(count)))));
    ++removed_;
    return changes;
  }
  Blocker b;
  b.kind = draw() < params_.sand_probability ? Blocker::Kind::sand : Blocker::Kind::post;
  b.radius_m = b.kind == Blocker::Kind::sand ? 0.3 + 0.5 * draw() : 0.1 + 0.2 * draw();
  for (int attempt = 0; attempt < kPlacementTries; ++attempt) {
    const bool placed = placeAhead(committed, progress, b) || placeAnywhere(b);
    if (placed && allowed(b, vehicle)) {
      changes.push_back(world_->add(b));
      ++added_;
      return changes;
    }
  }
  ++skipped_;
  return changes;
}

// On the committed path, between ahead_min_m and ahead_max_m of arc length past the vehicle,
// shifted sideways by up to lateral_m: always across the path's footprint, so it blocks it.
bool MapEvents::placeAhead(const Path& committed, std::size_t progress, Blocker& b) {
  if (progress >= committed.size()) return false;
  const double target = committed[progress].s + params_.ahead_min_m +
                        draw() * (params_.ahead_max_m - params_.ahead_min_m);
  const double side = (2.0 * draw() - 1.0) * params_.lateral_m;
  for (std::size_t i = progress; i < committed.size(); ++i) {
    if (committed[i].s < target) continue;
    const Pose2& q = committed[i].pose;
    b.centre = q.position() + side * Eigen::Vector2d(-std::sin(q.yaw), std::cos(q.yaw));
    return true;
  }
  return false;
}

bool MapEvents::placeAnywhere(Blocker& b) {
  const GridGeometry& g = world_->geometry();
  const Eigen::Vector2d span = g.size() - Eigen::Vector2d::Constant(2.0 * kMapMargin_m);
  const double u = draw();
  const double v = draw();  // drawn in this order: arguments are evaluated in any order
  b.centre = g.origin() + Eigen::Vector2d::Constant(kMapMargin_m) +
             Eigen::Vector2d(u * span.x(), v * span.y());
  return true;
}

bool MapEvents::allowed(const Blocker& b, const Pose2& vehicle) const {
  for (const Pose2& g : goals_)
    if ((b.centre - g.position()).norm() < b.radius_m + params_.goal_clearance_m) return false;
  return (b.centre - vehicle.position()).norm() >= b.radius_m + params_.vehicle_clearance_m;
}

}  // namespace tp::soak
