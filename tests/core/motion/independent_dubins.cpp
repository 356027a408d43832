#include "independent_dubins.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace tp::test {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kTwoPi = 2.0 * M_PI;

struct V {
  double x, y;
};
V operator+(V a, V b) { return {a.x + b.x, a.y + b.y}; }
V operator-(V a, V b) { return {a.x - b.x, a.y - b.y}; }
V operator*(double s, V a) { return {s * a.x, s * a.y}; }
double norm(V a) { return std::hypot(a.x, a.y); }
double angleOf(V a) { return std::atan2(a.y, a.x); }

double wrap(double a) {
  a = std::fmod(a, kTwoPi);
  return a < 0 ? a + kTwoPi : a;
}
// Arc angle in [0, 2 pi) turning from heading a to heading b, left (+1) or right (-1). An arc
// within 1e-12 of a full turn is taken as none: that is rounding, and the shorter reading.
double arc(double a, double b, int side) {
  const double t = wrap(side > 0 ? b - a : a - b);
  return t > kTwoPi - 1e-12 ? 0.0 : t;
}

// The centre of the turning circle on `side` (+1 left, -1 right) of a pose.
V centre(const Pose2& p, int side, double r) {
  return {p.x - side * r * std::sin(p.yaw), p.y + side * r * std::cos(p.yaw)};
}

// Heading at a point of a circle around c driven on `side`.
double headingAt(V point, V c, int side) { return angleOf(point - c) + side * M_PI / 2; }

double csc(const Pose2& a, const Pose2& b, double r, int s1, int s2) {
  const V c1 = centre(a, s1, r), c2 = centre(b, s2, r);
  const V d = c2 - c1;
  const double dist = norm(d);
  double heading, straight;
  if (s1 == s2) {
    if (dist < 1e-12) return r * arc(a.yaw, b.yaw, s1);
    heading = angleOf(d);
    straight = dist;
  } else {
    if (dist < 2 * r * (1 - 1e-12)) return kInf;  // touching circles: a straight of 0
    straight = std::sqrt(std::max(0.0, dist * dist - 4 * r * r));
    // The straight leaves circle 1 turning towards circle 2's side, by asin(2r / dist), taken as
    // atan2, which stays well-conditioned where the circles touch.
    heading = angleOf(d) + s1 * std::atan2(2 * r, straight);
  }
  return r * (arc(a.yaw, heading, s1) + arc(heading, b.yaw, s2)) + straight;
}

double ccc(const Pose2& a, const Pose2& b, double r, int side) {
  const V c1 = centre(a, side, r), c2 = centre(b, side, r);
  const V d = c2 - c1;
  const double dist = norm(d);
  if (dist > 4 * r) return kInf;
  const double h = std::sqrt(std::max(0.0, 4 * r * r - dist * dist / 4));
  const V mid = 0.5 * (c1 + c2);
  const V perp = dist > 0 ? V{-d.y / dist, d.x / dist} : V{0, 1};
  double best = kInf;
  for (double sign : {-1.0, 1.0}) {
    const V c3 = mid + (sign * h) * perp;
    const V m1 = 0.5 * (c1 + c3), m2 = 0.5 * (c2 + c3);
    const double h1 = headingAt(m1, c1, side), h2 = headingAt(m2, c3, -side);
    best = std::min(best, r * (arc(a.yaw, h1, side) + arc(h1, h2, -side) + arc(h2, b.yaw, side)));
  }
  return best;
}

}  // namespace

std::array<double, 6> independentDubinsLengths(const Pose2& from, const Pose2& to, double r) {
  // Relative to the start, so that rounding of large coordinates does not swamp short pairs.
  const Pose2 a{0.0, 0.0, from.yaw}, b{to.x - from.x, to.y - from.y, to.yaw};
  return {csc(a, b, r, 1, 1),  csc(a, b, r, -1, -1), csc(a, b, r, -1, 1),
          csc(a, b, r, 1, -1), ccc(a, b, r, -1),     ccc(a, b, r, 1)};
}

double independentDubinsLength(const Pose2& a, const Pose2& b, double r) {
  const auto l = independentDubinsLengths(a, b, r);
  return *std::min_element(l.begin(), l.end());
}

}  // namespace tp::test
