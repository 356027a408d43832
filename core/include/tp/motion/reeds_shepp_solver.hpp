#pragma once

#include <array>
#include <string>

#include "tp/geometry/pose.hpp"
#include "tp/plugins/primitive_set.hpp"

namespace tp {

// A Reeds–Shepp path in units of the turning radius: up to five segments, each 'L', 'R' or
// 'S' with a signed length (arc angle in rad, or straight length / radius; negative = reverse).
struct ReedsSheppPath {
  std::array<char, 5> types{};
  std::array<double, 5> lengths{};
  int size = 0;

  double length() const;  // sum of |lengths|
  // "L+R-L+": the letters with the direction of travel of each segment.
  std::string word() const;
};

// Shortest paths of bounded curvature with forward and reverse motion (Reeds & Shepp 1990):
// the 48 words come from the paper's 12 base formulas (8.1-8.11, 8.3 and 8.4 sharing one) under
// its time-flip, reflection and backwards symmetries. The symmetries act on the sin/cos of the
// goal heading computed once, and a formula's trigonometry is skipped when its cheap part
// already exceeds the best length; what remains runs on the branch-free kernels of
// tp/motion/paired_trig.hpp (atan2 for asin and acos too). Total and deterministic; nothing
// asserts.
class ReedsSheppSolver {
 public:
  // Throws InputError unless the radius is finite and > 0.
  explicit ReedsSheppSolver(double turning_radius_m);

  double turningRadius() const { return radius_; }
  ReedsSheppPath shortestPath(const Pose2& from, const Pose2& to) const;
  double distance(const Pose2& from, const Pose2& to) const;  // m
  Primitive primitive(const Pose2& from, const Pose2& to) const;
  Primitive toPrimitive(const Pose2& from, const ReedsSheppPath& path) const;

 private:
  double radius_;
};

}  // namespace tp
