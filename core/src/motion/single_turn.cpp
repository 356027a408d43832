#include "tp/motion/single_turn.hpp"

#include <cmath>

#include "tp/motion/angle.hpp"

namespace tp {

namespace {
// Headings closer than this are parallel; ends this far off a line are on it.
constexpr double kParallel = 1e-12;
}  // namespace

std::optional<SingleTurn> singleTurn(double start_yaw, double end_yaw, double x, double y) {
  const double turn = motion::wrapPi(end_yaw - start_yaw);
  const double sx = std::cos(start_yaw), sy = std::sin(start_yaw);
  if (std::abs(turn) < kParallel) {
    const double along = x * sx + y * sy, across = sx * y - sy * x;
    if (along <= 0.0 || std::abs(across) > kParallel * std::max(1.0, along)) return std::nullopt;
    return SingleTurn{0.0, along, 0.0, 0.0, true};
  }
  if (std::abs(turn) >= motion::kPi - kParallel) return std::nullopt;
  const double ex = std::cos(end_yaw), ey = std::sin(end_yaw);
  // (x, y) = a * start direction + b * end direction: a is the distance to where the heading
  // lines cross, b the distance from there on.
  const double det = std::sin(turn);
  const double a = (x * ey - y * ex) / det, b = (sx * y - sy * x) / det;
  if (a < 0.0 || b < 0.0) return std::nullopt;
  const double tangent = std::tan(0.5 * std::abs(turn));  // tangent length per unit radius
  SingleTurn t;
  t.left = turn > 0;
  if (a <= b) {
    t.radius = a / tangent;
    t.after = b - a;
  } else {
    t.radius = b / tangent;
    t.before = a - b;
  }
  t.arc = t.radius * std::abs(turn);
  if (!(t.radius > 0.0)) return std::nullopt;  // the end is on a heading line: no room to turn
  return t;
}

Primitive toPrimitive(const SingleTurn& turn, double start_yaw) {
  Primitive p;
  p.start = {0.0, 0.0, start_yaw};
  if (turn.before > 0.0) p.segments.push_back({'S', 0.0, turn.before});
  if (turn.arc > 0.0) {
    const char type = turn.left ? 'L' : 'R';
    p.segments.push_back({type, (turn.left ? 1.0 : -1.0) / turn.radius, turn.arc});
  }
  if (turn.after > 0.0) p.segments.push_back({'S', 0.0, turn.after});
  for (const auto& s : p.segments) p.word += s.type;
  return p;
}

}  // namespace tp
