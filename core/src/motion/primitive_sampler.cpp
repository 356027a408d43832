#include "tp/motion/primitive_sampler.hpp"

#include <cmath>
#include <stdexcept>

#include "tp/geometry/arc_motion.hpp"
#include "tp/motion/angle.hpp"

namespace tp {

namespace {

using motion::kPi;
using motion::kTwoPi;

double sinc(double x) { return std::abs(x) < 1e-8 ? 1.0 - x * x / 6.0 : std::sin(x) / x; }

// Keeps a yaw that moves by less than 2 pi per step inside [-pi, pi) without fmod.
double rewrap(double yaw) {
  if (yaw >= kPi) return yaw - kTwoPi;
  if (yaw < -kPi) return yaw + kTwoPi;
  return yaw;
}

// Appends the samples of one segment after its start (which the caller has emitted). Steps
// use a rotation recurrence for the chord direction, one complex product per sample instead of
// a sin/cos pair; the segment's end is then set from the closed form, so the recurrence's
// rounding never accumulates across segments.
void appendSegment(const PrimitiveSegment& seg, Pose2 start, double s0, double max_step,
                   Path& out) {
  const double len = std::abs(seg.length);
  const int steps = std::max(1, int(std::ceil(len / max_step - 1e-9)));
  const double ds = seg.length / steps;  // signed
  const double dtheta = seg.curvature * ds;
  const double chord = ds * sinc(0.5 * dtheta);
  const double rc = std::cos(dtheta), rs = std::sin(dtheta);
  double ux = std::cos(start.yaw + 0.5 * dtheta), uy = std::sin(start.yaw + 0.5 * dtheta);
  const bool reverse = seg.length < 0;
  double x = start.x, y = start.y;
  for (int k = 1; k < steps; ++k) {
    x += chord * ux;
    y += chord * uy;
    const double nx = ux * rc - uy * rs;
    uy = ux * rs + uy * rc;
    ux = nx;
    out.push_back(
        {{x, y, rewrap(start.yaw + k * dtheta)}, s0 + k * (len / steps), seg.curvature, reverse});
  }
  Pose2 end = advanceAlongArc(start, seg.curvature, seg.length);
  end.yaw = wrapAngle(end.yaw);
  out.push_back({end, s0 + len, seg.curvature, reverse});
}

}  // namespace

void samplePrimitive(const Primitive& primitive, double max_step, Path& out) {
  if (!(max_step > 0.0) || !std::isfinite(max_step))
    throw std::invalid_argument("samplePrimitive: max_step must be finite and > 0");
  out.clear();
  Pose2 start = primitive.start;
  start.yaw = wrapAngle(start.yaw);
  const PrimitiveSegment* first = nullptr;
  for (const auto& seg : primitive.segments)
    if (seg.length != 0.0 && !first) first = &seg;
  out.push_back({start, 0.0, first ? first->curvature : 0.0, first && first->length < 0});
  double s = 0.0;
  for (const auto& seg : primitive.segments) {
    if (seg.length == 0.0) continue;
    // The boundary sample belongs to the segment that starts there.
    out.back().curvature = seg.curvature;
    out.back().reverse = seg.length < 0;
    const Pose2 from = out.back().pose;
    appendSegment(seg, from, s, max_step, out);
    s += std::abs(seg.length);
  }
}

Path samplePrimitive(const Primitive& primitive, double max_step) {
  Path out;
  samplePrimitive(primitive, max_step, out);
  return out;
}

Pose2 primitiveEnd(const Primitive& primitive) {
  Pose2 p = primitive.start;
  for (const auto& seg : primitive.segments) p = advanceAlongArc(p, seg.curvature, seg.length);
  return p;
}

Pose2 primitivePoseAt(const Primitive& primitive, double s) {
  const double total = primitive.length();
  if (!(s >= 0.0 && s <= total * (1.0 + 1e-12) + 1e-12))
    throw std::out_of_range("primitivePoseAt: s = " + std::to_string(s) + " m is outside [0, " +
                            std::to_string(total) + "] m");
  Pose2 p = primitive.start;
  for (const auto& seg : primitive.segments) {
    const double len = std::abs(seg.length);
    if (s <= len) return advanceAlongArc(p, seg.curvature, std::copysign(s, seg.length));
    p = advanceAlongArc(p, seg.curvature, seg.length);
    s -= len;
  }
  return p;
}

}  // namespace tp
