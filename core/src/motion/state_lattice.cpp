#include "tp/motion/state_lattice.hpp"

#include <cmath>
#include <sstream>

#include "tp/diagnostics.hpp"
#include "tp/motion/primitive_sampler.hpp"

namespace tp {

namespace {

// A primitive "ends on" its lattice state when it misses it by no more than this.
constexpr double kEndTolerance = 1e-9;
// Curvature may exceed 1 / R_min by rounding only.
constexpr double kCurvatureSlack = 1e-9;

std::string describePrimitive(const LatticePrimitive& p) {
  std::ostringstream s;
  s << "lattice primitive " << p.id << " (heading " << p.start_heading << " -> " << p.end_heading
    << ", cell step (" << p.dx << ", " << p.dy << "))";
  return s.str();
}

}  // namespace

StateLattice::StateLattice(double resolution_m, HeadingSet headings, double min_turning_radius_m,
                           bool allows_reverse, std::vector<LatticePrimitive> primitives,
                           std::vector<std::string> notes)
    : resolution_(resolution_m),
      headings_(std::move(headings)),
      min_turning_radius_(min_turning_radius_m),
      allows_reverse_(allows_reverse),
      primitives_(std::move(primitives)),
      notes_(std::move(notes)) {
  if (!std::isfinite(resolution_) || resolution_ <= 0.0)
    throw InputError("lattice resolution " + std::to_string(resolution_) +
                     " m is not allowed; it must be > 0 m");
  if (!std::isfinite(min_turning_radius_) || min_turning_radius_ <= 0.0)
    throw InputError("lattice turning radius " + std::to_string(min_turning_radius_) +
                     " m is not allowed; it must be > 0 m");
  if (allows_reverse_ && !headings_.hasOpposites())
    throw InputError("a lattice that reverses needs the opposite of every heading");
  departing_.resize(headings_.size());
  arriving_.resize(headings_.size());
  for (const auto& p : primitives_) {
    check(p);
    departing_[p.start_heading].push_back(&p);
    arriving_[p.end_heading].push_back(&p);
  }
}

void StateLattice::check(const LatticePrimitive& p) const {
  const int n = headings_.size();
  if (p.start_heading < 0 || p.start_heading >= n || p.end_heading < 0 || p.end_heading >= n)
    throw InputError(describePrimitive(p) + ": heading index outside [0, " + std::to_string(n - 1) +
                     "]");
  if (p.motion.segments.empty() || !(p.length() > 0.0))
    throw InputError(describePrimitive(p) + ": has no motion (length 0)");
  for (const auto& seg : p.motion.segments) {
    if (!std::isfinite(seg.length) || !std::isfinite(seg.curvature))
      throw InputError(describePrimitive(p) + ": a segment length or curvature is not finite");
    if (std::abs(seg.curvature) > 1.0 / min_turning_radius_ + kCurvatureSlack)
      throw InputError(describePrimitive(p) + ": turns with radius " +
                       std::to_string(1.0 / std::abs(seg.curvature)) +
                       " m, tighter than the minimum turning radius " +
                       std::to_string(min_turning_radius_) + " m");
    if (seg.length < 0 && !allows_reverse_)
      throw InputError(describePrimitive(p) +
                       ": drives in reverse, which this primitive set does not");
  }
  const Pose2 end = primitiveEnd(p.motion);
  const double ex = p.dx * resolution_, ey = p.dy * resolution_;
  const double miss = std::hypot(end.x - ex, end.y - ey);
  const double yaw_miss = std::abs(wrapAngle(end.yaw - headings_.angle(p.end_heading)));
  const double start_miss =
      std::hypot(p.motion.start.x, p.motion.start.y) +
      std::abs(wrapAngle(p.motion.start.yaw - headings_.angle(p.start_heading)));
  if (miss > kEndTolerance || yaw_miss > kEndTolerance || start_miss > kEndTolerance) {
    std::ostringstream s;
    s << describePrimitive(p) << ": runs from (" << p.motion.start.x << ", " << p.motion.start.y
      << ", " << p.motion.start.yaw << ") to (" << end.x << ", " << end.y << ", " << end.yaw
      << "), not from the origin to the lattice state (" << ex << ", " << ey << ", "
      << headings_.angle(p.end_heading) << "); off by " << std::max(miss, yaw_miss)
      << " (tolerance " << kEndTolerance << " m, rad)";
    throw InputError(s.str());
  }
}

const std::vector<const LatticePrimitive*>& StateLattice::departing(int heading) const {
  return departing_.at(heading);
}

const std::vector<const LatticePrimitive*>& StateLattice::arriving(int heading) const {
  return arriving_.at(heading);
}

void StateLattice::successors(const LatticeState& s, std::vector<LatticeTransition>& out) const {
  out.clear();
  for (const LatticePrimitive* p : departing(s.heading))
    out.push_back({{s.ix + p->dx, s.iy + p->dy, p->end_heading}, p});
}

void StateLattice::predecessors(const LatticeState& s, std::vector<LatticeTransition>& out) const {
  out.clear();
  for (const LatticePrimitive* p : arriving(s.heading))
    out.push_back({{s.ix - p->dx, s.iy - p->dy, p->start_heading}, p});
}

std::vector<LatticeTransition> StateLattice::successors(const LatticeState& s) const {
  std::vector<LatticeTransition> out;
  successors(s, out);
  return out;
}

std::vector<LatticeTransition> StateLattice::predecessors(const LatticeState& s) const {
  std::vector<LatticeTransition> out;
  predecessors(s, out);
  return out;
}

Pose2 StateLattice::pose(const LatticeState& s) const {
  return {s.ix * resolution_, s.iy * resolution_, wrapAngle(headings_.angle(s.heading))};
}

LatticeState StateLattice::nearestState(const Pose2& pose) const {
  return {int(std::lround(pose.x / resolution_)), int(std::lround(pose.y / resolution_)),
          headings_.nearest(pose.yaw)};
}

Primitive StateLattice::motion(const LatticeState& from, const LatticePrimitive& primitive) const {
  Primitive m = primitive.motion;
  m.start = {from.ix * resolution_, from.iy * resolution_, m.start.yaw};
  return m;
}

}  // namespace tp
