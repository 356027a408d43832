#include "tp/motion/dubins_solver.hpp"

#include "tp/motion/same_state.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <string>

#include "tp/diagnostics.hpp"
#include "tp/motion/angle.hpp"

namespace tp {

namespace {

using motion::kPi;
using motion::kSameState;
using motion::kTwoPi;
using motion::mod2Pi;
using motion::sameState;

// Two circles closer than this (in radii) count as touching: an inner tangent of length 0.
constexpr double kTangentSlack = 1e-10;

struct Vec {
  double x, y;
};
double cross(Vec a, Vec b) { return a.x * b.y - a.y * b.x; }
double dot(Vec a, Vec b) { return a.x * b.x + a.y * b.y; }

// The counter-clockwise turn in [0, 2 pi) that takes direction a onto direction b.
double ccwAngle(Vec a, Vec b) { return mod2Pi(std::atan2(cross(a, b), dot(a, b))); }

// The problem in Dubins' normal form, unit radius: start at the origin with heading alpha, goal
// at (d, 0) with heading beta. Only the unit heading vectors are kept; turn_left is the
// counter-clockwise turn from alpha to beta and turn_right the clockwise one, both in [0, 2 pi).
struct NormalForm {
  double d;
  double ca, sa, cb, sb;
  double turn_left, turn_right;

  Vec ea() const { return {ca, sa}; }
  Vec eb() const { return {cb, sb}; }
};

NormalForm normalForm(const Pose2& from, const Pose2& to, double radius) {
  const double dx = to.x - from.x, dy = to.y - from.y;
  const double dist = std::sqrt(dx * dx + dy * dy);
  // Coincident positions have no direction; 0 (the +x axis) is as good as any.
  const double ux = dist > 0 ? dx / dist : 1.0, uy = dist > 0 ? dy / dist : 0.0;
  const double s1 = std::sin(from.yaw), c1 = std::cos(from.yaw);
  const double s2 = std::sin(to.yaw), c2 = std::cos(to.yaw);
  return {dist / radius,     c1 * ux + s1 * uy,         s1 * ux - c1 * uy,        c2 * ux + s2 * uy,
          s2 * ux - c2 * uy, mod2Pi(to.yaw - from.yaw), mod2Pi(from.yaw - to.yaw)};
}

// Total arc angle of a path that turns left at both ends and drives its straight (length p)
// in direction w: the two arcs add up to `turn` (the left turn from ea to eb) when w lies on
// that sweep and to turn + 2 pi otherwise. Two cross products decide it; only where w is
// within rounding of ea or eb, so that the test could flip, it falls back to atan2.
double leftLeftTurn(Vec ea, Vec eb, double turn, Vec w, double p) {
  if (p < 1e-12) return turn;  // both circles coincide: one arc
  const double c1 = cross(ea, w), c2 = cross(w, eb), tol = 1e-9 * p;
  if (std::abs(c1) > tol && std::abs(c2) > tol) {
    const bool inside = turn <= kPi ? (c1 > 0) & (c2 > 0) : (c1 > 0) | (c2 > 0);
    return inside ? turn : turn + kTwoPi;
  }
  const double t = ccwAngle(ea, w);
  return t + mod2Pi(turn - t);
}

Vec mirror(Vec v) { return {v.x, -v.y}; }

// Centre-to-centre vectors of the start and goal circles (unit radius) for each pair of turn
// directions; a straight's direction follows from them.
Vec centresLL(const NormalForm& n) { return {n.d + n.sa - n.sb, n.cb - n.ca}; }
Vec centresRR(const NormalForm& n) { return {n.d - n.sa + n.sb, n.ca - n.cb}; }
Vec centresLR(const NormalForm& n) { return {n.d + n.sa + n.sb, -n.ca - n.cb}; }
Vec centresRL(const NormalForm& n) { return {n.d - n.sa - n.sb, n.ca + n.cb}; }

double lengthLSL(const NormalForm& n) {
  const Vec w = centresLL(n);
  const double p = std::sqrt(dot(w, w));
  return p + leftLeftTurn(n.ea(), n.eb(), n.turn_left, w, p);
}

double lengthRSR(const NormalForm& n) {
  const Vec w = centresRR(n);  // a right-right path is a left-left one in the mirrored frame
  const double p = std::sqrt(dot(w, w));
  return p + leftLeftTurn(mirror(n.ea()), mirror(n.eb()), n.turn_right, mirror(w), p);
}

// Length of the inner tangent between two circles whose centres are `c` apart, or -1 when
// they overlap (no such path).
double innerTangent(Vec c) {
  const double p2 = dot(c, c) - 4.0;
  if (p2 < -kTangentSlack) return -1.0;
  return std::sqrt(std::max(p2, 0.0));
}

// Direction of the straight of LSR (sign +1) or RSL (-1): the centre vector turned by
// atan2(2, p) towards the goal circle, done as a complex product instead of two atan2.
Vec innerDirection(Vec c, double p, double sign) {
  return {c.x * p - sign * 2.0 * c.y, sign * 2.0 * c.x + c.y * p};
}

DubinsPath pathLSR(const NormalForm& n, double p) {
  const Vec w = innerDirection(centresLR(n), p, +1.0);
  const double t = ccwAngle(n.ea(), w);
  return {DubinsWord::LSR, {t, p, mod2Pi(t - n.turn_left)}};
}

DubinsPath pathRSL(const NormalForm& n, double p) {
  const Vec w = innerDirection(centresRL(n), p, -1.0);
  const double t = ccwAngle(w, n.ea());
  return {DubinsWord::RSL, {t, p, mod2Pi(t + n.turn_left)}};
}

// cos of the angle at the middle circle of a CCC path whose outer centres are `c` apart, or
// NaN when they are more than 4 radii apart.
double middleCosine(Vec c) {
  const double k = 1.0 - dot(c, c) / 8.0;
  return k >= -1.0 && k <= 1.0 ? k : NAN;
}

// The middle arc of an optimal CCC path exceeds pi (Dubins 1957), hence 2 pi - acos.
double middleArc(double cosine) { return kTwoPi - std::acos(cosine); }

DubinsPath pathLRL(const NormalForm& n, double p) {
  const double t = mod2Pi(ccwAngle(n.ea(), centresLL(n)) + 0.5 * p);
  return {DubinsWord::LRL, {t, p, mod2Pi(n.turn_left - t + p)}};
}

DubinsPath pathRLR(const NormalForm& n, double p) {
  const double t = mod2Pi(ccwAngle(centresRR(n), n.ea()) + 0.5 * p);
  return {DubinsWord::RLR, {t, p, mod2Pi(p - t - n.turn_left)}};
}

// Segment angles of a same-side word from its known total: t from atan2, q the rest.
DubinsPath sameSidePath(DubinsWord word, Vec ea, Vec w, double total) {
  const double p = std::sqrt(dot(w, w));
  const double turn = total - p;
  if (p < 1e-12) return {word, {0.0, 0.0, turn}};
  const double t = std::min(ccwAngle(ea, w), turn);
  return {word, {t, p, std::max(turn - t, 0.0)}};
}

// atan2 within 1.5e-3 rad, for bounds only: atan(m) ~ pi/4 m - m (m - 1)(0.2447 + 0.0663 m)
// on [0, 1] (Rajan et al. 2006) plus octant symmetry. Short dependency chains and no branches
// (the signs are random, and a mispredicted branch costs more than the arithmetic), so it
// takes a fraction of std::atan2's latency.
double roughAtan2(double y, double x) {
  const double ax = std::abs(x), ay = std::abs(y);
  const double hi = std::max(ax, ay), lo = std::min(ax, ay);
  const double m = hi > 0 ? lo / hi : 0.0;
  double r = 0.25 * kPi * m - m * (m - 1.0) * (0.2447 + 0.0663 * m);
  r += double(ay > ax) * (0.5 * kPi - 2.0 * r);
  r += double(x < 0) * (kPi - 2.0 * r);
  return std::copysign(r, y);
}

// A lower bound on an arc angle known to within kRough, safe across the 0 / 2 pi seam.
constexpr double kRough = 3e-3;
double arcLowerBound(double rough) {
  return rough < kRough || rough > kTwoPi - kRough ? 0.0 : rough - kRough;
}

// Lower bounds of LSR and RSL from rough arc angles; the exact words need two atan2 less.
double lowerBoundLSR(const NormalForm& n, double p) {
  const Vec w = innerDirection(centresLR(n), p, +1.0);
  const double t = mod2Pi(roughAtan2(cross(n.ea(), w), dot(n.ea(), w)), 0.0);
  return p + arcLowerBound(t) + arcLowerBound(mod2Pi(t - n.turn_left, 0.0));
}

double lowerBoundRSL(const NormalForm& n, double p) {
  const Vec w = innerDirection(centresRL(n), p, -1.0);
  const double t = mod2Pi(roughAtan2(cross(w, n.ea()), dot(w, n.ea())), 0.0);
  return p + arcLowerBound(t) + arcLowerBound(mod2Pi(t + n.turn_left, 0.0));
}

// Which word is shortest. LSL and RSR cost a square root each (their arcs add up to a known
// turn). The other words get lower bounds first: the heading change bounds the arcs of LSR and
// RSL, a rough atan2 tightens that, and a CCC word's middle arc alone exceeds pi. Then the
// candidates whose bound can still win are solved exactly, most promising first, so that
// usually only the winner pays for atan2. A later word must be strictly shorter, and the order
// depends only on the input, so the answer is deterministic.
struct Choice {
  double length;
  DubinsPath path;  // exact for every word but LSL and RSR, which build() completes
};

struct Candidate {
  DubinsWord word;
  double bound;
  double middle;  // the straight (LSR, RSL) or the middle arc (CCC), in radii
};

DubinsPath solveExactly(const NormalForm& n, const Candidate& c) {
  switch (c.word) {
    case DubinsWord::RSL:
      return pathRSL(n, c.middle);
    case DubinsWord::LSR:
      return pathLSR(n, c.middle);
    case DubinsWord::RLR:
      return pathRLR(n, c.middle);
    default:
      return pathLRL(n, c.middle);
  }
}

Choice choose(const NormalForm& n) {
  Choice best{lengthLSL(n), {DubinsWord::LSL, {}}};
  if (const double l = lengthRSR(n); l < best.length) best = {l, {DubinsWord::RSR, {}}};
  Candidate candidates[4];
  int count = 0;
  const double min_turn = std::min(n.turn_left, n.turn_right);
  if (const double p = innerTangent(centresRL(n)); p >= 0 && p + min_turn < best.length)
    candidates[count++] = {DubinsWord::RSL, lowerBoundRSL(n, p), p};
  if (const double p = innerTangent(centresLR(n)); p >= 0 && p + min_turn < best.length)
    candidates[count++] = {DubinsWord::LSR, lowerBoundLSR(n, p), p};
  if (kPi < best.length) {
    // The outer arcs of a CCC word differ from its middle arc p by the heading change
    // (t - p + q = -turn_left for RLR and +turn_left for LRL, mod 2 pi).
    auto ccc = [&](DubinsWord word, double k, double signed_turn) {
      if (std::isnan(k)) return;
      const double p = middleArc(k);
      const double excess = mod2Pi(signed_turn + p, 0.0);
      candidates[count++] = {word, p + std::min(excess, kTwoPi - excess), p};
    };
    ccc(DubinsWord::RLR, middleCosine(centresRR(n)), -n.turn_left);
    ccc(DubinsWord::LRL, middleCosine(centresLL(n)), n.turn_left);
  }
  for (int i = 1; i < count; ++i)  // insertion sort: at most four
    for (int j = i; j > 0 && candidates[j].bound < candidates[j - 1].bound; --j)
      std::swap(candidates[j], candidates[j - 1]);
  for (int i = 0; i < count && candidates[i].bound < best.length; ++i) {
    const DubinsPath path = solveExactly(n, candidates[i]);
    if (const double l = path.length(); l < best.length) best = {l, path};
  }
  return best;
}

DubinsPath build(const NormalForm& n, const Choice& c) {
  if (c.path.word == DubinsWord::LSL)
    return sameSidePath(DubinsWord::LSL, n.ea(), centresLL(n), c.length);
  if (c.path.word == DubinsWord::RSR)  // mirrored, like its length
    return sameSidePath(DubinsWord::RSR, mirror(n.ea()), mirror(centresRR(n)), c.length);
  return c.path;
}

}  // namespace

const char* toString(DubinsWord word) {
  switch (word) {
    case DubinsWord::LSL:
      return "LSL";
    case DubinsWord::RSR:
      return "RSR";
    case DubinsWord::RSL:
      return "RSL";
    case DubinsWord::LSR:
      return "LSR";
    case DubinsWord::RLR:
      return "RLR";
    case DubinsWord::LRL:
      return "LRL";
  }
  return "?";
}

std::array<char, 3> segmentTypes(DubinsWord word) {
  const char* s = toString(word);
  return {s[0], s[1], s[2]};
}

DubinsSolver::DubinsSolver(double turning_radius_m) : radius_(turning_radius_m) {
  if (!std::isfinite(radius_) || radius_ <= 0.0)
    throw InputError("Dubins turning radius must be a finite number > 0 m, got " +
                     std::to_string(radius_) + " m");
}

// A goal straight ahead up to rounding (heading and lateral offset within kSameState) is
// reached by the straight: nothing can be shorter than the distance, and the solver's algebra
// would resolve the sign of a 1e-11 rad offset by noise, and then loop.
std::optional<double> straightAhead(const NormalForm& n, double radius) {
  if (std::min(n.turn_left, n.turn_right) > kSameState || n.ca <= 0.0) return std::nullopt;
  if (std::abs(n.sa) * n.d * radius > kSameState) return std::nullopt;
  return n.d * n.ca;
}

DubinsPath DubinsSolver::shortestPath(const Pose2& from, const Pose2& to) const {
  if (sameState(from, to)) return {DubinsWord::LSL, {0.0, 0.0, 0.0}};
  const NormalForm n = normalForm(from, to, radius_);
  if (const auto s = straightAhead(n, radius_)) return {DubinsWord::LSL, {0.0, *s, 0.0}};
  return build(n, choose(n));
}

double DubinsSolver::distance(const Pose2& from, const Pose2& to) const {
  if (sameState(from, to)) return 0.0;
  const NormalForm n = normalForm(from, to, radius_);
  if (const auto s = straightAhead(n, radius_)) return radius_ * *s;
  return radius_ * choose(n).length;
}

Primitive DubinsSolver::primitive(const Pose2& from, const Pose2& to) const {
  return toPrimitive(from, shortestPath(from, to));
}

Primitive DubinsSolver::toPrimitive(const Pose2& from, const DubinsPath& path) const {
  Primitive p;
  p.start = from;
  p.word = toString(path.word);
  const auto types = segmentTypes(path.word);
  for (int i = 0; i < 3; ++i) {
    const double curvature = types[i] == 'L'   ? 1.0 / radius_
                             : types[i] == 'R' ? -1.0 / radius_
                                               : 0.0;
    p.segments.push_back({types[i], curvature, path.lengths[i] * radius_});
  }
  return p;
}

}  // namespace tp
