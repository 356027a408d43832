#include "tp/ompl/primitive_state_space.hpp"

#include <limits>
#include <stdexcept>
#include <tuple>

#include "tp/motion/primitive_sampler.hpp"
#include "tp/ompl/primitive_reversal.hpp"

namespace tp::ompl_bridge {

namespace ob = ompl::base;

namespace {

// OMPL's motion validators interpolate the same motion many times in a row; one primitive per
// thread is remembered so that they do not steer again for every state.
struct LastMotion {
  const PrimitiveStateSpace* space = nullptr;
  Pose2 from, to;
  Primitive primitive;
};
thread_local LastMotion last_motion;

bool samePose(const Pose2& a, const Pose2& b) { return a.x == b.x && a.y == b.y && a.yaw == b.yaw; }

bool lexicographicallyBefore(const Pose2& a, const Pose2& b) {
  return std::tie(a.x, a.y, a.yaw) < std::tie(b.x, b.y, b.yaw);
}

}  // namespace

PrimitiveStateSpace::PrimitiveStateSpace(std::shared_ptr<const PrimitiveSet> primitives)
    : primitives_(std::move(primitives)) {
  if (!primitives_) throw std::invalid_argument("PrimitiveStateSpace: no primitive set");
  setName("TerrainPlannerPrimitives" + getName());
}

Pose2 PrimitiveStateSpace::pose(const ob::State* state) {
  const auto* s = state->as<StateType>();
  return {s->getX(), s->getY(), s->getYaw()};
}

void PrimitiveStateSpace::setPose(ob::State* state, const Pose2& pose) {
  auto* s = state->as<StateType>();
  s->setXY(pose.x, pose.y);
  s->setYaw(wrapAngle(pose.yaw));
}

// A set that reverses is steered from the lexicographically smaller pose only: the path back
// is the same path driven the other way, so distance and interpolation come out bit-for-bit
// symmetric.
bool PrimitiveStateSpace::steersCanonically(const Pose2& a, const Pose2& b) const {
  return !primitives_->allowsReverse() || !lexicographicallyBefore(b, a);
}

double PrimitiveStateSpace::distance(const ob::State* a, const ob::State* b) const {
  const Pose2 pa = pose(a), pb = pose(b);
  return steersCanonically(pa, pb) ? primitives_->distance(pa, pb) : primitives_->distance(pb, pa);
}

Primitive PrimitiveStateSpace::primitive(const ob::State* from, const ob::State* to) const {
  const Pose2 a = pose(from), b = pose(to);
  if (last_motion.space != this || !samePose(last_motion.from, a) || !samePose(last_motion.to, b)) {
    const bool forward = steersCanonically(a, b);
    auto p = forward ? primitives_->steer(a, b) : primitives_->steer(b, a);
    if (!p) throw std::runtime_error("PrimitiveStateSpace: the primitive set cannot steer here");
    last_motion = {this, a, b, std::move(*p)};
  }
  return last_motion.primitive;
}

Primitive PrimitiveStateSpace::drivenPrimitive(const ob::State* from, const ob::State* to) const {
  Primitive p = primitive(from, to);
  if (!steersCanonically(pose(from), pose(to))) p = reversedPrimitive(p);
  p.start = pose(from);
  return p;
}

void PrimitiveStateSpace::interpolate(const ob::State* from, const ob::State* to, double t,
                                      ob::State* state) const {
  if (t <= 0.0) return copyState(state, from);
  if (t >= 1.0) return copyState(state, to);
  const Pose2 a = pose(from), b = pose(to);
  const bool forward = steersCanonically(a, b);
  primitive(from, to);  // fills last_motion
  const Primitive& p = last_motion.primitive;
  const double length = p.length();
  setPose(state, primitivePoseAt(p, (forward ? t : 1.0 - t) * length));
}

bool PrimitiveStateSpace::hasSymmetricDistance() const { return primitives_->allowsReverse(); }

bool PrimitiveStateSpace::hasSymmetricInterpolate() const { return primitives_->allowsReverse(); }

bool PrimitiveStateSpace::isMetricSpace() const { return primitives_->allowsReverse(); }

void PrimitiveStateSpace::sanityChecks() const {
  int flags =
      ~(STATESPACE_INTERPOLATION | STATESPACE_TRIANGLE_INEQUALITY | STATESPACE_DISTANCE_BOUND);
  if (!hasSymmetricDistance()) flags &= ~STATESPACE_DISTANCE_SYMMETRIC;
  StateSpace::sanityChecks(std::numeric_limits<double>::epsilon(),
                           std::numeric_limits<float>::epsilon(), flags);
}

}  // namespace tp::ompl_bridge
