#pragma once

#include <Eigen/Core>
#include <vector>

namespace tp {

// A planar pose in the world frame (ENU, yaw counter-clockwise from +x, REP-103).
struct Pose2 {
  double x = 0.0;
  double y = 0.0;
  double yaw = 0.0;

  Eigen::Vector2d position() const { return {x, y}; }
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
