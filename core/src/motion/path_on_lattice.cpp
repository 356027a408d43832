#include "tp/motion/path_on_lattice.hpp"

namespace tp {

namespace {
constexpr double kJoinTolerance = 1e-6;
}

bool posesMeet(const Pose2& a, const Pose2& b) {
  return std::hypot(a.x - b.x, a.y - b.y) < kJoinTolerance &&
         std::abs(wrapAngle(a.yaw - b.yaw)) < kJoinTolerance;
}

bool onLatticeState(const StateLattice& lattice, const Pose2& pose) {
  return posesMeet(pose, lattice.pose(lattice.nearestState(pose)));
}

std::size_t firstLatticeSample(const StateLattice& lattice, const Path& path, std::size_t from,
                               double ahead_m) {
  if (from >= path.size()) return path.size();
  for (std::size_t i = from; i < path.size(); ++i)
    if (path[i].s >= path[from].s + ahead_m && onLatticeState(lattice, path[i].pose)) return i;
  return path.size();
}

namespace {
std::size_t nearestIn(const Path& path, const Pose2& pose, std::size_t from, double window_m,
                      bool stop_at_cusp) {
  std::size_t best = from;
  double best_d = INFINITY;
  for (std::size_t i = from; i < path.size(); ++i) {
    if (path[i].s - path[from].s > window_m) break;
    const double d = std::hypot(path[i].pose.x - pose.x, path[i].pose.y - pose.y);
    if (d < best_d) best_d = d, best = i;
    if (stop_at_cusp && i > from && i + 1 < path.size() && path[i + 1].reverse != path[i].reverse)
      break;
  }
  return best;
}
}  // namespace

std::size_t nearestSample(const Path& path, const Pose2& pose, std::size_t from, double window_m) {
  return nearestIn(path, pose, from, window_m, false);
}

std::size_t nearestSampleBeforeCusp(const Path& path, const Pose2& pose, std::size_t from,
                                    double window_m) {
  return nearestIn(path, pose, from, window_m, true);
}

}  // namespace tp
