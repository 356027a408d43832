#pragma once

#include <Eigen/Core>
#include <cmath>
#include <vector>

namespace tp {

// The largest |x|, |y| (m) and |yaw| (rad) a pose given as input may have: every map in any
// projected CRS lies well inside, and beyond it the steering solvers' squared distances lose
// their precision (a Dubins straight of 1e300 m is inf).
inline constexpr double kMaxPoseMagnitude = 1e9;

// A planar pose in the world frame (ENU, yaw counter-clockwise from +x, REP-103).
struct Pose2 {
  double x = 0.0;
  double y = 0.0;
  double yaw = 0.0;

  Eigen::Vector2d position() const { return {x, y}; }
};

// A pose with the cosine and sine of its heading. Pose terms run at every quadrature node of
// every edge, and the edge evaluator steps along arcs by rotation, so it has them already.
struct OrientedPose {
  Pose2 pose;
  double cos_yaw = 1.0;
  double sin_yaw = 0.0;

  OrientedPose(const Pose2& p)  // NOLINT(google-explicit-constructor): any pose will do
      : pose(p), cos_yaw(std::cos(p.yaw)), sin_yaw(std::sin(p.yaw)) {}
  OrientedPose(const Pose2& p, double c, double s) : pose(p), cos_yaw(c), sin_yaw(s) {}
};

// A pose along a path with the arc length and signed curvature at that point; `reverse` marks
// backwards motion (Reeds–Shepp).
struct PathSample {
  Pose2 pose;
  double s = 0.0;
  double curvature = 0.0;
  bool reverse = false;
};

using Path = std::vector<PathSample>;

// Wraps an angle into [-pi, pi).
double wrapAngle(double a);

}  // namespace tp
