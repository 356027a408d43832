#include "tp/pipeline/driven_trail.hpp"

#include <cmath>
#include <stdexcept>

#include "tp/motion/primitive_sampler.hpp"

namespace tp {

namespace {

Eigen::Vector2d heading(const Pose2& p) { return {std::cos(p.yaw), std::sin(p.yaw)}; }

// The arc tangent to `from` through `to`: x = sin(ks)/k, y = (1 - cos(ks))/k in `from`'s
// frame, so k = 2y / (x^2 + y^2) and ks = atan2(kx, 1 - ky). Negative length: `to` is behind.
PrimitiveSegment arcThrough(const Pose2& from, const Eigen::Vector2d& to) {
  const Eigen::Vector2d c = to - from.position(), h = heading(from);
  const double x = c.dot(h), y = h.x() * c.y() - h.y() * c.x();
  const double k = 2.0 * y / c.squaredNorm();
  const double length = std::abs(k) < 1e-9 ? x : std::atan2(k * x, 1.0 - k * y) / k;
  return {k > 0 ? 'L' : k < 0 ? 'R' : 'S', k, length};
}

}  // namespace

DrivenTrail::DrivenTrail(double length_m, double spacing_m)
    : length_m_(length_m), spacing_m_(spacing_m) {
  if (!(length_m >= 0) || !(spacing_m > 0))
    throw std::invalid_argument("DrivenTrail: length >= 0 and spacing > 0 (m)");
}

void DrivenTrail::observe(const Pose2& vehicle) {
  const bool forward = last_ && (vehicle.position() - last_->position()).dot(heading(*last_)) > 0.0;
  last_ = vehicle;
  if (!knots_.empty() && !forward) return;
  if (knots_.empty()) {
    knots_.push_back({vehicle, 0.0});
    return;
  }
  const double step = (vehicle.position() - knots_.back().pose.position()).norm();
  if (step < spacing_m_) return;
  knots_.push_back({vehicle, knots_.back().s + step});
  while (knots_.size() > 2 && knots_.back().s - knots_[1].s >= length_m_) knots_.pop_front();
}

void DrivenTrail::clear() {
  knots_.clear();
  last_.reset();
}

double DrivenTrail::length() const {
  return knots_.empty() ? 0.0 : knots_.back().s - knots_.front().s;
}

std::optional<Primitive> DrivenTrail::backtrack(const Pose2& vehicle, double distance_m) const {
  Primitive motion;
  motion.start = vehicle;
  motion.word = "backtrack";
  Pose2 at = vehicle;
  double driven = 0.0;
  for (auto k = knots_.rbegin(); k != knots_.rend() && driven < distance_m; ++k) {
    const PrimitiveSegment arc = arcThrough(at, k->pose.position());
    if (!(arc.length < -1e-6)) continue;  // the knot is not behind: the vehicle is on it
    motion.segments.push_back(arc);
    at = primitiveEnd({at, "", {arc}, 0.0});
    driven -= arc.length;
  }
  if (driven < 0.5 * distance_m) return std::nullopt;
  return motion;
}

void DrivenTrail::cutBackTo(const Primitive& motion) {
  if (knots_.empty()) return;
  // The motion ends on a knot (within rounding): keep the trail up to it.
  const Eigen::Vector2d end = primitiveEnd(motion).position();
  auto reached = knots_.begin();
  for (auto k = knots_.begin(); k != knots_.end(); ++k)
    if ((k->pose.position() - end).norm() < (reached->pose.position() - end).norm()) reached = k;
  knots_.erase(reached + 1, knots_.end());
  last_.reset();
}

}  // namespace tp
